#pragma once
// A patient's overview: who they are, the active program, the current detection
// threshold (JND) of each sign, the next session's gain with the policy's reasons, the
// last sessions (one activation opens a session's page), the start of a session of the
// active program's games in the chosen mode, followed live (sessions/session_monitor.h);
// the body the games use (measured or the default of the height); archiving the patient,
// or restoring an archived one.

#include <cstdint>

#include <QWidget>

#include "common/dashboard_context.h"

class QComboBox;
class QLabel;
class QPushButton;
class QStandardItemModel;
class QTableView;

namespace egoreach::ui {

class SessionMonitor;

class PatientPage : public QWidget {
  Q_OBJECT

 public:
  explicit PatientPage(const DashboardContext& context, QWidget* parent = nullptr);

  void show_patient(std::int64_t patient_id);
  std::int64_t patient_id() const { return patient_id_; }
  QString next_gain_text() const;
  QString jnd_text() const;
  // Starts a session of `game` (one of the active program's) in `mode` (kModeXr, ...);
  // false when it cannot start (the monitor says why).
  bool start_session(const QString& game, const QString& mode);
  SessionMonitor* monitor() const { return monitor_; }
  QString body_text() const;
  bool archived() const { return archived_; }
  // Archives the shown patient, or restores it when archived (after the staff member
  // confirms, unless `confirm` is false); false, with the reason shown, when refused.
  bool toggle_archived(bool confirm = true);

 signals:
  void edit_requested(std::int64_t patient_id);
  void calibration_requested(std::int64_t patient_id);
  void program_requested(std::int64_t patient_id);
  void progress_requested(std::int64_t patient_id);
  void questionnaires_requested(std::int64_t patient_id);
  void session_opened(std::int64_t session_id);
  void archive_changed(std::int64_t patient_id);

 private:
  const DashboardContext& context_;
  std::int64_t patient_id_ = 0;
  bool archived_ = false;
  QLabel* title_ = nullptr;
  QLabel* body_ = nullptr;
  QPushButton* archive_ = nullptr;
  QLabel* details_ = nullptr;
  QLabel* program_ = nullptr;
  QLabel* jnd_ = nullptr;
  QLabel* gain_ = nullptr;
  QLabel* gain_reason_ = nullptr;
  QLabel* problem_ = nullptr;
  QStandardItemModel* sessions_ = nullptr;
  QTableView* sessions_view_ = nullptr;
  QComboBox* game_choice_ = nullptr;
  QComboBox* mode_choice_ = nullptr;
  QPushButton* start_ = nullptr;
  SessionMonitor* monitor_ = nullptr;
};

}  // namespace egoreach::ui
