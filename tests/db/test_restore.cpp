// Restore that cannot destroy: every backup that is not a sound EgoReach database of a
// known version (missing, empty, not SQLite, another application's, newer, damaged, with a
// foreign log, the database itself) and every target that is not one (or is in use) is
// refused, and the target, its -wal and -shm, the backup and both folders stay byte for
// byte as they were. A restore keeps the replaced database as a dated owner-only safety
// copy, says what it replaced and what it restored (counted independently here), migrates
// an older backup, and replaces a damaged database, its damage record moving with it.
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <regex>

#include <QSqlError>
#include <QSqlQuery>

#include "db_test_support.h"
#include "egoreach/db/maintenance.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/row_checksums.h"
#include "egoreach/db/schema.h"
#include "egoreach/db/sessions.h"

using namespace egoreach;
using namespace egoreach::db;
using namespace egoreach::db::testing;
namespace fs = std::filesystem;

class TestRestore : public QObject {
  Q_OBJECT
 private slots:
  void backups_that_are_not_sound_are_refused_and_change_nothing();
  void targets_that_are_not_egoreach_or_in_use_are_refused();
  void restore_keeps_a_safety_copy_and_says_what_it_replaced();
  void an_older_backup_is_migrated_into_a_new_file();
  void a_damaged_database_is_replaced_and_its_record_moves();
};

namespace {

void make_clinic(const std::string& path, int patients, int trials) {
  auto db = Database::open(DatabaseLocation::sqlite(path));
  QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
  seed_clinic(db.value(), patients, trials);
}

// Independent counts and content of a database file, read with plain SQL.
struct Content {
  qlonglong patients = -1, sessions = -1, trials = -1;
  QStringList pseudonyms;
  QString recordings;  // every recording's id and bytes, hashed
  bool operator==(const Content&) const = default;
};
Content content_of(const std::string& path) {
  Content c;
  auto db = Database::open(DatabaseLocation::sqlite(path), read_only_options());
  if (!db)
    return c;
  QSqlQuery q(db.value().connection());
  q.exec(
      QStringLiteral("SELECT (SELECT COUNT(*) FROM patients), (SELECT COUNT(*) FROM "
                     "sessions), (SELECT COUNT(*) FROM trials)"));
  if (q.next()) {
    c.patients = q.value(0).toLongLong();
    c.sessions = q.value(1).toLongLong();
    c.trials = q.value(2).toLongLong();
  }
  q.exec(QStringLiteral("SELECT pseudonym FROM patients ORDER BY id"));
  while (q.next())
    c.pseudonyms << q.value(0).toString();
  QCryptographicHash hash(QCryptographicHash::Sha256);
  q.exec(QStringLiteral("SELECT id, data FROM motion_recordings ORDER BY id"));
  while (q.next()) {
    hash.addData(QByteArray::number(q.value(0).toLongLong()));
    hash.addData(q.value(1).toByteArray());
  }
  c.recordings = QString::fromLatin1(hash.result().toHex());
  return c;
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// Everything a refused restore must leave as it was.
struct Snapshot {
  std::map<std::string, std::string> digests;
  std::vector<std::string> target_folder, backup_folder;
  bool operator==(const Snapshot&) const = default;
};
Snapshot snapshot(const std::string& target, const std::string& backup) {
  Snapshot s;
  s.digests = database_digests(target);
  for (const auto& [path, digest] : database_digests(backup))
    s.digests[path] = digest;
  s.target_folder = folder_listing(fs::path(target).parent_path().string());
  s.backup_folder = folder_listing(fs::path(backup).parent_path().string());
  return s;
}

}  // namespace

void TestRestore::backups_that_are_not_sound_are_refused_and_change_nothing() {
  QTemporaryDir target_dir, backup_dir;
  // The clinic to protect, with a log a killed game left (so -wal and -shm exist too).
  const std::string seed = target_dir.filePath(QStringLiteral("seed.sqlite")).toStdString();
  make_clinic(seed, 3, 2);
  const std::string clinic = target_dir.filePath(QStringLiteral("clinic.sqlite")).toStdString();
  QVERIFY(copy_with_pending_log(seed, clinic, {"IN-LOG"}).empty());
  for (const char* suffix : {"", "-wal", "-shm"})
    fs::remove(seed + suffix);
  const Content before = content_of(clinic);
  QCOMPARE(before.patients, 4LL);

  auto in_backups = [&](const char* name) {
    return backup_dir.filePath(QString::fromUtf8(name)).toStdString();
  };
  write_bytes(in_backups("empty.sqlite"), "");
  write_bytes(in_backups("garbage.sqlite"), std::string(5000, 'z'));
  {
    QSqlDatabase c = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("x"));
    c.setDatabaseName(QString::fromStdString(in_backups("foreign.sqlite")));
    QVERIFY(c.open());
    QSqlQuery q(c);
    QVERIFY(q.exec(QStringLiteral("CREATE TABLE t (x)")));
    c.close();
    c.setDatabaseName(QString::fromStdString(in_backups("blank.sqlite")));
    QVERIFY(c.open());
    QSqlQuery b(c);
    QVERIFY(b.exec(QStringLiteral("CREATE TABLE gone (x)")));
    QVERIFY(b.exec(QStringLiteral("DROP TABLE gone")));
    c.close();
  }
  QSqlDatabase::removeDatabase(QStringLiteral("x"));
  make_clinic(in_backups("newer.sqlite"), 1, 1);
  {
    auto db = Database::open(DatabaseLocation::sqlite(in_backups("newer.sqlite")));
    QSqlQuery q(db.value().connection());
    QVERIFY(q.exec(QStringLiteral("PRAGMA user_version = 99")));
  }
  make_clinic(in_backups("damaged.sqlite"), 2, 2);
  {
    auto db = Database::open(DatabaseLocation::sqlite(in_backups("damaged.sqlite")));
    QSqlQuery q(db.value().connection());
    QVERIFY(q.exec(QStringLiteral("UPDATE trials SET details = '{}' WHERE id = 2")));
  }
  make_clinic(in_backups("foreign-log.sqlite"), 2, 2);
  {
    QTemporaryDir other;
    const std::string o = other.filePath(QStringLiteral("o.sqlite")).toStdString();
    const std::string oc = other.filePath(QStringLiteral("oc.sqlite")).toStdString();
    make_clinic(o, 1, 3);
    QVERIFY(copy_with_pending_log(o, oc, {"OTHER"}).empty());
    fs::copy_file(oc + "-wal", in_backups("foreign-log.sqlite") + "-wal");
  }
  const std::vector<std::pair<std::string, std::string>> refused = {
      {in_backups("missing.sqlite"), "no database at"},
      {in_backups("empty.sqlite"), "an empty file (0 bytes)"},
      {in_backups("garbage.sqlite"), "not a database"},
      {in_backups("foreign.sqlite"), "not an EgoReach database"},
      {in_backups("blank.sqlite"), "an empty database"},
      {in_backups("newer.sqlite"), "newer"},
      {in_backups("damaged.sqlite"), "table trials id 2"},
      {in_backups("foreign-log.sqlite"), "does not belong to this database"},
      {clinic, "is the database itself"},
  };
  for (const auto& [backup, message] : refused) {
    const Snapshot was = snapshot(clinic, backup);
    int progress_calls = 0;
    auto r = restore_database(backup, clinic, [&](int, int) { ++progress_calls; });
    QVERIFY2(!r.ok(), backup.c_str());
    QVERIFY2(r.error().find(message) != std::string::npos, r.error().c_str());
    QVERIFY2(r.error().find("nothing was changed") != std::string::npos, r.error().c_str());
    QCOMPARE(progress_calls, 0);
    QVERIFY2(snapshot(clinic, backup) == was, backup.c_str());
  }
  QVERIFY(content_of(clinic) == before);
}

void TestRestore::targets_that_are_not_egoreach_or_in_use_are_refused() {
  QTemporaryDir dir;
  const std::string backup = dir.filePath(QStringLiteral("backup.sqlite")).toStdString();
  make_clinic(backup, 1, 1);
  const std::string garbage = dir.filePath(QStringLiteral("garbage.sqlite")).toStdString();
  const std::string empty = dir.filePath(QStringLiteral("empty.sqlite")).toStdString();
  const std::string foreign = dir.filePath(QStringLiteral("foreign.sqlite")).toStdString();
  write_bytes(garbage, std::string(8192, 'q'));
  write_bytes(empty, "");
  {
    QSqlDatabase c = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("y"));
    c.setDatabaseName(QString::fromStdString(foreign));
    QVERIFY(c.open());
    QSqlQuery q(c);
    QVERIFY(q.exec(QStringLiteral("CREATE TABLE photos (x)")));
    c.close();
  }
  QSqlDatabase::removeDatabase(QStringLiteral("y"));
  for (const std::string& target : {garbage, empty, foreign}) {
    const Snapshot was = snapshot(target, backup);
    auto r = restore_database(backup, target);
    QVERIFY(!r.ok());
    QVERIFY2(r.error().find("refusing to replace " + target) != std::string::npos,
             r.error().c_str());
    QVERIFY(snapshot(target, backup) == was);
  }
  // A clinic another connection has open (a dashboard, a game) is not replaced under it.
  const std::string live = dir.filePath(QStringLiteral("live.sqlite")).toStdString();
  make_clinic(live, 2, 1);
  auto user = Database::open(DatabaseLocation::sqlite(live));
  QVERIFY(user.ok());
  const Content before = content_of(live);
  const auto files = folder_listing(dir.path().toStdString());
  auto r = restore_database(backup, live);
  QVERIFY(!r.ok());
  QVERIFY2(r.error().find("in use by another process") != std::string::npos, r.error().c_str());
  QCOMPARE(folder_listing(dir.path().toStdString()), files);
  QVERIFY(content_of(live) == before);
}

void TestRestore::restore_keeps_a_safety_copy_and_says_what_it_replaced() {
  QTemporaryDir dir;
  const std::string clinic = dir.filePath(QStringLiteral("clinic.sqlite")).toStdString();
  const std::string backup = dir.filePath(QStringLiteral("backup.sqlite")).toStdString();
  make_clinic(backup, 2, 3);
  const std::string backup_digest = file_digest(backup);
  make_clinic(clinic, 3, 2);
  {
    auto db = Database::open(DatabaseLocation::sqlite(clinic));
    QVERIFY(PatientRepository(db.value()).create(therapist(), patient_named("NEWER")).ok());
  }
  const Content old_content = content_of(clinic);
  const Content backup_content = content_of(backup);
  QCOMPARE(old_content.patients, 4LL);
  QCOMPARE(backup_content.patients, 2LL);

  int last_done = -1, last_total = -2;
  auto r = restore_database(backup, clinic, [&](int done, int total) {
    last_done = done;
    last_total = total;
  });
  QVERIFY2(r.ok(), r.ok() ? "" : r.error().c_str());
  QCOMPARE(last_done, last_total);
  const RestoreReport& report = r.value();
  // What it says it replaced and restored, against independent counts.
  QVERIFY(report.before.has_value());
  QCOMPARE(report.before->patients, old_content.patients);
  QCOMPARE(report.before->sessions, old_content.sessions);
  QCOMPARE(report.before->trials, old_content.trials);
  QCOMPARE(report.restored.patients, backup_content.patients);
  QCOMPARE(report.restored.sessions, backup_content.sessions);
  QCOMPARE(report.restored.trials, backup_content.trials);
  QCOMPARE(report.restored.schema_version, latest_schema_version());
  // The database is now the backup's content; the backup is untouched.
  QVERIFY(content_of(clinic) == backup_content);
  QCOMPARE(file_digest(backup), backup_digest);
  auto check = check_database(clinic);
  QVERIFY(check.ok() && check.value().ok());
  // The replaced database is kept beside it, dated, owner-only, whole.
  QVERIFY(report.safety_copy.has_value());
  const std::string safety = *report.safety_copy;
  QCOMPARE(fs::path(safety).parent_path(), fs::path(clinic).parent_path());
  QVERIFY2(std::regex_match(fs::path(safety).filename().string(),
                            std::regex(R"(clinic\.before-restore-\d{8}T\d{6}Z\.sqlite)")),
           safety.c_str());
  QCOMPARE(static_cast<int>(fs::status(safety).permissions() & fs::perms::all),
           static_cast<int>(fs::perms::owner_read | fs::perms::owner_write));
  QVERIFY(content_of(safety) == old_content);
  QVERIFY(check_database(safety).value().ok());
  // Nothing else is left behind: no temporary copies.
  std::vector<std::string> expected = {"backup.sqlite", "clinic.sqlite",
                                       fs::path(safety).filename().string()};
  std::sort(expected.begin(), expected.end());
  std::vector<std::string> files;
  for (const std::string& f : folder_listing(dir.path().toStdString())) {
    if (f.find("-sessions.lock") == std::string::npos)
      files.push_back(f);
  }
  QCOMPARE(files, expected);
  // A second restore the same second keeps another copy, never overwriting the first.
  auto again = restore_database(backup, clinic);
  QVERIFY(again.ok());
  QVERIFY(again.value().safety_copy != report.safety_copy);
  QVERIFY(content_of(safety) == old_content);
}

void TestRestore::an_older_backup_is_migrated_into_a_new_file() {
  QTemporaryDir dir;
  const std::string backup = dir.filePath(QStringLiteral("v4.sqlite")).toStdString();
  {
    OpenOptions v4;
    v4.target_version = 4;
    auto db = Database::open(DatabaseLocation::sqlite(backup), v4);
    QVERIFY(db.ok());
    const std::int64_t p = insert_old_patient(db.value(), "OLD");
    auto s = SessionRepository(db.value()).start(therapist(), p, std::nullopt, "g", 10).value();
    QSqlQuery q(db.value().connection());
    QVERIFY(q.exec(QStringLiteral("INSERT INTO trials (session_id, trial_index, started_at_ms, "
                                  "ended_at_ms, target_x_m, target_y_m, target_z_m, gain_db, "
                                  "success, details) VALUES (%1, 0, 10, 20, 0, 1, 0, 1, 1, "
                                  "'{\"old\": true}')")
                       .arg(s.id)));
    QVERIFY(
        q.exec(QStringLiteral("INSERT INTO motion_recordings (trial_id, format_version, "
                              "joint_count, frame_count, data) VALUES (1, 1, 1, 0, "
                              "x'0102030405')")));
  }
  const std::string backup_digest = file_digest(backup);
  const std::string target = dir.filePath(QStringLiteral("new.sqlite")).toStdString();
  auto r = restore_database(backup, target);
  QVERIFY2(r.ok(), r.ok() ? "" : r.error().c_str());
  QVERIFY(!r.value().before.has_value());
  QVERIFY(!r.value().safety_copy.has_value());
  QCOMPARE(r.value().restored.schema_version, latest_schema_version());
  QCOMPARE(r.value().restored.trials, std::int64_t{1});
  QCOMPARE(file_digest(backup), backup_digest);
  QCOMPARE(static_cast<int>(fs::status(target).permissions() & fs::perms::all),
           static_cast<int>(fs::perms::owner_read | fs::perms::owner_write));
  auto db = Database::open(DatabaseLocation::sqlite(target), read_only_options());
  QVERIFY(db.ok());
  QSqlQuery q(db.value().connection());
  QVERIFY(q.exec(QStringLiteral("SELECT data_sha256 FROM motion_recordings")) && q.next());
  QCOMPARE(q.value(0).toString().toStdString(), checksum_of(std::string("\1\2\3\4\5", 5)));
  QVERIFY(q.exec(QStringLiteral("SELECT details_sha256 FROM trials")) && q.next());
  QCOMPARE(q.value(0).toString().toStdString(), checksum_of("{\"old\": true}"));
  // The session the backup still had running was interrupted: no live process owns it.
  QVERIFY(q.exec(QStringLiteral("SELECT status FROM sessions")) && q.next());
  QCOMPARE(q.value(0).toString(), QStringLiteral("interrupted"));
}

void TestRestore::a_damaged_database_is_replaced_and_its_record_moves() {
  QTemporaryDir dir;
  const std::string clinic = dir.filePath(QStringLiteral("clinic.sqlite")).toStdString();
  const std::string backup = dir.filePath(QStringLiteral("backup.sqlite")).toStdString();
  make_clinic(clinic, 2, 2);
  QVERIFY(backup_database(clinic, backup).ok());
  {
    auto db = Database::open(DatabaseLocation::sqlite(clinic));
    QSqlQuery q(db.value().connection());
    QVERIFY(q.exec(QStringLiteral("UPDATE motion_recordings SET data = x'00' WHERE id = 3")));
  }
  auto check = check_database(clinic);
  QVERIFY(check.ok() && !check.value().ok());
  QVERIFY(fs::exists(clinic + "-damaged"));
  QVERIFY(!Database::open(DatabaseLocation::sqlite(clinic)).ok());
  // A backup of the damaged database is refused: its copy fails the check.
  const std::string second = dir.filePath(QStringLiteral("second.sqlite")).toStdString();
  Status b = backup_database(clinic, second);
  QVERIFY(!b.ok());
  QVERIFY2(b.error().find("table motion_recordings id 3") != std::string::npos, b.error().c_str());
  QVERIFY(!fs::exists(second));

  auto r = restore_database(backup, clinic);
  QVERIFY2(r.ok(), r.ok() ? "" : r.error().c_str());
  const std::string safety = r.value().safety_copy.value();
  QVERIFY(!fs::exists(clinic + "-damaged"));
  QVERIFY(fs::exists(safety + "-damaged"));
  QVERIFY(read_file(safety + "-damaged").find("table motion_recordings id 3") != std::string::npos);
  QVERIFY(check_database(clinic).value().ok());
  QVERIFY(Database::open(DatabaseLocation::sqlite(clinic)).ok());
  // The safety copy is the damaged database as it was.
  OpenOptions no_record = read_only_options();
  auto kept = Database::open(DatabaseLocation::sqlite(safety), no_record);
  QVERIFY(kept.ok());
  auto kept_check = check_database(kept.value());
  QCOMPARE(kept_check.value().damaged_rows.size(), std::size_t{1});
}

QTEST_GUILESS_MAIN(TestRestore)
#include "test_restore.moc"
