#pragma once
// Calibration: plans a calibration session and starts the calibration game in its own
// process in the chosen mode (the headset, the desktop window, or a simulated patient for a
// demonstration), follows it live (sessions/session_monitor.h, with the game's output),
// then shows each sign's JND with its uncertainty and the psychometric curve fitted over
// the patient's answers.

#include <cstdint>
#include <vector>

#include <QWidget>

#include "common/dashboard_context.h"
#include "report/jnd_by_sign.h"

class QChartView;
class QComboBox;
class QLabel;
class QPlainTextEdit;
class QPushButton;

namespace egoreach::ui {

class SessionMonitor;

class CalibrationPage : public QWidget {
  Q_OBJECT

 public:
  explicit CalibrationPage(const DashboardContext& context, QWidget* parent = nullptr);
  ~CalibrationPage() override;

  void show_patient(std::int64_t patient_id);
  // Starts the calibration game for the patient in `mode` (kModeHeadless: a simulated
  // patient); false when one is already running or it cannot be planned.
  bool start(int trials = 0, const QString& mode = QStringLiteral("--headless"));
  SessionMonitor* monitor() const { return monitor_; }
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
  QComboBox* mode_choice_ = nullptr;
  SessionMonitor* monitor_ = nullptr;
  QPlainTextEdit* log_ = nullptr;
  QLabel* result_ = nullptr;
  QChartView* chart_ = nullptr;
};

}  // namespace egoreach::ui
