#include "common/game_process.h"

#include <QTimer>

namespace egoreach::ui {

GameProcess::GameProcess(QString executable, QObject* parent)
    : QObject(parent), executable_(std::move(executable)) {
  process_.setProcessChannelMode(QProcess::SeparateChannels);
  connect(&process_, &QProcess::readyReadStandardOutput, this, &GameProcess::read_output);
  connect(&process_, &QProcess::finished, this, &GameProcess::on_finished);
  connect(&process_, &QProcess::errorOccurred, this, [this](QProcess::ProcessError error) {
    if (error == QProcess::FailedToStart)
      emit ended(false, tr("The game could not be started (%1).").arg(executable_));
  });
}

GameProcess::~GameProcess() {
  if (running()) {
    process_.kill();
    process_.waitForFinished(1000);
  }
}

void GameProcess::start(const GameLaunch& launch) {
  QStringList arguments{QStringLiteral("--game"),
                        launch.game,
                        QStringLiteral("--db"),
                        QString::fromStdString(launch.database.argument()),
                        QStringLiteral("--patient"),
                        QString::number(launch.patient_id),
                        launch.mode};
  if (launch.session_id > 0)
    arguments << QStringLiteral("--session") << QString::number(launch.session_id);
  else if (launch.trials > 0)
    arguments << QStringLiteral("--trials") << QString::number(launch.trials);
  QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
  if (!launch.database.pg_password.empty())
    environment.insert(QStringLiteral("PGPASSWORD"),
                       QString::fromStdString(launch.database.pg_password));
  process_.setProcessEnvironment(environment);
  pending_.clear();
  ++run_;
  process_.start(executable_, arguments);
}

bool GameProcess::running() const {
  return process_.state() != QProcess::NotRunning;
}

void GameProcess::stop(int timeout_ms) {
  if (!running())
    return;
  process_.terminate();
  // The dashboard never waits on the game: a game still running after the delay is killed
  // (its session is then marked interrupted, as after a crash).
  QTimer::singleShot(timeout_ms, this, [this, run = run_] {
    if (run == run_ && running())
      process_.kill();
  });
}

qint64 GameProcess::process_id() const {
  return process_.processId();
}

QStringList GameProcess::list_games(const QString& executable) {
  QProcess lister;
  lister.start(executable, {QStringLiteral("--list-games")});
  QStringList names;
  if (!lister.waitForFinished(5000) || lister.exitCode() != 0)
    return names;
  for (const QByteArray& line : lister.readAllStandardOutput().split('\n')) {
    const QByteArray name = line.split('\t').value(0).trimmed();
    if (!name.isEmpty())
      names << QString::fromUtf8(name);
  }
  return names;
}

void GameProcess::read_output() {
  pending_ += process_.readAllStandardOutput();
  qsizetype end = 0;
  while ((end = pending_.indexOf('\n')) >= 0) {
    emit output_line(QString::fromUtf8(pending_.left(end)));
    pending_.remove(0, end + 1);
  }
}

void GameProcess::on_finished(int exit_code, QProcess::ExitStatus status) {
  read_output();
  if (status == QProcess::NormalExit && exit_code == 0) {
    emit ended(true, QString());
    return;
  }
  if (status == QProcess::NormalExit && exit_code == kGameStoppedExitCode) {
    emit ended(true, tr("The session was stopped early; its committed trials are kept."));
    return;
  }
  const QString error = QString::fromUtf8(process_.readAllStandardError()).trimmed();
  if (status == QProcess::CrashExit)
    emit ended(false, tr("The game stopped unexpectedly (crashed or was killed)."));
  else
    emit ended(false, tr("The game ended with an error (exit status %1): %2")
                          .arg(exit_code)
                          .arg(error.isEmpty() ? tr("no message") : error));
}

}  // namespace egoreach::ui
