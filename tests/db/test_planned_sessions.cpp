// Planned sessions: the dashboard plans a session, exactly one game process claims it (two
// processes racing for it: one wins, the other is refused), staff cancel one never claimed,
// roles hold in the data layer; and the migration that brings them keeps every row, every
// reference, the row checksums and the audit guard of a populated version 7 database, or
// leaves it untouched when it cannot.
#include <QtTest>

#include <QProcess>
#include <QSqlError>
#include <QSqlQuery>
#include <QSqlRecord>

#include "db_test_support.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/row_checksums.h"
#include "egoreach/db/schema.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"

using namespace egoreach;
using namespace egoreach::db;
using namespace egoreach::db::testing;

class TestPlannedSessions : public QObject {
  Q_OBJECT
 private slots:
  void backends_data();
  void plan_claim_and_finish_once();
  void plan_claim_and_finish_once_data() { backends_data(); }
  void cancel_only_what_was_never_claimed();
  void cancel_only_what_was_never_claimed_data() { backends_data(); }
  void roles_hold_in_the_data_layer();
  void roles_hold_in_the_data_layer_data() { backends_data(); }
  void a_kiosk_plans_again_its_own_unclaimed_session();
  void a_kiosk_plans_again_its_own_unclaimed_session_data() { backends_data(); }
  void two_processes_racing_claim_each_session_once();
  void migration_keeps_every_row_of_a_populated_version_7();
  void migration_keeps_every_row_of_a_populated_version_7_data() { backends_data(); }
  void failed_migration_leaves_version_7_untouched();
};

namespace {

constexpr int kVersionBefore = 7;

ProgramData program_with(std::int64_t patient, const std::vector<std::string>& games) {
  ProgramData p;
  p.patient_id = patient;
  p.name = "daily";
  p.games = games;
  p.sessions_per_week = 5;
  p.trials_per_session = 12;
  p.gain_policy = "fixed";
  p.gain_db = 1.0;
  p.min_gain_db = -2.0;
  p.max_gain_db = 3.0;
  return p;
}

SessionPlanRequest request_for(std::int64_t patient, std::optional<std::int64_t> program,
                               const std::string& game = "reaching") {
  SessionPlanRequest r;
  r.patient_id = patient;
  r.program_id = program;
  r.game = game;
  r.trials = 12;
  r.gain_db = 1.0;
  r.gain_policy = "fixed";
  r.gain_reason = "fixed gain +1.0 dB (x1.26)";
  return r;
}

bool refused(const Status& s, const char* words) {
  return !s.ok() && s.error().find(words) != std::string::npos;
}
template <typename T>
bool refused(const Result<T>& r, const char* words) {
  return !r.ok() && r.error().find(words) != std::string::npos;
}

// Every row of a table as text, in id order: the columns given, or all of them.
QStringList rows_of(const Database& db, const QString& table, const QString& columns = "*") {
  QSqlQuery q(db.connection());
  if (!q.exec(QStringLiteral("SELECT %1 FROM %2 ORDER BY 1").arg(columns, table)))
    return {QStringLiteral("error: ") + q.lastError().text()};
  QStringList out;
  while (q.next()) {
    QStringList values;
    for (int i = 0; i < q.record().count(); ++i)
      values << (q.value(i).isNull() ? QStringLiteral("NULL") : q.value(i).toString());
    out << values.join(QLatin1Char('|'));
  }
  return out;
}

// The columns a table has now, for reading the same ones after later migrations add more.
QString columns_of(const Database& db, const QString& table) {
  QSqlQuery q(db.connection());
  if (!q.exec(QStringLiteral("SELECT * FROM %1 WHERE 1 = 0").arg(table)))
    return QStringLiteral("error");
  QStringList names;
  for (int i = 0; i < q.record().count(); ++i)
    names << q.record().fieldName(i);
  return names.join(QStringLiteral(", "));
}

bool exec(const Database& db, const QString& sql) {
  QSqlQuery q(db.connection());
  if (!q.exec(sql)) {
    qWarning("%s: %s", qPrintable(sql), qPrintable(q.lastError().text()));
    return false;
  }
  return true;
}

// The tables whose rows the migration must keep exactly (sessions: its version 7 columns).
const QStringList kTables = {
    QStringLiteral("patients"),       QStringLiteral("programs"),
    QStringLiteral("trials"),         QStringLiteral("motion_recordings"),
    QStringLiteral("staircase_runs"), QStringLiteral("questionnaire_responses"),
    QStringLiteral("audit_log"),
};
const QString kSessionColumnsV7 = QStringLiteral(
    "id, patient_id, program_id, game, started_by, started_at_ms, ended_at_ms, status");

}  // namespace

void TestPlannedSessions::backends_data() {
  QTest::addColumn<int>("backend");
  QTest::newRow("sqlite") << static_cast<int>(Backend::kSqlite);
  QTest::newRow("postgres") << static_cast<int>(Backend::kPostgres);
}

void TestPlannedSessions::plan_claim_and_finish_once() {
  QFETCH(int, backend);
  ScratchDatabase scratch(static_cast<Backend>(backend));
  EGOREACH_REQUIRE_BACKEND(scratch);
  auto db = Database::open(scratch.location());
  QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
  const std::int64_t patient =
      PatientRepository(db.value()).create(therapist(), patient_named("PL-1")).value();
  const std::int64_t program = ProgramRepository(db.value())
                                   .create(therapist(), program_with(patient, {"reaching"}))
                                   .value();
  SessionRepository sessions(db.value());

  auto id = sessions.plan(therapist(), request_for(patient, program), 5000);
  QVERIFY2(id.ok(), id.ok() ? "" : id.error().c_str());
  auto planned = sessions.get(therapist(), id.value());
  QVERIFY(planned.ok());
  QCOMPARE(planned.value().status, SessionStatus::kPlanned);
  QCOMPARE(planned.value().planned_trials, std::optional<int>(12));
  QCOMPARE(planned.value().gain_db, std::optional<double>(1.0));
  QCOMPARE(planned.value().gain_policy, std::string("fixed"));
  QCOMPARE(planned.value().gain_reason, std::string("fixed gain +1.0 dB (x1.26)"));
  QCOMPARE(planned.value().started_by, therapist().describe());
  QCOMPARE(planned.value().started_at_ms, std::int64_t{5000});
  QCOMPARE(planned.value().program_id, std::optional<std::int64_t>(program));
  // Nobody holds a planned session: the recovery at open leaves it alone.
  QVERIFY(mark_interrupted_sessions(db.value()).value().empty());

  auto running = sessions.claim(Principal::local_operator(), id.value(), 7000);
  QVERIFY2(running.ok(), running.ok() ? "" : running.error().c_str());
  QVERIFY(running.value().lease.held());
  QCOMPARE(running.value().patient_id, patient);
  auto active = sessions.get(therapist(), id.value()).value();
  QCOMPARE(active.status, SessionStatus::kActive);
  QCOMPARE(active.started_at_ms, std::int64_t{7000});
  QCOMPARE(active.started_by, therapist().describe());    // who planned it stays recorded
  if (static_cast<Backend>(backend) == Backend::kSqlite)  // PostgreSQL's lock is re-entrant
    QVERIFY(SessionLease::is_held(db.value(), id.value()).value());

  QVERIFY(refused(sessions.claim(Principal::local_operator(), id.value()),
                  "not planned (it is active)"));
  QVERIFY(refused(sessions.claim(Principal::local_operator(), id.value() + 100), "no session"));
  QVERIFY(sessions.finish(therapist(), running.value(), SessionStatus::kStopped, 9000).ok());
  QVERIFY(!running.value().lease.held());
  auto stopped = sessions.get(therapist(), id.value()).value();
  QCOMPARE(stopped.status, SessionStatus::kStopped);
  QCOMPARE(stopped.ended_at_ms, std::optional<std::int64_t>(9000));
  QVERIFY(refused(sessions.claim(Principal::local_operator(), id.value()),
                  "not planned (it is stopped)"));
  QVERIFY(refused(sessions.plan(therapist(),
                                [&] {
                                  auto r = request_for(patient, program);
                                  r.trials = 0;
                                  return r;
                                }()),
                  "field trials is 0"));
}

void TestPlannedSessions::cancel_only_what_was_never_claimed() {
  QFETCH(int, backend);
  ScratchDatabase scratch(static_cast<Backend>(backend));
  EGOREACH_REQUIRE_BACKEND(scratch);
  auto db = Database::open(scratch.location());
  QVERIFY(db.ok());
  const std::int64_t patient =
      PatientRepository(db.value()).create(therapist(), patient_named("PL-2")).value();
  SessionRepository sessions(db.value());
  const std::int64_t first = sessions.plan(therapist(), request_for(patient, std::nullopt)).value();
  const std::int64_t second =
      sessions.plan(therapist(), request_for(patient, std::nullopt)).value();

  QVERIFY(refused(sessions.cancel(kiosk(patient), first), "permission denied"));
  QCOMPARE(sessions.get(therapist(), first).value().status, SessionStatus::kPlanned);
  QVERIFY(sessions.cancel(therapist(), first, 4000).ok());
  const Session cancelled = sessions.get(therapist(), first).value();
  QCOMPARE(cancelled.status, SessionStatus::kCancelled);
  QCOMPARE(cancelled.ended_at_ms, std::optional<std::int64_t>(4000));
  QVERIFY(refused(sessions.cancel(therapist(), first), "not planned (it is cancelled)"));
  QVERIFY(
      refused(sessions.claim(Principal::local_operator(), first), "not planned (it is cancelled)"));

  auto running = sessions.claim(Principal::local_operator(), second);
  QVERIFY(running.ok());
  QVERIFY(refused(sessions.cancel(therapist(), second), "not planned (it is active)"));
  QCOMPARE(sessions.get(therapist(), second).value().status, SessionStatus::kActive);
  QVERIFY(refused(sessions.cancel(therapist(), second + 100), "no such session"));
  // Only the planned, claim and cancel left audit rows for these sessions.
  QSqlQuery q(db.value().connection());
  QVERIFY(q.exec(QStringLiteral("SELECT count(*) FROM audit_log WHERE table_name = 'sessions'")) &&
          q.next());
  QCOMPARE(q.value(0).toInt(), 4);
}

void TestPlannedSessions::roles_hold_in_the_data_layer() {
  QFETCH(int, backend);
  ScratchDatabase scratch(static_cast<Backend>(backend));
  EGOREACH_REQUIRE_BACKEND(scratch);
  auto db = Database::open(scratch.location());
  QVERIFY(db.ok());
  PatientRepository patients(db.value());
  const std::int64_t mine = patients.create(therapist(), patient_named("PL-3")).value();
  const std::int64_t theirs = patients.create(therapist(), patient_named("PL-4")).value();
  ProgramRepository programs(db.value());
  const std::int64_t my_program =
      programs.create(therapist(), program_with(mine, {"reaching"})).value();
  const std::int64_t their_program =
      programs.create(therapist(), program_with(theirs, {"reaching"})).value();
  SessionRepository sessions(db.value());

  // The kiosk plans its prescribed game, recorded as the kiosk account.
  auto own = sessions.plan(kiosk(mine), request_for(mine, my_program));
  QVERIFY2(own.ok(), own.ok() ? "" : own.error().c_str());
  QCOMPARE(sessions.get(therapist(), own.value()).value().started_by, kiosk(mine).describe());
  QVERIFY(
      refused(sessions.plan(kiosk(mine), request_for(theirs, their_program)), "permission denied"));
  QVERIFY(refused(sessions.plan(kiosk(mine), request_for(mine, my_program, "calibration")),
                  "not prescribed"));
  QVERIFY(refused(sessions.plan(kiosk(mine), request_for(mine, std::nullopt)), "no program"));
  QVERIFY(refused(sessions.plan(therapist(), request_for(mine, their_program)),
                  "is not prescribed to patient"));
  QVERIFY(
      refused(sessions.plan(therapist(), request_for(theirs + 100, std::nullopt)), "no patient"));
  // Another patient's kiosk may neither claim nor read the session.
  QVERIFY(refused(sessions.claim(kiosk(theirs), own.value()), "permission denied"));
  QCOMPARE(sessions.get(therapist(), own.value()).value().status, SessionStatus::kPlanned);
  // Staff plan any game for any patient, without a program.
  QVERIFY(sessions.plan(therapist(), request_for(theirs, std::nullopt, "calibration")).ok());
  QSqlQuery q(db.value().connection());
  QVERIFY(q.exec(QStringLiteral("SELECT count(*) FROM sessions")) && q.next());
  QCOMPARE(q.value(0).toInt(), 2);
}

void TestPlannedSessions::a_kiosk_plans_again_its_own_unclaimed_session() {
  QFETCH(int, backend);
  ScratchDatabase scratch(static_cast<Backend>(backend));
  EGOREACH_REQUIRE_BACKEND(scratch);
  auto db = Database::open(scratch.location());
  QVERIFY(db.ok());
  PatientRepository patients(db.value());
  const std::int64_t mine = patients.create(therapist(), patient_named("PL-5")).value();
  ProgramRepository programs(db.value());
  const std::int64_t program =
      programs.create(therapist(), program_with(mine, {"reaching", "self-touch"})).value();
  SessionRepository sessions(db.value());
  auto first = sessions.plan(kiosk(mine), request_for(mine, program), 1000);
  QVERIFY2(first.ok(), first.ok() ? "" : first.error().c_str());
  // No game claimed it: the next start takes the same session, with the plan decided now.
  SessionPlanRequest later = request_for(mine, program);
  later.trials = 7;
  later.gain_db = -2.5;
  later.gain_reason = "decided again";
  auto second = sessions.plan(kiosk(mine), later, 5000);
  QVERIFY(second.ok());
  QCOMPARE(second.value(), first.value());
  const Session replanned = sessions.get(therapist(), first.value()).value();
  QCOMPARE(replanned.status, SessionStatus::kPlanned);
  QCOMPARE(replanned.planned_trials, std::optional<int>(7));
  QCOMPARE(replanned.gain_db, std::optional<double>(-2.5));
  QCOMPARE(replanned.gain_reason, std::string("decided again"));
  QCOMPARE(replanned.started_at_ms, std::int64_t{5000});
  QCOMPARE(replanned.started_by, kiosk(mine).describe());
  // Another game, a staff plan, a claimed session: each a session of its own.
  auto other_game = sessions.plan(kiosk(mine), request_for(mine, program, "self-touch"));
  QVERIFY(other_game.ok());
  QVERIFY(other_game.value() != first.value());
  auto staff = sessions.plan(therapist(), request_for(mine, program));
  QVERIFY(staff.ok());
  QVERIFY(staff.value() != first.value());
  QVERIFY(sessions.plan(therapist(), request_for(mine, program)).value() != staff.value());
  auto claimed = sessions.claim(kiosk(mine), first.value());
  QVERIFY(claimed.ok());
  auto after_claim = sessions.plan(kiosk(mine), request_for(mine, program));
  QVERIFY(after_claim.ok());
  QVERIFY(after_claim.value() != first.value());
  QCOMPARE(sessions.get(therapist(), first.value()).value().status, SessionStatus::kActive);
  // Every plan is in the audit log, the second one as planned again.
  QSqlQuery q(db.value().connection());
  QVERIFY(q.exec(QStringLiteral("SELECT count(*) FROM audit_log WHERE table_name = 'sessions' "
                                "AND row_id = %1 AND details LIKE 'planned again%'")
                     .arg(first.value())) &&
          q.next());
  QCOMPARE(q.value(0).toInt(), 1);
  QVERIFY(q.exec(QStringLiteral("SELECT count(*) FROM sessions WHERE status = 'planned'")) &&
          q.next());
  QCOMPARE(q.value(0).toInt(), 4);  // other game, two staff plans, after the claim
}

void TestPlannedSessions::two_processes_racing_claim_each_session_once() {
  ScratchDatabase scratch(Backend::kSqlite);
  const QString path = QString::fromStdString(scratch.location().sqlite_path);
  constexpr int kSessions = 30;
  std::vector<std::int64_t> ids;
  {
    auto db = Database::open(scratch.location());
    QVERIFY(db.ok());
    const std::int64_t patient =
        PatientRepository(db.value()).create(therapist(), patient_named("RACE")).value();
    for (int i = 0; i < kSessions; ++i)
      ids.push_back(SessionRepository(db.value())
                        .plan(therapist(), request_for(patient, std::nullopt))
                        .value());
  }
  const QString go = QString::fromStdString(scratch.folder()) + QStringLiteral("/go");
  const QStringList arguments{QStringLiteral("claim"), path, QString::number(ids.front()),
                              QString::number(ids.back()), go};
  QProcess a, b;
  a.start(QStringLiteral(EGOREACH_DB_TEST_WORKER), arguments);
  b.start(QStringLiteral(EGOREACH_DB_TEST_WORKER), arguments);
  QVERIFY(a.waitForStarted(30000) && b.waitForStarted(30000));
  // Both wait for the same go, so that their claims overlap.
  QTest::qWait(500);
  QFile(go).open(QIODevice::WriteOnly);
  QVERIFY(a.waitForFinished(120000) && b.waitForFinished(120000));
  const QString out_a = QString::fromUtf8(a.readAllStandardOutput());
  const QString out_b = QString::fromUtf8(b.readAllStandardOutput());
  QVERIFY2(a.exitCode() == 0 && b.exitCode() == 0, qPrintable(out_a + "\n---\n" + out_b));
  std::map<std::int64_t, int> claims;
  int refusals = 0;
  for (const QString& out : {out_a, out_b}) {
    for (const QString& line : out.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
      const QStringList words = line.split(QLatin1Char(' '));
      QVERIFY2(words.size() >= 2, qPrintable(line));
      if (words[0] == QStringLiteral("claimed")) {
        ++claims[words[1].toLongLong()];
      } else {
        QCOMPARE(words[0], QStringLiteral("refused"));
        QVERIFY2(line.contains(QStringLiteral("is not planned (it is ")), qPrintable(line));
        ++refusals;
      }
    }
  }
  QCOMPARE(claims.size(), static_cast<std::size_t>(kSessions));
  for (const auto& [id, count] : claims)
    QCOMPARE(count, 1);
  QCOMPARE(refusals, kSessions);
  auto db = Database::open(scratch.location());
  QVERIFY(db.ok());
  QCOMPARE(rows_of(db.value(), QStringLiteral("sessions"), QStringLiteral("DISTINCT status")),
           QStringList{QStringLiteral("completed")});
}

void TestPlannedSessions::migration_keeps_every_row_of_a_populated_version_7() {
  QFETCH(int, backend);
  ScratchDatabase scratch(static_cast<Backend>(backend));
  EGOREACH_REQUIRE_BACKEND(scratch);
  std::map<QString, QStringList> before;
  std::map<QString, QString> columns;  // each table's version 7 columns
  QStringList sessions_before;
  {
    OpenOptions old;
    old.target_version = kVersionBefore;
    auto db = Database::open(scratch.location(), old);
    QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
    QCOMPARE(db.value().schema_version().value(), kVersionBefore);
    seed_clinic(db.value(), 3, 4);
    // Every kind of reference to a session, and the statuses version 7 ended sessions with
    // (an active one would be recovered as interrupted by the open, a change of its own).
    QVERIFY(exec(db.value(),
                 QStringLiteral("INSERT INTO programs (patient_id, name, games, sessions_per_week, "
                                "trials_per_session, gain_policy, gain_db, min_gain_db, "
                                "max_gain_db, created_at_ms) VALUES (1, 'p', 'reaching', 3, 10, "
                                "'fixed', 1.0, 0.0, 2.0, 50)")));
    for (const char* status : {"completed", "aborted", "interrupted"}) {
      QVERIFY(exec(db.value(), QStringLiteral("INSERT INTO sessions (patient_id, program_id, game, "
                                              "started_by, started_at_ms, status) VALUES (2, 1, "
                                              "'reaching', 'therapist ''t''', 60, '%1')")
                                   .arg(QLatin1String(status))));
    }
    QVERIFY(exec(db.value(),
                 QStringLiteral("INSERT INTO staircase_runs (patient_id, session_id, method, "
                                "jnd_db, trial_count, levels, created_at_ms) VALUES (1, 1, "
                                "'updown', 4.5, 0, '', 7)")));
    QVERIFY(exec(db.value(), QStringLiteral("INSERT INTO questionnaire_responses (patient_id, "
                                            "session_id, instrument, instrument_version, "
                                            "answered_at_ms) VALUES (1, 2, 'sus', '1', 9)")));
    for (const QString& table : kTables) {
      columns[table] = columns_of(db.value(), table);
      before[table] = rows_of(db.value(), table, columns[table]);
    }
    sessions_before = rows_of(db.value(), QStringLiteral("sessions"), kSessionColumnsV7);
    QCOMPARE(sessions_before.size(), 6);
    QCOMPARE(before[QStringLiteral("trials")].size(), 12);
    QCOMPARE(before[QStringLiteral("motion_recordings")].size(), 12);
  }
  auto db = Database::open(scratch.location());
  QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
  QCOMPARE(db.value().schema_version().value(), latest_schema_version());
  for (const QString& table : kTables)
    QCOMPARE(rows_of(db.value(), table, columns[table]), before[table]);
  QCOMPARE(rows_of(db.value(), QStringLiteral("sessions"), kSessionColumnsV7), sessions_before);
  QCOMPARE(rows_of(db.value(), QStringLiteral("sessions"),
                   QStringLiteral("DISTINCT COALESCE(planned_trials, -1), COALESCE(gain_db, -1), "
                                  "COALESCE(gain_policy, 'none'), COALESCE(gain_reason, 'none')")),
           QStringList{QStringLiteral("-1|-1|none|none")});
  // The row checksums still match the stored bytes.
  auto scan = verify_row_checksums(db.value());
  QVERIFY2(scan.ok(), scan.ok() ? "" : scan.error().c_str());
  QVERIFY(scan.value().applicable);
  QCOMPARE(scan.value().rows_verified, std::int64_t{24});
  QVERIFY(scan.value().damaged.empty());
  // The references to sessions still hold, in the rebuilt table too.
  QVERIFY(!exec(db.value(), QStringLiteral("INSERT INTO trials (session_id, trial_index, "
                                           "started_at_ms, ended_at_ms, target_x_m, target_y_m, "
                                           "target_z_m, gain_db, success) VALUES (999, 0, 1, 2, "
                                           "0, 0, 0, 0, 1)")));
  QVERIFY(!exec(db.value(), QStringLiteral("DELETE FROM sessions WHERE id = 1")));
  QVERIFY(!exec(db.value(), QStringLiteral("INSERT INTO sessions (patient_id, game, started_by, "
                                           "started_at_ms, program_id, status) VALUES (1, 'g', "
                                           "'x', 1, 999, 'planned')")));
  QVERIFY(!exec(db.value(), QStringLiteral("UPDATE sessions SET status = 'paused' WHERE id = 1")));
  QVERIFY(!exec(db.value(), QStringLiteral("UPDATE sessions SET planned_trials = 0 WHERE id = 1")));
  QVERIFY(exec(db.value(), QStringLiteral("UPDATE sessions SET status = 'stopped' WHERE id = 1")));
  // The audit log is still append-only.
  QVERIFY(!exec(db.value(), QStringLiteral("UPDATE audit_log SET details = 'x'")));
  QVERIFY(!exec(db.value(), QStringLiteral("DELETE FROM audit_log")));
  QCOMPARE(rows_of(db.value(), QStringLiteral("audit_log")), before[QStringLiteral("audit_log")]);
  // The version 7 rows read back through the repository.
  auto listed = SessionRepository(db.value()).list_for_patient(therapist(), 2);
  QVERIFY2(listed.ok(), listed.ok() ? "" : listed.error().c_str());
  QCOMPARE(listed.value().size(), std::size_t{4});
  // Started at 60 ms, before the seeded session: completed, aborted, interrupted, completed.
  QCOMPARE(listed.value()[1].status, SessionStatus::kAborted);
  QCOMPARE(listed.value()[2].status, SessionStatus::kInterrupted);
  QVERIFY(!listed.value()[2].planned_trials);
  if (static_cast<Backend>(backend) == Backend::kSqlite) {
    QCOMPARE(rows_of(db.value(), QStringLiteral("pragma_foreign_key_check")), QStringList{});
    QCOMPARE(rows_of(db.value(), QStringLiteral("pragma_foreign_keys")),
             QStringList{QStringLiteral("1")});
  }
}

void TestPlannedSessions::failed_migration_leaves_version_7_untouched() {
  // A version 7 file with a trial whose session is gone (written with foreign keys off):
  // the rebuilt table would carry the broken reference, so the migration refuses.
  ScratchDatabase scratch(Backend::kSqlite);
  const std::string path = scratch.location().sqlite_path;
  {
    OpenOptions old;
    old.target_version = kVersionBefore;
    auto db = Database::open(scratch.location(), old);
    QVERIFY(db.ok());
    seed_clinic(db.value(), 1, 2);
    QVERIFY(exec(db.value(), QStringLiteral("PRAGMA foreign_keys = OFF")));
    QVERIFY(exec(db.value(), QStringLiteral("INSERT INTO trials (session_id, trial_index, "
                                            "started_at_ms, ended_at_ms, target_x_m, target_y_m, "
                                            "target_z_m, gain_db, success) VALUES (77, 0, 1, 2, "
                                            "0, 0, 0, 0, 1)")));
    QVERIFY(exec(db.value(), QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)")));
  }
  const std::string digest = file_digest(path);
  auto db = Database::open(scratch.location());
  QVERIFY(!db.ok());
  QVERIFY2(db.error().find("refers to a missing row of table sessions") != std::string::npos,
           db.error().c_str());
  QVERIFY2(db.error().find("left at its earlier version") != std::string::npos, db.error().c_str());
  OpenOptions ro = read_only_options();
  {
    auto still = Database::open(scratch.location(), ro);
    QVERIFY2(still.ok(), still.ok() ? "" : still.error().c_str());
    QCOMPARE(still.value().schema_version().value(), kVersionBefore);
    QCOMPARE(rows_of(still.value(), QStringLiteral("sessions"), QStringLiteral("count(*)")),
             QStringList{QStringLiteral("1")});
    QCOMPARE(rows_of(still.value(), QStringLiteral("trials"), QStringLiteral("count(*)")),
             QStringList{QStringLiteral("3")});
  }
  QCOMPARE(file_digest(path), digest);
}

QTEST_GUILESS_MAIN(TestPlannedSessions)
#include "test_planned_sessions.moc"
