// Two processes at once, as in a clinic: a "game" commits trials while a "dashboard" reads
// the patient list and progress and edits the patient. Neither sees a busy error and no
// write is lost.
#include <QtTest>

#include <QProcess>
#include <QSqlQuery>

#include "db_test_support.h"
#include "egoreach/db/patients.h"

using namespace egoreach;
using namespace egoreach::db;
using namespace egoreach::db::testing;

class TestTwoProcesses : public QObject {
  Q_OBJECT
 private slots:
  void game_and_dashboard_share_the_database();
};

void TestTwoProcesses::game_and_dashboard_share_the_database() {
  ScratchDatabase scratch(Backend::kSqlite);
  const QString path = QString::fromStdString(scratch.location().sqlite_path);
  std::int64_t patient = 0;
  {
    auto db = Database::open(scratch.location());
    QVERIFY(db.ok());
    patient = PatientRepository(db.value()).create(therapist(), patient_named("SHARED")).value();
  }
  const QString seconds = QStringLiteral("4");
  QProcess game, dashboard;
  game.start(QStringLiteral(EGOREACH_DB_TEST_WORKER),
             {QStringLiteral("game"), path, QString::number(patient), seconds});
  dashboard.start(QStringLiteral(EGOREACH_DB_TEST_WORKER),
                  {QStringLiteral("dashboard"), path, QString::number(patient), seconds});
  QVERIFY(game.waitForFinished(60000));
  QVERIFY(dashboard.waitForFinished(60000));
  const QString game_out = QString::fromUtf8(game.readAllStandardOutput()).trimmed();
  const QString dash_out = QString::fromUtf8(dashboard.readAllStandardOutput()).trimmed();
  QVERIFY2(game.exitCode() == 0, qPrintable(game_out + game.readAllStandardError()));
  QVERIFY2(dashboard.exitCode() == 0, qPrintable(dash_out + dashboard.readAllStandardError()));
  QVERIFY2(game_out.startsWith(QStringLiteral("done trials ")), qPrintable(game_out));
  QVERIFY2(dash_out.startsWith(QStringLiteral("done reads ")), qPrintable(dash_out));
  const int trials = game_out.section(QLatin1Char(' '), 2, 2).toInt();
  const int reads = dash_out.section(QLatin1Char(' '), 2, 2).toInt();
  const int writes = dash_out.section(QLatin1Char(' '), 4, 4).toInt();
  QVERIFY2(trials > 20 && reads > 20 && writes > 4, qPrintable(game_out + " / " + dash_out));

  auto db = Database::open(scratch.location());
  QVERIFY(db.ok());
  QSqlQuery q(db.value().connection());
  QVERIFY(q.exec(QStringLiteral("SELECT count(*) FROM trials")) && q.next());
  QCOMPARE(q.value(0).toInt(), trials);
  QVERIFY(q.exec(QStringLiteral("SELECT count(*) FROM audit_log WHERE table_name = 'patients' "
                                "AND action = 'update'")) &&
          q.next());
  QCOMPARE(q.value(0).toInt(), writes);
  QVERIFY(q.exec(QStringLiteral("SELECT notes FROM patients")) && q.next());
  QCOMPARE(q.value(0).toString(), QStringLiteral("dashboard write %1").arg(writes));
  QVERIFY(q.exec(QStringLiteral("SELECT status FROM sessions")) && q.next());
  QCOMPARE(q.value(0).toString(), QStringLiteral("completed"));
}

QTEST_GUILESS_MAIN(TestTwoProcesses)
#include "test_two_processes.moc"
