#pragma once
// Prescribing a program: games, sessions per week, trials per session, the distortion
// function (uniform gain, or exponential / cosine near the body), the gain policy and its
// safety limits. Errors show under their field and block saving; warnings (a gain
// above the JND, limits that cut the policy) show as the values change.

#include <cstdint>

#include <QWidget>

#include "common/dashboard_context.h"
#include "common/form_errors.h"
#include "programs/program_checks.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListView;
class QSpinBox;
class QStandardItemModel;

namespace egoreach::ui {

class ProgramPage : public QWidget {
  Q_OBJECT

 public:
  ProgramPage(const DashboardContext& context, QStringList games, QWidget* parent = nullptr);

  // Loads the patient's active program (or a default one) into the form.
  void show_patient(std::int64_t patient_id);
  // Checks and stores the prescription as the patient's active program.
  bool save();
  db::ProgramData current() const;
  const FormErrors& errors() const { return errors_; }
  QStringList warnings() const;

  QLineEdit* name_field() const { return name_; }
  QStandardItemModel* games_model() const { return games_; }
  QComboBox* policy_field() const { return policy_; }
  QDoubleSpinBox* gain_field() const { return gain_; }
  QDoubleSpinBox* min_gain_field() const { return min_gain_; }
  QDoubleSpinBox* max_gain_field() const { return max_gain_; }
  QSpinBox* trials_field() const { return trials_; }
  QComboBox* distortion_field() const { return distortion_; }
  QDoubleSpinBox* strength_field() const { return strength_; }
  QDoubleSpinBox* action_range_field() const { return action_range_; }

 signals:
  void saved(std::int64_t patient_id);

 private:
  ProgramCheck run_checks();

  const DashboardContext& context_;
  std::int64_t patient_id_ = 0;
  PatientThreshold threshold_;
  FormErrors errors_;
  QLabel* title_ = nullptr;
  QLineEdit* name_ = nullptr;
  QStandardItemModel* games_ = nullptr;
  QListView* games_view_ = nullptr;
  QSpinBox* sessions_ = nullptr;
  QSpinBox* trials_ = nullptr;
  QComboBox* policy_ = nullptr;
  QComboBox* distortion_ = nullptr;
  QDoubleSpinBox* strength_ = nullptr;
  QDoubleSpinBox* action_range_ = nullptr;
  QDoubleSpinBox* gain_ = nullptr;
  QDoubleSpinBox* min_gain_ = nullptr;
  QDoubleSpinBox* max_gain_ = nullptr;
  QLabel* warnings_ = nullptr;
  QLabel* problem_ = nullptr;
};

}  // namespace egoreach::ui
