#pragma once
// One session: when, which game, how it ended, its trials, and for the selected trial the
// real hand's path (from the motion recording) beside the displayed hand's path (from the
// trial details), seen from the side: horizontal distance from the start against height.

#include <cstdint>

#include <QWidget>

#include "common/dashboard_context.h"

class QChartView;
class QLabel;
class QTableView;

namespace egoreach::ui {

class TrialTableModel;

class SessionPage : public QWidget {
  Q_OBJECT

 public:
  explicit SessionPage(const DashboardContext& context, QWidget* parent = nullptr);

  void show_session(std::int64_t session_id);
  void show_trial(int row);
  std::int64_t session_id() const { return session_id_; }
  TrialTableModel* trials() const { return model_; }
  // Points of the selected trial's paths: real, displayed.
  int real_path_points() const;
  int displayed_path_points() const;

 private:
  const DashboardContext& context_;
  std::int64_t session_id_ = 0;
  QLabel* title_ = nullptr;
  QLabel* problem_ = nullptr;
  TrialTableModel* model_ = nullptr;
  QTableView* table_ = nullptr;
  QChartView* paths_ = nullptr;
};

}  // namespace egoreach::ui
