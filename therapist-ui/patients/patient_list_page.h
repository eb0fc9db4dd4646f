#pragma once
// The first screen: the patients in care (or the archived ones, or all), searchable by
// pseudonym and sortable by any column.

#include <cstdint>

#include <QWidget>

#include "common/dashboard_context.h"
#include "egoreach/db/patients.h"

class QComboBox;
class QLineEdit;
class QTableView;
class QLabel;

namespace egoreach::ui {

class PatientListModel;
class PatientFilterModel;

class PatientListPage : public QWidget {
  Q_OBJECT

 public:
  explicit PatientListPage(const DashboardContext& context, QWidget* parent = nullptr);

  void reload();
  void set_search(const QString& text);
  // Which patients the list shows: kActive (the default), kArchived or kAll.
  void set_scope(db::PatientListScope scope);
  QComboBox* scope_field() const { return scope_; }
  QTableView* table() const { return table_; }
  PatientFilterModel* filter() const { return filter_; }

 signals:
  void patient_opened(std::int64_t patient_id);
  void new_patient_requested();

 private:
  void open_current();

  const DashboardContext& context_;
  QLineEdit* search_ = nullptr;
  QComboBox* scope_ = nullptr;
  QTableView* table_ = nullptr;
  QLabel* problem_ = nullptr;
  PatientListModel* model_ = nullptr;
  PatientFilterModel* filter_ = nullptr;
};

}  // namespace egoreach::ui
