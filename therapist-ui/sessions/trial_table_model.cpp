#include "sessions/trial_table_model.h"

#include "common/display_text.h"

namespace egoreach::ui {

void TrialTableModel::set_trials(std::vector<db::Trial> trials) {
  beginResetModel();
  trials_ = std::move(trials);
  endResetModel();
}

void TrialTableModel::append(db::Trial trial) {
  const int row = static_cast<int>(trials_.size());
  beginInsertRows({}, row, row);
  trials_.push_back(std::move(trial));
  endInsertRows();
}

int TrialTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(trials_.size());
}

int TrialTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumnCount;
}

QVariant TrialTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount() || role != Qt::DisplayRole)
    return {};
  const db::TrialRecord& t = trials_[static_cast<std::size_t>(index.row())].record;
  switch (index.column()) {
    case kIndex:
      return t.trial_index + 1;
    case kSuccess:
      return t.success ? tr("reached") : tr("missed");
    case kGain:
      return gain_text(t.gain_db);
    case kMovementTime:
      return optional_number(t.movement_time_s, 2);
    case kPeakSpeed:
      return optional_number(t.peak_speed_m_s, 2);
    case kPathLengthRatio:
      return optional_number(t.path_length_ratio, 2);
    case kSparc:
      return optional_number(t.sparc, 2);
    case kDetected:
      return !t.detected ? QStringLiteral("–") : *t.detected ? tr("noticed") : tr("unnoticed");
    default:
      return {};
  }
}

QVariant TrialTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
    return {};
  switch (section) {
    case kIndex:
      return tr("Trial");
    case kSuccess:
      return tr("Outcome");
    case kGain:
      return tr("Gain");
    case kMovementTime:
      return tr("Movement time (s)");
    case kPeakSpeed:
      return tr("Peak speed (m/s)");
    case kPathLengthRatio:
      return tr("Path length ratio");
    case kSparc:
      return tr("SPARC");
    case kDetected:
      return tr("Distortion");
    default:
      return {};
  }
}

}  // namespace egoreach::ui
