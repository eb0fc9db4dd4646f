#pragma once
// A patient's questionnaires and clinical scales: what is recorded (date, instrument,
// side, scores), and the entry of a new one in the form its definition generates
// (instrument_form.h). A clinical scale (Fugl-Meyer, ARAT, Box and Block) is stored as
// a clinical assessment of the side tested, on the date of the assessment, by the
// signed-in therapist as assessor; a questionnaire entered by staff (a paper form
// answered by the patient) as that patient's questionnaire response. The data layer
// scores both again, so the scores stored are the scorer's.

#include <cstdint>
#include <memory>

#include <QWidget>

#include "common/dashboard_context.h"
#include "egoreach/core/instruments/catalogue.h"

class QComboBox;
class QDateTimeEdit;
class QLabel;
class QPushButton;
class QStackedWidget;
class QStandardItemModel;
class QTableView;

namespace egoreach::ui {

class InstrumentForm;

class QuestionnairesPage : public QWidget {
  Q_OBJECT

 public:
  explicit QuestionnairesPage(const DashboardContext& context, QWidget* parent = nullptr);
  ~QuestionnairesPage() override;

  void show_patient(std::int64_t patient_id);
  // Opens the entry form of `instrument` (an id of the catalogue); false when unknown.
  bool begin_entry(const std::string& instrument);
  // The form being entered, null when none.
  InstrumentForm* form() const { return form_; }
  // Stores the entry: false, with the reason on the page (and next to the item), when the
  // form or the data layer refuses it; nothing is stored then.
  bool save();
  void cancel();
  QString problem_text() const;
  // The recorded entries shown (one row each).
  int recorded_count() const;
  QComboBox* side_choice() const { return side_; }
  QDateTimeEdit* date_choice() const { return date_; }

 signals:
  void recorded(std::int64_t patient_id);

 private:
  void reload();

  const DashboardContext& context_;
  std::int64_t patient_id_ = 0;
  std::string affected_side_;
  instruments::Catalogue catalogue_;
  QLabel* title_ = nullptr;
  QLabel* problem_ = nullptr;
  QStackedWidget* stack_ = nullptr;
  QComboBox* instrument_ = nullptr;
  QPushButton* enter_ = nullptr;
  QStandardItemModel* model_ = nullptr;
  QTableView* view_ = nullptr;
  QWidget* entry_ = nullptr;
  QWidget* form_slot_ = nullptr;
  InstrumentForm* form_ = nullptr;
  QComboBox* side_ = nullptr;
  QLabel* side_caption_ = nullptr;
  QDateTimeEdit* date_ = nullptr;
  QLabel* assessor_ = nullptr;
};

}  // namespace egoreach::ui
