#pragma once
// The patient list as a table model (one row per patient, no widget per row): pseudonym,
// affected side, number of sessions, last session. Qt::UserRole gives each column's sort
// key (numbers and times sort as numbers, an empty last session first).

#include <vector>

#include <QAbstractTableModel>

#include "egoreach/db/patients.h"

namespace egoreach::ui {

class PatientListModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { kPseudonym, kAffectedSide, kSessions, kLastSession, kColumnCount };
  static constexpr int kIdRole = Qt::UserRole + 1;

  using QAbstractTableModel::QAbstractTableModel;

  void set_patients(std::vector<db::PatientSummary> patients);
  const std::vector<db::PatientSummary>& patients() const { return patients_; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

 private:
  std::vector<db::PatientSummary> patients_;
};

}  // namespace egoreach::ui
