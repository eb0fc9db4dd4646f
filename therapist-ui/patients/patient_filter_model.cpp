#include "patients/patient_filter_model.h"

#include "patients/patient_list_model.h"

namespace egoreach::ui {

PatientFilterModel::PatientFilterModel(QObject* parent) : QSortFilterProxyModel(parent) {
  setSortRole(Qt::UserRole);
  setSortCaseSensitivity(Qt::CaseInsensitive);
}

void PatientFilterModel::set_search(const QString& text) {
  search_ = text.trimmed();
  invalidateFilter();
}

bool PatientFilterModel::filterAcceptsRow(int source_row, const QModelIndex& source_parent) const {
  if (search_.isEmpty())
    return true;
  const QModelIndex pseudonym =
      sourceModel()->index(source_row, PatientListModel::kPseudonym, source_parent);
  return pseudonym.data(Qt::UserRole).toString().contains(search_, Qt::CaseInsensitive);
}

}  // namespace egoreach::ui
