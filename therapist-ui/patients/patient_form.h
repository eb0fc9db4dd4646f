#pragma once
// Creating or editing a patient: every field is checked where it is typed (the message
// shows under the field), and nothing is stored while any field is refused. The body's
// dimensions are typed from a tape measure, or read from a recording of the patient in
// the calibration pose (a BVH file: the form stores the dimensions and the file's name,
// never a path to read again).

#include <cstdint>
#include <optional>

#include <QDialog>

#include "common/dashboard_context.h"
#include "common/form_errors.h"
#include "egoreach/db/patients.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;

namespace egoreach::ui {

class PatientForm : public QDialog {
  Q_OBJECT

 public:
  // A new patient when `patient_id` is empty, otherwise that patient's record.
  PatientForm(const DashboardContext& context, std::optional<std::int64_t> patient_id,
              QWidget* parent = nullptr);

  // Checks every field and stores the patient; false, with the reasons shown, otherwise.
  bool save();
  std::optional<std::int64_t> patient_id() const { return patient_id_; }
  const FormErrors& errors() const { return errors_; }

  QLineEdit* pseudonym_field() const { return pseudonym_; }
  QLineEdit* birth_year_field() const { return birth_year_; }
  QLineEdit* height_field() const { return height_; }
  QLineEdit* full_name_field() const { return full_name_; }
  QComboBox* body_source_field() const { return body_source_; }
  QLineEdit* shoulder_width_field() const { return shoulder_width_; }
  QLineEdit* upper_arm_field() const { return upper_arm_; }
  QLineEdit* forearm_field() const { return forearm_; }
  // Reads a calibration recording into the body fields (and the height); false, with the
  // reason under the calibration file's field, when the file is refused.
  bool read_calibration(const QString& path);

 private:
  std::optional<db::PatientData> collect();
  void load(const db::PatientData& data);
  void collect_body(db::PatientData& d);
  void show_body_source();

  const DashboardContext& context_;
  std::optional<std::int64_t> patient_id_;
  FormErrors errors_;
  QLineEdit* pseudonym_ = nullptr;
  QLineEdit* full_name_ = nullptr;
  QLineEdit* birth_year_ = nullptr;
  QComboBox* sex_ = nullptr;
  QComboBox* handedness_ = nullptr;
  QComboBox* affected_side_ = nullptr;
  QLineEdit* height_ = nullptr;
  QComboBox* body_source_ = nullptr;
  QLineEdit* shoulder_width_ = nullptr;
  QLineEdit* upper_arm_ = nullptr;
  QLineEdit* forearm_ = nullptr;
  QLabel* calibration_file_ = nullptr;
  QString calibration_name_;  // the file name of the recording the body was read from
  QPlainTextEdit* notes_ = nullptr;
  QLabel* problem_ = nullptr;
};

}  // namespace egoreach::ui
