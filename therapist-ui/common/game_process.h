#pragma once
// A game played in its own process (egoreach-play), so that a crash or a headset failure
// in the game never takes the dashboard down. Standard output is read line by line as the
// game writes it; an exit that is not a clean 0, or 3 after a stop request (egoreach-play's
// "stopped on request"), is reported with the game's last error.

#include <cstdint>

#include <QObject>
#include <QProcess>
#include <QStringList>

#include "egoreach/db/database_location.h"

namespace egoreach::ui {

struct GameLaunch {
  QString game;
  // The dashboard's database: given as --db (a file path or the server's address); a
  // password typed for this run reaches the game in its environment (PGPASSWORD), never
  // on its command line.
  db::DatabaseLocation database;
  std::int64_t patient_id = 0;
  int trials = 0;  // 0: the program's count (ignored with a session)
  QString mode = QStringLiteral("--headless");
  std::int64_t session_id = 0;  // a planned session to play (--session); 0: none
};

// egoreach-play's exit status after a stop request (SIGTERM): the session ended 'stopped'.
inline constexpr int kGameStoppedExitCode = 3;

class GameProcess : public QObject {
  Q_OBJECT

 public:
  explicit GameProcess(QString executable, QObject* parent = nullptr);
  ~GameProcess() override;

  void start(const GameLaunch& launch);
  bool running() const;
  // Asks the game to end (SIGTERM), then kills it if it has not ended within timeout_ms;
  // returns at once (ended() follows).
  void stop(int timeout_ms = 5000);
  qint64 process_id() const;

  // The games the runner offers (egoreach-play --list-games), name first on each line.
  static QStringList list_games(const QString& executable);

 signals:
  void output_line(const QString& line);
  // ok: exit status 0, or stopped on request (kGameStoppedExitCode); otherwise `problem`
  // says what happened (crash, signal, error text).
  void ended(bool ok, const QString& problem);

 private:
  void read_output();
  void on_finished(int exit_code, QProcess::ExitStatus status);

  QString executable_;
  QProcess process_;
  QByteArray pending_;
  int run_ = 0;  // counts starts, so that a late kill timer never hits the next game
};

}  // namespace egoreach::ui
