// Crash safety: a child process recording trials is killed with SIGKILL at random moments,
// many times. Every trial it reported committed is in the database, the file passes
// integrity_check, and each killed session is marked interrupted by the next open.
#include <QtTest>

#include <csignal>
#include <map>
#include <random>

#include <QProcess>
#include <QSqlQuery>

#include "db_test_support.h"
#include "egoreach/db/maintenance.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/sessions.h"

using namespace egoreach;
using namespace egoreach::db;
using namespace egoreach::db::testing;

class TestCrashSafety : public QObject {
  Q_OBJECT
 private slots:
  void killed_writer_loses_no_committed_trial();
};

void TestCrashSafety::killed_writer_loses_no_committed_trial() {
  ScratchDatabase scratch(Backend::kSqlite);
  const std::string path = scratch.location().sqlite_path;
  std::int64_t patient = 0;
  {
    auto db = Database::open(scratch.location());
    QVERIFY(db.ok());
    patient = PatientRepository(db.value()).create(therapist(), patient_named("CRASH")).value();
  }
  std::mt19937 rng(20240611);
  std::uniform_int_distribution<int> delay_ms(30, 600);
  constexpr int kRuns = 30;
  std::map<std::int64_t, int> reported;  // session -> trials reported committed
  int total_reported = 0;
  for (int run = 0; run < kRuns; ++run) {
    QProcess child;
    child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    child.start(
        QStringLiteral(EGOREACH_DB_TEST_WORKER),
        {QStringLiteral("crash-writer"), QString::fromStdString(path), QString::number(patient)});
    QVERIFY2(child.waitForStarted(5000), "the worker did not start");
    QTest::qWait(delay_ms(rng));
    ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
    QVERIFY(child.waitForFinished(5000));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);
    std::int64_t session = 0;
    int trials = 0;
    const QList<QByteArray> lines = child.readAllStandardOutput().split('\n');
    for (const QByteArray& line : lines) {
      QVERIFY2(!line.startsWith("error"), line.constData());
      if (line.startsWith("session "))
        session = line.mid(8).toLongLong();
      if (line.startsWith("committed trial ")) {
        QCOMPARE(line.mid(16).toInt(), trials);  // reported in order, none skipped
        ++trials;
      }
    }
    if (session != 0)
      reported[session] = trials;
    total_reported += trials;

    // The next open finds the killed session and marks it interrupted.
    auto db = Database::open(scratch.location());
    QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
    if (session != 0) {
      QCOMPARE(db.value().recovered_sessions(), std::vector<std::int64_t>{session});
    }
  }
  QVERIFY2(reported.size() >= kRuns / 2, "too few runs got as far as starting a session");
  QVERIFY2(total_reported > 0, "no run committed a trial before being killed");

  auto report = check_database(path);
  QVERIFY2(report.ok(), report.ok() ? "" : report.error().c_str());
  QVERIFY2(report.value().ok(),
           report.value().findings().empty() ? "" : report.value().findings().front().c_str());
  QVERIFY(report.value().checksums_verified);
  QVERIFY(report.value().rows_verified >= total_reported);
  auto db = Database::open(scratch.location());
  QVERIFY(db.ok());
  for (const auto& [session, trials] : reported) {
    // Every reported trial is there, with its motion; at most one more committed whose
    // line the kill cut off.
    QSqlQuery q(db.value().connection());
    QVERIFY(q.exec(QStringLiteral("SELECT count(*), COALESCE(MAX(trial_index), -1), "
                                  "(SELECT count(*) FROM motion_recordings m JOIN trials t2 ON "
                                  "t2.id = m.trial_id WHERE t2.session_id = %1) "
                                  "FROM trials WHERE session_id = %1")
                       .arg(session)));
    QVERIFY(q.next());
    const int stored = q.value(0).toInt();
    QVERIFY2(stored == trials || stored == trials + 1,
             qPrintable(QStringLiteral("session %1: reported %2, stored %3")
                            .arg(session)
                            .arg(trials)
                            .arg(stored)));
    QCOMPARE(q.value(1).toInt(), stored - 1);  // indexes 0..stored-1, no gap
    QCOMPARE(q.value(2).toInt(), stored);
    auto s = SessionRepository(db.value()).get(therapist(), session);
    QVERIFY(s.ok());
    QCOMPARE(s.value().status, SessionStatus::kInterrupted);
  }
}

QTEST_GUILESS_MAIN(TestCrashSafety)
#include "test_crash_safety.moc"
