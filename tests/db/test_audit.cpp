// The audit log records who changed what and when, and is append-only at the SQL level:
// the database itself aborts UPDATE and DELETE (SQLite triggers, PostgreSQL triggers).
#include <QtTest>

#include <QSqlError>
#include <QSqlQuery>

#include "db_test_support.h"
#include "egoreach/db/audit_log.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/programs.h"

using namespace egoreach;
using namespace egoreach::db;
using namespace egoreach::db::testing;

Q_DECLARE_METATYPE(egoreach::db::Backend)

class TestAudit : public QObject {
  Q_OBJECT
 private slots:
  void changes_are_recorded_with_who_and_what_data();
  void changes_are_recorded_with_who_and_what();
  void update_and_delete_are_refused_by_the_database_data();
  void update_and_delete_are_refused_by_the_database();
  void a_refused_change_leaves_no_audit_row();
};

namespace {
void backends() {
  QTest::addColumn<Backend>("backend");
  QTest::newRow("sqlite") << Backend::kSqlite;
  QTest::newRow("postgresql") << Backend::kPostgres;
}
}  // namespace

void TestAudit::changes_are_recorded_with_who_and_what_data() {
  backends();
}
void TestAudit::changes_are_recorded_with_who_and_what() {
  QFETCH(Backend, backend);
  ScratchDatabase scratch(backend);
  EGOREACH_REQUIRE_BACKEND(scratch);
  auto db = Database::open(scratch.location());
  QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
  const Principal t = therapist(42);
  PatientRepository patients(db.value());
  auto id = patients.create(t, patient_named("AUD1"));
  QVERIFY(id.ok());
  PatientData changed;
  changed.pseudonym = "AUD2";
  QVERIFY(patients.update(t, id.value(), changed).ok());
  auto log = AuditLog(db.value()).list(Principal::local_operator(), id.value());
  QVERIFY(log.ok());
  QCOMPARE(log.value().size(), std::size_t{2});
  const AuditEntry& update = log.value()[0];  // newest first
  const AuditEntry& insert = log.value()[1];
  QCOMPARE(insert.action, std::string("insert"));
  QCOMPARE(update.action, std::string("update"));
  QCOMPARE(insert.table_name, std::string("patients"));
  QCOMPARE(insert.row_id.value(), id.value());
  QCOMPARE(insert.actor_user_id.value(), std::int64_t{42});
  QCOMPARE(insert.actor, std::string("therapist 'test-therapist'"));
  QVERIFY(update.details.find("AUD2") != std::string::npos);
  QVERIFY(update.at_ms >= insert.at_ms);
  QVERIFY(insert.at_ms > 1'600'000'000'000);  // a real clock time (after 2020), in ms
}

void TestAudit::update_and_delete_are_refused_by_the_database_data() {
  backends();
}
void TestAudit::update_and_delete_are_refused_by_the_database() {
  QFETCH(Backend, backend);
  ScratchDatabase scratch(backend);
  EGOREACH_REQUIRE_BACKEND(scratch);
  auto db = Database::open(scratch.location());
  QVERIFY(db.ok());
  QVERIFY(PatientRepository(db.value()).create(therapist(), patient_named("AUD")).ok());
  QSqlQuery q(db.value().connection());
  QVERIFY(q.exec(QStringLiteral("SELECT count(*) FROM audit_log")) && q.next());
  const int rows = q.value(0).toInt();
  QCOMPARE(rows, 1);
  // Raw SQL, bypassing the repositories: the database itself refuses.
  QVERIFY(!q.exec(QStringLiteral("UPDATE audit_log SET actor = 'someone else'")));
  QVERIFY2(q.lastError().text().contains(QStringLiteral("append-only")),
           qPrintable(q.lastError().text()));
  QVERIFY(!q.exec(QStringLiteral("DELETE FROM audit_log")));
  QVERIFY2(q.lastError().text().contains(QStringLiteral("append-only")),
           qPrintable(q.lastError().text()));
  if (backend == Backend::kPostgres) {
    QVERIFY(!q.exec(QStringLiteral("TRUNCATE audit_log")));
  }
  QVERIFY(q.exec(QStringLiteral("SELECT count(*), MIN(actor) FROM audit_log")) && q.next());
  QCOMPARE(q.value(0).toInt(), rows);
  QCOMPARE(q.value(1).toString(), QStringLiteral("therapist 'test-therapist'"));
  // Appending still works.
  QVERIFY(AuditLog(db.value())
              .append(therapist(), "note", "patients", std::nullopt, std::nullopt, "x")
              .ok());
}

void TestAudit::a_refused_change_leaves_no_audit_row() {
  ScratchDatabase scratch(Backend::kSqlite);
  auto db = Database::open(scratch.location());
  QVERIFY(db.ok());
  ProgramData bad;
  bad.patient_id = 12345;  // no such patient: the foreign key aborts the transaction
  bad.name = "x";
  bad.games = {"g"};
  QVERIFY(!ProgramRepository(db.value()).create(therapist(), bad).ok());
  auto log = AuditLog(db.value()).list(Principal::local_operator());
  QVERIFY(log.ok());
  QVERIFY(log.value().empty());
}

QTEST_GUILESS_MAIN(TestAudit)
#include "test_audit.moc"
