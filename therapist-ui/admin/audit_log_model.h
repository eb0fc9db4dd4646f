#pragma once
// The audit log as a table (newest first) and its filter by user, patient and dates.

#include <cstdint>
#include <optional>
#include <vector>

#include <QAbstractTableModel>
#include <QSortFilterProxyModel>

#include "egoreach/db/audit_log.h"

namespace egoreach::ui {

class AuditLogModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { kTime, kActor, kAction, kTable, kRow, kPatient, kDetails, kColumnCount };

  using QAbstractTableModel::QAbstractTableModel;

  void set_entries(std::vector<db::AuditEntry> entries);
  const db::AuditEntry& entry(int row) const { return entries_[static_cast<std::size_t>(row)]; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

 private:
  std::vector<db::AuditEntry> entries_;
};

struct AuditFilter {
  QString actor;                           // contained in the actor, ignoring case
  std::optional<std::int64_t> patient_id;  // exactly that patient
  std::optional<std::int64_t> from_ms;     // at or after
  std::optional<std::int64_t> to_ms;       // before
};

class AuditFilterModel : public QSortFilterProxyModel {
  Q_OBJECT

 public:
  using QSortFilterProxyModel::QSortFilterProxyModel;

  void set_filter(const AuditFilter& filter);

 protected:
  bool filterAcceptsRow(int source_row, const QModelIndex& source_parent) const override;

 private:
  AuditFilter filter_;
};

}  // namespace egoreach::ui
