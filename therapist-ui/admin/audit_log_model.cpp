#include "admin/audit_log_model.h"

#include "common/display_text.h"

namespace egoreach::ui {

void AuditLogModel::set_entries(std::vector<db::AuditEntry> entries) {
  beginResetModel();
  entries_ = std::move(entries);
  endResetModel();
}

int AuditLogModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(entries_.size());
}

int AuditLogModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumnCount;
}

QVariant AuditLogModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount() || role != Qt::DisplayRole)
    return {};
  const db::AuditEntry& e = entry(index.row());
  switch (index.column()) {
    case kTime:
      return date_text(e.at_ms);
    case kActor:
      return qs(e.actor);
    case kAction:
      return qs(e.action);
    case kTable:
      return qs(e.table_name);
    case kRow:
      return e.row_id ? QString::number(*e.row_id) : QString();
    case kPatient:
      return e.patient_id ? QString::number(*e.patient_id) : QString();
    case kDetails:
      return qs(e.details);
    default:
      return {};
  }
}

QVariant AuditLogModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
    return {};
  switch (section) {
    case kTime:
      return tr("When");
    case kActor:
      return tr("Who");
    case kAction:
      return tr("Action");
    case kTable:
      return tr("Table");
    case kRow:
      return tr("Row");
    case kPatient:
      return tr("Patient");
    case kDetails:
      return tr("Details");
    default:
      return {};
  }
}

void AuditFilterModel::set_filter(const AuditFilter& filter) {
  filter_ = filter;
  invalidateFilter();
}

bool AuditFilterModel::filterAcceptsRow(int source_row, const QModelIndex&) const {
  const auto* model = static_cast<const AuditLogModel*>(sourceModel());
  const db::AuditEntry& e = model->entry(source_row);
  if (!filter_.actor.isEmpty() && !qs(e.actor).contains(filter_.actor, Qt::CaseInsensitive))
    return false;
  if (filter_.patient_id && e.patient_id != filter_.patient_id)
    return false;
  if (filter_.from_ms && e.at_ms < *filter_.from_ms)
    return false;
  if (filter_.to_ms && e.at_ms >= *filter_.to_ms)
    return false;
  return true;
}

}  // namespace egoreach::ui
