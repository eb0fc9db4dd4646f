#include "patients/patient_list_model.h"

#include "common/display_text.h"

namespace egoreach::ui {

void PatientListModel::set_patients(std::vector<db::PatientSummary> patients) {
  beginResetModel();
  patients_ = std::move(patients);
  endResetModel();
}

int PatientListModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(patients_.size());
}

int PatientListModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumnCount;
}

QVariant PatientListModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount())
    return {};
  const db::PatientSummary& p = patients_[static_cast<std::size_t>(index.row())];
  if (role == kIdRole)
    return QVariant::fromValue<qlonglong>(p.id);
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case kPseudonym:
        return p.archived ? tr("%1 (archived)").arg(qs(p.pseudonym)) : qs(p.pseudonym);
      case kAffectedSide:
        return side_text(p.affected_side);
      case kSessions:
        return QVariant::fromValue<qlonglong>(p.session_count);
      case kLastSession:
        return p.last_session_ms ? date_text(*p.last_session_ms) : tr("never");
      default:
        return {};
    }
  }
  if (role == Qt::UserRole) {
    switch (index.column()) {
      case kPseudonym:
        return qs(p.pseudonym);
      case kAffectedSide:
        return side_text(p.affected_side);
      case kSessions:
        return QVariant::fromValue<qlonglong>(p.session_count);
      case kLastSession:
        return QVariant::fromValue<qlonglong>(p.last_session_ms.value_or(-1));
      default:
        return {};
    }
  }
  return {};
}

QVariant PatientListModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
    return {};
  switch (section) {
    case kPseudonym:
      return tr("Pseudonym");
    case kAffectedSide:
      return tr("Affected side");
    case kSessions:
      return tr("Sessions");
    case kLastSession:
      return tr("Last session");
    default:
      return {};
  }
}

}  // namespace egoreach::ui
