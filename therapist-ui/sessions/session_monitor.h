#pragma once
// The live monitor of a session played in its own process: it plans the session in the
// database (the active program's trials and the gain its policy decides now, recorded as
// the signed-in user's), starts egoreach-play --session in the chosen mode, and shows the
// trials done and planned, the success rate, the gain in force, the current target and
// each committed trial as its progress line arrives (the game prints it as the commit
// completes: no polling of the database). A stop button asks the game to end (SIGTERM;
// killed after a delay). When the game ends, the session's status and trials are read back
// from the database; a game that crashed or was killed is reported, its session marked
// interrupted, its committed trials listed. The dashboard never goes down with the game.

#include <cstdint>

#include <QWidget>

#include "common/dashboard_context.h"

class QComboBox;
class QLabel;
class QPushButton;
class QTableView;

namespace egoreach::ui {

class GameProcess;
class TrialTableModel;
struct ProgressEvent;

// The modes of egoreach-play the dashboard offers, as its options.
inline const QString kModeXr = QStringLiteral("--xr");
inline const QString kModeDesktop = QStringLiteral("--desktop");
inline const QString kModeHeadless = QStringLiteral("--headless");
// Fills a combo box with the modes: each one's label, its option as the item's data.
void add_mode_choices(QComboBox* box);

class SessionMonitor : public QWidget {
  Q_OBJECT

 public:
  explicit SessionMonitor(const DashboardContext& context, QWidget* parent = nullptr);
  ~SessionMonitor() override;

  // Plans a session of `game` for the patient and starts it in `mode` (kModeXr, ...);
  // `trials` > 0 replaces the program's count. False, with the reason shown, when a game
  // is already running or the session cannot be planned.
  bool start(std::int64_t patient_id, const QString& game, const QString& mode, int trials = 0);
  bool running() const;
  // Asks the running game to end cleanly (the stop button).
  void stop();

  std::int64_t session_id() const { return session_id_; }
  qint64 game_process_id() const;
  TrialTableModel* trials() const { return trials_; }
  QString counts_text() const;
  QString gain_text() const;
  QString target_text() const;
  QString status_text() const;
  QPushButton* stop_button() const { return stop_; }

 signals:
  void output_line(const QString& line);  // every line the game writes
  void trial_shown(int number);           // 1-based, as soon as the monitor lists it
  void finished(bool ok);                 // ok: completed, or stopped on request

 private:
  void on_line(const QString& line);
  void on_event(const ProgressEvent& event);
  void on_ended(bool ok, const QString& problem);
  void show_counts();
  void reload_from_database();

  const DashboardContext& context_;
  GameProcess* game_ = nullptr;
  TrialTableModel* trials_ = nullptr;
  QLabel* title_ = nullptr;
  QLabel* counts_ = nullptr;
  QLabel* gain_ = nullptr;
  QLabel* target_ = nullptr;
  QLabel* status_ = nullptr;
  QPushButton* stop_ = nullptr;
  QTableView* table_ = nullptr;
  std::int64_t session_id_ = 0;
  int planned_ = 0;
  bool stop_requested_ = false;
};

}  // namespace egoreach::ui
