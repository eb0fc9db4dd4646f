// Schema, migrations and the safety of opening: clinical PRAGMAs on every connection,
// STRICT tables, foreign keys, ordered migrations from every earlier version, owner-only
// files, and clear refusals (newer version, corrupt, truncated, unwritable) that leave the
// original file byte for byte as it was.
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <map>

#include <sys/stat.h>
#include <unistd.h>
#include <QSqlError>
#include <QSqlQuery>

#include "db_test_support.h"
#include "egoreach/db/database.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/schema.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"

using namespace egoreach;
using namespace egoreach::db;
using egoreach::db::testing::read_file;
using egoreach::db::testing::therapist;

class TestSchema : public QObject {
  Q_OBJECT
 private slots:
  void new_file_gets_latest_version_and_owner_only_permissions();
  void every_connection_has_the_clinical_pragmas();
  void tables_are_strict_and_foreign_keys_enforced();
  void migrates_from_every_earlier_version_keeping_data();
  void a_populated_version_7_database_keeps_every_row();
  void newer_version_is_refused_untouched();
  void corrupt_file_is_refused_untouched();
  void truncated_file_is_refused_untouched();
  void unwritable_or_missing_folder_is_a_clear_error();
  void read_only_open_never_creates_or_migrates();
};

namespace {

std::string temp_path(const QTemporaryDir& dir, const char* name) {
  return dir.filePath(QString::fromUtf8(name)).toStdString();
}

QVariant scalar(const Database& db, const QString& sql) {
  QSqlQuery q(db.connection());
  if (!q.exec(sql) || !q.next())
    return {};
  return q.value(0);
}

// The schema as SQLite records it: every table, index and trigger with its SQL.
QStringList schema_of(const Database& db) {
  QSqlQuery q(db.connection());
  q.exec(QStringLiteral(
      "SELECT type || ' ' || name || ': ' || COALESCE(sql, '') FROM sqlite_master ORDER BY name"));
  QStringList out;
  while (q.next())
    out << q.value(0).toString();
  return out;
}

}  // namespace

void TestSchema::new_file_gets_latest_version_and_owner_only_permissions() {
  QTemporaryDir dir;
  const std::string path = temp_path(dir, "new.sqlite");
  auto db = Database::open(DatabaseLocation::sqlite(path));
  QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
  QCOMPARE(db.value().schema_version().value(), latest_schema_version());
  QCOMPARE(latest_schema_version(), 10);
  struct stat st {};
  QCOMPARE(::stat(path.c_str(), &st), 0);
  QCOMPARE(static_cast<int>(st.st_mode & 0777), 0600);
  // The WAL file SQLite creates inherits the owner-only mode.
  QVERIFY(scalar(db.value(), QStringLiteral("SELECT count(*) FROM patients")).isValid());
  QSqlQuery q(db.value().connection());
  QVERIFY(
      q.exec(QStringLiteral("INSERT INTO patients (pseudonym, created_at_ms, updated_at_ms) "
                            "VALUES ('P1', 0, 0)")));
  QCOMPARE(::stat((path + "-wal").c_str(), &st), 0);
  QCOMPARE(static_cast<int>(st.st_mode & 0777), 0600);
}

void TestSchema::every_connection_has_the_clinical_pragmas() {
  QTemporaryDir dir;
  const std::string path = temp_path(dir, "p.sqlite");
  {
    auto first = Database::open(DatabaseLocation::sqlite(path));
    QVERIFY(first.ok());
  }
  // A second open of the existing file must set them again: most are per connection.
  OpenOptions options;
  options.busy_timeout_ms = 4321;
  auto db = Database::open(DatabaseLocation::sqlite(path), options);
  QVERIFY(db.ok());
  QCOMPARE(scalar(db.value(), QStringLiteral("PRAGMA foreign_keys")).toInt(), 1);
  QCOMPARE(scalar(db.value(), QStringLiteral("PRAGMA journal_mode")).toString(),
           QStringLiteral("wal"));
  QCOMPARE(scalar(db.value(), QStringLiteral("PRAGMA synchronous")).toInt(), 2);  // 2 = FULL
  QCOMPARE(scalar(db.value(), QStringLiteral("PRAGMA busy_timeout")).toInt(), 4321);
}

void TestSchema::tables_are_strict_and_foreign_keys_enforced() {
  QTemporaryDir dir;
  auto db = Database::open(DatabaseLocation::sqlite(temp_path(dir, "s.sqlite")));
  QVERIFY(db.ok());
  QSqlQuery q(db.value().connection());
  // STRICT: a text in an INTEGER column is refused instead of being stored as text.
  QVERIFY(
      !q.exec(QStringLiteral("INSERT INTO patients (pseudonym, birth_year, created_at_ms, "
                             "updated_at_ms) VALUES ('P1', 'nineteen fifty', 0, 0)")));
  QVERIFY(q.lastError().text().contains(QStringLiteral("INTEGER"), Qt::CaseInsensitive));
  // Every table is declared STRICT.
  QVERIFY(q.exec(QStringLiteral("SELECT name, sql FROM sqlite_master WHERE type = 'table'")));
  int tables = 0;
  while (q.next()) {
    ++tables;
    QVERIFY2(q.value(1).toString().trimmed().endsWith(QStringLiteral("STRICT")),
             qPrintable(q.value(0).toString()));
  }
  QCOMPARE(tables, 14);
  // Foreign keys: a session of a patient that does not exist is refused.
  QVERIFY(
      !q.exec(QStringLiteral("INSERT INTO sessions (patient_id, game, started_by, "
                             "started_at_ms, status) VALUES (999, 'g', 'x', 0, 'active')")));
  QVERIFY(q.lastError().text().contains(QStringLiteral("FOREIGN KEY"), Qt::CaseInsensitive));
  // CHECK constraints guard the enumerations.
  QVERIFY(
      !q.exec(QStringLiteral("INSERT INTO patients (pseudonym, sex, created_at_ms, "
                             "updated_at_ms) VALUES ('P2', 'robot', 0, 0)")));
}

void TestSchema::migrates_from_every_earlier_version_keeping_data() {
  QTemporaryDir dir;
  QStringList fresh_schema;
  {
    auto fresh = Database::open(DatabaseLocation::sqlite(temp_path(dir, "fresh.sqlite")));
    QVERIFY(fresh.ok());
    fresh_schema = schema_of(fresh.value());
  }
  std::vector<int> earlier{0};
  for (int v : schema_versions()) {
    if (v < latest_schema_version())
      earlier.push_back(v);
  }
  for (int from : earlier) {
    const std::string path = temp_path(dir, ("from" + std::to_string(from) + ".sqlite").c_str());
    {
      OpenOptions old;
      old.target_version = from;
      auto db = Database::open(DatabaseLocation::sqlite(path), old);
      QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
      QCOMPARE(db.value().schema_version().value(), from);
      if (from >= 1) {
        QSqlQuery q(db.value().connection());
        QVERIFY(
            q.exec(QStringLiteral("INSERT INTO patients (pseudonym, affected_side, "
                                  "created_at_ms, updated_at_ms) VALUES ('OLD', 'left', 5, 6)")));
        QVERIFY(
            q.exec(QStringLiteral("INSERT INTO sessions (patient_id, game, started_by, "
                                  "started_at_ms, ended_at_ms, status) VALUES "
                                  "(1, 'g', 'x', 10, 20, 'completed')")));
        // A trial as every earlier version stored it: no details column before version 4.
        QVERIFY(q.exec(QStringLiteral(
            "INSERT INTO trials (session_id, trial_index, started_at_ms, ended_at_ms, "
            "target_x_m, target_y_m, target_z_m, gain_db, success, peak_speed_m_s) VALUES "
            "(1, 0, 10, 20, 0.125, 1.25, -0.375, 2.5, 1, 0.75)")));
      }
      if (from >= 2) {
        QSqlQuery q(db.value().connection());
        QVERIFY(q.exec(QStringLiteral(
            "INSERT INTO staircase_runs (patient_id, method, jnd_db, trial_count, levels, "
            "created_at_ms) VALUES (1, 'updown', 4.5, 0, '', 7)")));
        // A calibration as versions 2 to 4 stored it: no censoring flag before version 5.
        QVERIFY(q.exec(
            QStringLiteral("INSERT INTO calibrations (patient_id, created_at_ms, shoulder_width_m, "
                           "left_arm_length_m, right_arm_length_m, eye_height_m, jnd_db) VALUES "
                           "(1, 8, 0.4, 0.6, 0.6, 1.5, 3.25)")));
      }
    }
    auto db = Database::open(DatabaseLocation::sqlite(path));
    QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
    QCOMPARE(db.value().schema_version().value(), latest_schema_version());
    // Same schema as a database created at the latest version.
    QCOMPARE(schema_of(db.value()), fresh_schema);
    if (from >= 1) {
      QCOMPARE(
          scalar(db.value(), QStringLiteral("SELECT pseudonym || '/' || affected_side || '/' || "
                                            "COALESCE(height_m, -1) FROM patients"))
              .toString(),
          QStringLiteral("OLD/left/-1"));
      QCOMPARE(scalar(db.value(), QStringLiteral("SELECT status FROM sessions")).toString(),
               QStringLiteral("completed"));
      // The old trial is kept whole, its details NULL (not an empty text).
      QVERIFY(scalar(db.value(), QStringLiteral("SELECT details FROM trials")).isNull());
      auto trials = TrialRepository(db.value()).list_for_patient(therapist(), 1);
      QVERIFY2(trials.ok(), trials.ok() ? "" : trials.error().c_str());
      QCOMPARE(trials.value().size(), std::size_t{1});
      const TrialRecord& old_trial = trials.value()[0].record;
      QVERIFY(!old_trial.details_json.has_value());
      QCOMPARE(old_trial.gain_db, 2.5);
      QCOMPARE(old_trial.target_pos_world_m.z, -0.375);
      QCOMPARE(old_trial.peak_speed_m_s.value(), 0.75);
      QCOMPARE(old_trial.success, true);
    }
    if (from >= 2) {
      QCOMPARE(scalar(db.value(), QStringLiteral("SELECT jnd_db FROM staircase_runs")).toDouble(),
               4.5);
      // Older JNDs were located ones: their flag is NULL.
      QVERIFY(
          scalar(db.value(), QStringLiteral("SELECT jnd_censored FROM staircase_runs")).isNull());
      QVERIFY(scalar(db.value(), QStringLiteral("SELECT jnd_censored FROM calibrations")).isNull());
      QCOMPARE(scalar(db.value(), QStringLiteral("SELECT jnd_db FROM calibrations")).toDouble(),
               3.25);
    }
  }
}

// Every table's row count, by table name.
std::map<QString, qlonglong> row_counts(const Database& db) {
  std::map<QString, qlonglong> out;
  QSqlQuery tables(db.connection());
  tables.exec(QStringLiteral("SELECT name FROM sqlite_master WHERE type = 'table'"));
  while (tables.next()) {
    const QString name = tables.value(0).toString();
    out[name] = scalar(db, QStringLiteral("SELECT COUNT(*) FROM \"%1\"").arg(name)).toLongLong();
  }
  return out;
}

void TestSchema::a_populated_version_7_database_keeps_every_row() {
  QTemporaryDir dir;
  const std::string path = temp_path(dir, "v7.sqlite");
  std::map<QString, qlonglong> before;
  std::int64_t trial_id = 0;
  {
    OpenOptions v7;
    v7.target_version = 7;
    auto db = Database::open(DatabaseLocation::sqlite(path), v7);
    QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
    QSqlQuery q(db.value().connection());
    // Rows as version 7 stored them: two patients (one with every field), their programs,
    // a session with a trial (details, checksums and motion written by the repository).
    QVERIFY2(q.exec(QStringLiteral(
                 "INSERT INTO patients (pseudonym, full_name, birth_year, sex, handedness, "
                 "affected_side, height_m, notes, created_at_ms, updated_at_ms) VALUES "
                 "('P-7', 'Ann Example', 1948, 'female', 'right', 'left', 1.615, 'n', 5, 6), "
                 "('P-8', NULL, NULL, 'unknown', 'unknown', 'none', NULL, '', 7, 8)")),
             qPrintable(q.lastError().text()));
    QVERIFY2(q.exec(QStringLiteral(
                 "INSERT INTO programs (patient_id, name, games, sessions_per_week, "
                 "trials_per_session, gain_policy, gain_db, min_gain_db, max_gain_db, active, "
                 "created_at_ms) VALUES (1, 'old', 'reaching,self-touch', 3, 40, 'progressive', "
                 "1.5, -3, 6, 1, 9), (2, 'fixed', 'reaching', 2, 20, 'fixed', 0, 0, 0, 0, 10)")),
             qPrintable(q.lastError().text()));
    QVERIFY2(q.exec(QStringLiteral("INSERT INTO sessions (patient_id, program_id, game, "
                                   "started_by, started_at_ms, status) VALUES (1, 1, "
                                   "'reaching', 'x', 100, 'active')")),
             qPrintable(q.lastError().text()));
    TrialRecord t;
    t.session_id = 1;
    t.gain_db = 1.5;
    t.details_json = R"({"note": "kept"})";
    auto trial = TrialRepository(db.value()).commit(therapist(), t);
    QVERIFY2(trial.ok(), trial.ok() ? "" : trial.error().c_str());
    trial_id = trial.value();
    QVERIFY(q.exec(QStringLiteral(
        "UPDATE sessions SET status = 'completed', ended_at_ms = 200 WHERE id = 1")));
    before = row_counts(db.value());
  }
  auto db = Database::open(DatabaseLocation::sqlite(path));
  QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
  QCOMPARE(db.value().schema_version().value(), latest_schema_version());
  // Every row of every table is still there; the audit log is untouched by the migration.
  const std::map<QString, qlonglong> after = row_counts(db.value());
  for (const auto& [table, count] : before) {
    QVERIFY2(after.count(table) == 1, qPrintable(table));
    QCOMPARE(after.at(table), count);
  }
  QCOMPARE(before.at(QStringLiteral("patients")), qlonglong{2});
  // The old patients read back whole, active, with the default body.
  PatientRepository patients(db.value());
  const Patient p = patients.get(therapist(), 1).value();
  QCOMPARE(p.data.full_name.value(), std::string("Ann Example"));
  QCOMPARE(p.data.birth_year.value(), 1948);
  QCOMPARE(p.data.affected_side, std::string("left"));
  QCOMPARE(p.data.height_m.value(), 1.615);
  QCOMPARE(p.created_at_ms, std::int64_t{5});
  QCOMPARE(p.updated_at_ms, std::int64_t{6});
  QVERIFY(!p.archived_at_ms.has_value());
  QCOMPARE(p.data.body_source, std::string("none"));
  QVERIFY(!measured_body(p.data).has_value());
  QCOMPARE(patients.list(therapist()).value().size(), std::size_t{2});
  // The old programs are uniform gains, exactly as prescribed.
  const Program old = ProgramRepository(db.value()).get(therapist(), 1).value();
  QCOMPARE(old.data.distortion, std::string("uniform"));
  QCOMPARE(old.data.strength, 0.0);
  QCOMPARE(old.data.gain_policy, std::string("progressive"));
  QCOMPARE(old.data.gain_db, 1.5);
  QCOMPARE(old.data.games, (std::vector<std::string>{"reaching", "self-touch"}));
  QVERIFY(!ProgramRepository(db.value()).get(therapist(), 2).value().data.active);
  // The trial and its checksummed details are intact.
  auto trials = TrialRepository(db.value()).list_for_session(therapist(), 1);
  QVERIFY2(trials.ok(), trials.ok() ? "" : trials.error().c_str());
  QCOMPARE(trials.value().size(), std::size_t{1});
  QCOMPARE(trials.value()[0].id, trial_id);
  QCOMPARE(trials.value()[0].record.details_json.value(), std::string(R"({"note": "kept"})"));
}

void TestSchema::newer_version_is_refused_untouched() {
  QTemporaryDir dir;
  const std::string path = temp_path(dir, "newer.sqlite");
  {
    auto db = Database::open(DatabaseLocation::sqlite(path));
    QVERIFY(db.ok());
    QSqlQuery q(db.value().connection());
    QVERIFY(q.exec(QStringLiteral("PRAGMA user_version = %1").arg(latest_schema_version() + 1)));
  }
  const std::string before = read_file(path);
  QVERIFY(!before.empty());
  auto db = Database::open(DatabaseLocation::sqlite(path));
  QVERIFY(!db.ok());
  QVERIFY2(db.error().find(path) != std::string::npos, db.error().c_str());
  QVERIFY2(db.error().find("newer") != std::string::npos, db.error().c_str());
  QVERIFY2(db.error().find(std::to_string(latest_schema_version() + 1)) != std::string::npos,
           db.error().c_str());
  QVERIFY(read_file(path) == before);
}

void TestSchema::corrupt_file_is_refused_untouched() {
  QTemporaryDir dir;
  const std::string path = temp_path(dir, "garbage.sqlite");
  {
    std::ofstream out(path, std::ios::binary);
    for (int i = 0; i < 8192; ++i)
      out.put(static_cast<char>((i * 7919) % 251));
  }
  const std::string before = read_file(path);
  auto db = Database::open(DatabaseLocation::sqlite(path));
  QVERIFY(!db.ok());
  QVERIFY2(db.error().find(path) != std::string::npos, db.error().c_str());
  QVERIFY2(db.error().find("not a database") != std::string::npos, db.error().c_str());
  QVERIFY(read_file(path) == before);
  QVERIFY(!std::filesystem::exists(path + "-wal"));
  // A file shorter than an SQLite header.
  const std::string tiny = temp_path(dir, "tiny.sqlite");
  { std::ofstream(tiny, std::ios::binary) << "SQLite"; }
  auto t = Database::open(DatabaseLocation::sqlite(tiny));
  QVERIFY(!t.ok());
  QVERIFY2(t.error().find("shorter than an SQLite header") != std::string::npos, t.error().c_str());
  QCOMPARE(read_file(tiny), std::string("SQLite"));
}

void TestSchema::truncated_file_is_refused_untouched() {
  QTemporaryDir dir;
  const std::string path = temp_path(dir, "cut.sqlite");
  {
    auto db = Database::open(DatabaseLocation::sqlite(path));
    QVERIFY(db.ok());
    QSqlQuery q(db.value().connection());
    for (int i = 0; i < 300; ++i) {
      QVERIFY(q.exec(QStringLiteral("INSERT INTO patients (pseudonym, notes, created_at_ms, "
                                    "updated_at_ms) VALUES ('P%1', '%2', 0, 0)")
                         .arg(i)
                         .arg(QString(200, QLatin1Char('x')))));
    }
  }  // the last connection closes: the WAL is checkpointed into the file
  const auto full = std::filesystem::file_size(path);
  QVERIFY(full > 40000);
  std::filesystem::resize_file(path, full / 2 / 4096 * 4096);
  const std::string before = read_file(path);
  auto db = Database::open(DatabaseLocation::sqlite(path));
  QVERIFY(!db.ok());
  QVERIFY2(db.error().find(path) != std::string::npos, db.error().c_str());
  QVERIFY2(db.error().find("truncated") != std::string::npos, db.error().c_str());
  QVERIFY(read_file(path) == before);
}

void TestSchema::unwritable_or_missing_folder_is_a_clear_error() {
  // /proc refuses new files even to root; a missing folder is refused before SQLite runs.
  for (const std::string& path : {std::string("/proc/egoreach-test.sqlite"),
                                  std::string("/nonexistent-egoreach-folder/clinic.sqlite")}) {
    auto db = Database::open(DatabaseLocation::sqlite(path));
    QVERIFY(!db.ok());
    QVERIFY2(db.error().find(path) != std::string::npos, db.error().c_str());
    QVERIFY2(db.error().find("cannot create database") != std::string::npos, db.error().c_str());
    QVERIFY(!std::filesystem::exists(path));
  }
  if (::geteuid() != 0) {
    QTemporaryDir dir;
    QVERIFY(::chmod(dir.path().toLocal8Bit().constData(), 0500) == 0);
    const std::string path = temp_path(dir, "ro.sqlite");
    auto db = Database::open(DatabaseLocation::sqlite(path));
    ::chmod(dir.path().toLocal8Bit().constData(), 0700);
    QVERIFY(!db.ok());
    QVERIFY2(db.error().find("Permission denied") != std::string::npos, db.error().c_str());
  }
}

void TestSchema::read_only_open_never_creates_or_migrates() {
  QTemporaryDir dir;
  const std::string missing = temp_path(dir, "missing.sqlite");
  OpenOptions ro;
  ro.read_only = true;
  auto none = Database::open(DatabaseLocation::sqlite(missing), ro);
  QVERIFY(!none.ok());
  QVERIFY2(none.error().find("no database at " + missing) != std::string::npos,
           none.error().c_str());
  QVERIFY(!std::filesystem::exists(missing));

  const std::string old = temp_path(dir, "old.sqlite");
  {
    OpenOptions v1;
    v1.target_version = 1;
    QVERIFY(Database::open(DatabaseLocation::sqlite(old), v1).ok());
  }
  // Refused as older than this build's schema, and left at version 1.
  QVERIFY(!Database::open(DatabaseLocation::sqlite(old), ro).ok());
  ro.accept_older_schema = true;
  auto db = Database::open(DatabaseLocation::sqlite(old), ro);
  QVERIFY(db.ok());
  QCOMPARE(db.value().schema_version().value(), 1);
}

QTEST_GUILESS_MAIN(TestSchema)
#include "test_schema.moc"
