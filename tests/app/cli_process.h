#pragma once
// Runs build/bin/egoreach-cli as a real process for the command-line tests: its exit
// status (-1 when it crashed or ran over two minutes), standard output and error.

#include <QProcess>
#include <QString>
#include <QStringList>

namespace egoreach::testing {

struct CliRun {
  int code = -1;
  QString out, err;
};

inline CliRun run_cli(const QStringList& args) {
  QProcess p;
  p.start(QStringLiteral(EGOREACH_BIN_DIR "/egoreach-cli"), args);
  CliRun r;
  if (!p.waitForFinished(120000))
    return r;
  r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = QString::fromUtf8(p.readAllStandardOutput());
  r.err = QString::fromUtf8(p.readAllStandardError());
  return r;
}

}  // namespace egoreach::testing
