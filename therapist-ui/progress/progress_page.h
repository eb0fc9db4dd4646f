#pragma once
// A patient's progress over sessions (Qt Charts): the gain used and the calibrated JND,
// the success rate, and the kinematic metrics of the real hand (movement time, peak
// speed, SPARC, path length ratio). Clicking a session's point opens that session.

#include <cstdint>
#include <vector>

#include <QWidget>

#include "common/dashboard_context.h"

class QLabel;
class QChartView;
class QChart;

namespace egoreach::ui {

class ProgressPage : public QWidget {
  Q_OBJECT

 public:
  explicit ProgressPage(const DashboardContext& context, QWidget* parent = nullptr);

  void show_patient(std::int64_t patient_id);
  // The charts, in order: gain and JND, success, movement time, peak speed, SPARC, path
  // length ratio.
  const std::vector<QChartView*>& charts() const { return views_; }
  // The session whose point lies nearest to `at_ms` on the time axis (what a click opens).
  std::int64_t session_near(double at_ms) const;

 signals:
  void session_opened(std::int64_t session_id);

 private:
  const DashboardContext& context_;
  QLabel* title_ = nullptr;
  QLabel* problem_ = nullptr;
  std::vector<QChartView*> views_;
  std::vector<std::pair<double, std::int64_t>> session_times_;  // (started_at_ms, id)
};

}  // namespace egoreach::ui
