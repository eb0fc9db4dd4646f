#pragma once
// The first screen: every patient, searchable by pseudonym and sortable by any column.

#include <cstdint>

#include <QWidget>

#include "common/dashboard_context.h"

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
  QTableView* table() const { return table_; }
  PatientFilterModel* filter() const { return filter_; }

 signals:
  void patient_opened(std::int64_t patient_id);
  void new_patient_requested();

 private:
  void open_current();

  const DashboardContext& context_;
  QLineEdit* search_ = nullptr;
  QTableView* table_ = nullptr;
  QLabel* problem_ = nullptr;
  PatientListModel* model_ = nullptr;
  PatientFilterModel* filter_ = nullptr;
};

}  // namespace egoreach::ui
