#pragma once
// A patient's progress over sessions (Qt Charts): the gain used and the calibrated JND,
// the success rate, and the kinematic metrics of the real hand (movement time, peak
// speed, SPARC, path length ratio). Clicking a session's point opens that session. Beside
// them, the history of scores: a chart per instrument answered or assessed, each of its
// scores over time on the instrument's own range (a clinical scale's sections and total,
// per side), where a click on a point shows that response's or assessment's items.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <QWidget>

#include "common/dashboard_context.h"

class QLabel;
class QChartView;
class QChart;
class QGridLayout;
class QTabWidget;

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
  // The score charts, by instrument id.
  const std::map<std::string, QChartView*>& score_charts() const { return score_views_; }
  // Shows the items and scores of `instrument`'s entry nearest to `at_ms` (what a click
  // on its chart shows); false when the patient has none.
  bool open_entry_near(const std::string& instrument, double at_ms);
  QString entry_text() const;
  QTabWidget* tabs() const { return tabs_; }

 signals:
  void session_opened(std::int64_t session_id);

 private:
  const DashboardContext& context_;
  QLabel* title_ = nullptr;
  QLabel* problem_ = nullptr;
  std::vector<QChartView*> views_;
  std::vector<std::pair<double, std::int64_t>> session_times_;  // (started_at_ms, id)

  struct ScoreEntry {
    std::string instrument;
    double at_ms = 0.0;
    QString details;  // its items and scores, as shown on a click
  };
  void show_scores(std::int64_t patient_id);
  QTabWidget* tabs_ = nullptr;
  QGridLayout* score_grid_ = nullptr;
  QLabel* entry_ = nullptr;
  std::map<std::string, QChartView*> score_views_;
  std::vector<ScoreEntry> entries_;
};

}  // namespace egoreach::ui
