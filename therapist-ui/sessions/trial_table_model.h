#pragma once
// The trials of one session as a table model: index, outcome, gain in force and the
// kinematic metrics of the real hand.

#include <vector>

#include <QAbstractTableModel>

#include "egoreach/db/trials.h"

namespace egoreach::ui {

class TrialTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column {
    kIndex,
    kSuccess,
    kGain,
    kMovementTime,
    kPeakSpeed,
    kPathLengthRatio,
    kSparc,
    kDetected,
    kColumnCount
  };

  using QAbstractTableModel::QAbstractTableModel;

  void set_trials(std::vector<db::Trial> trials);
  void append(db::Trial trial);
  const std::vector<db::Trial>& trials() const { return trials_; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

 private:
  std::vector<db::Trial> trials_;
};

}  // namespace egoreach::ui
