#pragma once
// Calibration: starts the calibration game in its own process (headless, played by a
// simulated patient, for a demonstration; the headset and desktop modes come with the
// game's VR build), follows its output live, then shows each sign's JND with its
// uncertainty and the psychometric curve fitted over the patient's answers.

#include <cstdint>
#include <vector>

#include <QWidget>

#include "common/dashboard_context.h"
#include "egoreach/core/calibration/psychometric_fit.h"
#include "egoreach/db/staircase_runs.h"

class QChartView;
class QLabel;
class QPlainTextEdit;
class QPushButton;

namespace egoreach::ui {

class GameProcess;

// One sign's answers of a staircase run (levels as |gamma| in dB) and their fit.
struct SignFit {
  std::vector<calibration::LevelAnswer> answers;
  std::optional<calibration::PsychometricFit> fit;
};
// The run's answers split by the sign of the gain presented: amplification (> 0 dB) and
// hindrance (< 0 dB); 0 dB trials count for both, as both staircases present them.
std::pair<SignFit, SignFit> fit_by_sign(const db::StaircaseRunData& run);

class CalibrationPage : public QWidget {
  Q_OBJECT

 public:
  explicit CalibrationPage(const DashboardContext& context, QWidget* parent = nullptr);
  ~CalibrationPage() override;

  void show_patient(std::int64_t patient_id);
  // Starts the calibration game for the patient; false when one is already running.
  bool start(int trials = 0);
  bool running() const;
  QString log_text() const;
  QString result_text() const;
  QChartView* chart() const { return chart_; }

 signals:
  void finished(bool ok);

 private:
  void show_latest_run();

  const DashboardContext& context_;
  std::int64_t patient_id_ = 0;
  QLabel* title_ = nullptr;
  QPushButton* start_ = nullptr;
  QPlainTextEdit* log_ = nullptr;
  QLabel* result_ = nullptr;
  QChartView* chart_ = nullptr;
  GameProcess* game_ = nullptr;
};

}  // namespace egoreach::ui
