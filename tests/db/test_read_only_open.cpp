// Opening without writing: a read-only open writes nothing and creates nothing (the
// database, its -wal and -shm stay byte for byte as they were, the folder keeps its
// files); a log left by a killed process is read in a private view; a database in use is
// read through SQLite's locks; missing, empty and foreign files are refused by every open
// that may not create; a -wal that is not the database's is refused by every open and
// nothing is merged; a change made while a snapshot is read is detected. PostgreSQL:
// read-only connections cannot write, and a database that is not EgoReach's is refused.
// A database at any older schema version is refused by a read-only open, untouched, with
// a message naming it and both versions, and read once a read-write open migrated it.
#include <QtTest>

#include <filesystem>
#include <fstream>

#include <QSqlError>
#include <QSqlQuery>

#include "db_test_support.h"
#include "egoreach/db/maintenance.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/schema.h"
#include "egoreach/db/trials.h"

using namespace egoreach;
using namespace egoreach::db;
using namespace egoreach::db::testing;
namespace fs = std::filesystem;

class TestReadOnlyOpen : public QObject {
  Q_OBJECT
 private slots:
  void an_unused_database_is_read_without_a_trace();
  void a_log_left_by_a_killed_process_is_read_in_a_private_view();
  void a_database_in_use_is_read_through_its_locks();
  void missing_empty_and_foreign_files_are_refused();
  void a_foreign_log_is_refused_and_nothing_is_merged();
  void logs_that_cannot_be_the_databases_are_refused();
  void a_change_while_reading_a_snapshot_is_detected();
  void postgresql_read_only_connections_cannot_write();
  void an_older_schema_is_refused_until_migrated_data();
  void an_older_schema_is_refused_until_migrated();
};

namespace {

OpenOptions read_only() {
  OpenOptions o;
  o.read_only = true;
  return o;
}

OpenOptions existing_only() {
  OpenOptions o;
  o.create_if_missing = false;
  return o;
}

std::vector<std::string> pseudonyms(const Database& db) {
  std::vector<std::string> out;
  auto list = PatientRepository(db).list(therapist());
  if (!list)
    return {list.error()};
  for (const PatientSummary& p : list.value())
    out.push_back(p.pseudonym);
  return out;
}

// A clinic of `patients` patients in `path`, closed (no -wal left).
void make_clinic(const std::string& path, int patients, int trials) {
  auto db = Database::open(DatabaseLocation::sqlite(path));
  QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
  seed_clinic(db.value(), patients, trials);
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

}  // namespace

void TestReadOnlyOpen::an_unused_database_is_read_without_a_trace() {
  QTemporaryDir dir;
  const std::string path = dir.filePath(QStringLiteral("clinic.sqlite")).toStdString();
  make_clinic(path, 2, 3);
  const auto files = folder_listing(dir.path().toStdString());
  const auto digests = database_digests(path);
  {
    auto db = Database::open(DatabaseLocation::sqlite(path), read_only());
    QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
    QCOMPARE(db.value().read_mode(), ReadMode::kImmutable);
    QCOMPARE(pseudonyms(db.value()), (std::vector<std::string>{"S100", "S101"}));
    auto trials = TrialRepository(db.value()).list_for_patient(therapist(), 1);
    QVERIFY(trials.ok());
    QCOMPARE(trials.value().size(), std::size_t{3});
    QVERIFY(db.value().check_unchanged().ok());
    // Writing through it is refused before any SQL.
    auto p = PatientRepository(db.value()).create(therapist(), patient_named("NO"));
    QVERIFY(!p.ok());
    QVERIFY2(p.error().find("read-only") != std::string::npos, p.error().c_str());
  }
  QVERIFY(check_database(path).value().ok());
  QVERIFY(database_digests(path) == digests);
  QCOMPARE(folder_listing(dir.path().toStdString()), files);
}

void TestReadOnlyOpen::a_log_left_by_a_killed_process_is_read_in_a_private_view() {
  QTemporaryDir dir;
  const std::string live = dir.filePath(QStringLiteral("live.sqlite")).toStdString();
  make_clinic(live, 1, 1);
  QTemporaryDir copy_dir;
  const std::string copy = copy_dir.filePath(QStringLiteral("copy.sqlite")).toStdString();
  const std::string copied = copy_with_pending_log(live, copy, {"ONLY-IN-LOG"});
  QVERIFY2(copied.empty(), copied.c_str());
  QVERIFY(fs::file_size(copy + "-wal") > 0);
  const auto files = folder_listing(copy_dir.path().toStdString());
  const auto digests = database_digests(copy);
  {
    auto db = Database::open(DatabaseLocation::sqlite(copy), read_only());
    QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
    QCOMPARE(db.value().read_mode(), ReadMode::kPrivateView);
    // The patient committed only to the log is there: the log was read, not ignored.
    QCOMPARE(pseudonyms(db.value()), (std::vector<std::string>{"ONLY-IN-LOG", "S100"}));
    QVERIFY(db.value().check_unchanged().ok());
  }
  auto report = check_database(copy);
  QVERIFY2(report.ok() && report.value().ok(), report.ok() ? "" : report.error().c_str());
  QVERIFY(database_digests(copy) == digests);  // not merged, -shm not rebuilt
  QCOMPARE(folder_listing(copy_dir.path().toStdString()), files);
  // A read-write open recovers the log as SQLite does.
  auto writer = Database::open(DatabaseLocation::sqlite(copy));
  QVERIFY2(writer.ok(), writer.ok() ? "" : writer.error().c_str());
  QCOMPARE(pseudonyms(writer.value()), (std::vector<std::string>{"ONLY-IN-LOG", "S100"}));
}

void TestReadOnlyOpen::a_database_in_use_is_read_through_its_locks() {
  QTemporaryDir dir;
  const std::string path = dir.filePath(QStringLiteral("clinic.sqlite")).toStdString();
  auto writer = Database::open(DatabaseLocation::sqlite(path));
  QVERIFY(writer.ok());
  seed_clinic(writer.value(), 1, 1);
  auto reader = Database::open(DatabaseLocation::sqlite(path), read_only());
  QVERIFY2(reader.ok(), reader.ok() ? "" : reader.error().c_str());
  QCOMPARE(reader.value().read_mode(), ReadMode::kShared);
  QCOMPARE(pseudonyms(reader.value()), std::vector<std::string>{"S100"});
  // It sees what the writer commits next, as any SQLite reader does.
  QVERIFY(PatientRepository(writer.value()).create(therapist(), patient_named("LATER")).ok());
  QCOMPARE(pseudonyms(reader.value()), (std::vector<std::string>{"LATER", "S100"}));
  QVERIFY(reader.value().check_unchanged().ok());
}

void TestReadOnlyOpen::missing_empty_and_foreign_files_are_refused() {
  QTemporaryDir dir;
  const std::string missing = dir.filePath(QStringLiteral("missing.sqlite")).toStdString();
  const std::string empty = dir.filePath(QStringLiteral("empty.sqlite")).toStdString();
  const std::string garbage = dir.filePath(QStringLiteral("garbage.sqlite")).toStdString();
  const std::string foreign = dir.filePath(QStringLiteral("foreign.sqlite")).toStdString();
  const std::string blank = dir.filePath(QStringLiteral("blank.sqlite")).toStdString();
  write_bytes(empty, "");
  write_bytes(garbage, std::string(8192, 'g'));
  {
    // Another application's SQLite file, and one with no tables at all.
    QSqlDatabase c = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("f"));
    c.setDatabaseName(QString::fromStdString(foreign));
    QVERIFY(c.open());
    QSqlQuery q(c);
    QVERIFY(q.exec(QStringLiteral("CREATE TABLE songs (title TEXT)")));
    QVERIFY(q.exec(QStringLiteral("INSERT INTO songs VALUES ('la')")));
    c.close();
    c.setDatabaseName(QString::fromStdString(blank));
    QVERIFY(c.open());
    QSqlQuery b(c);
    QVERIFY(b.exec(QStringLiteral("CREATE TABLE gone (x)")));
    QVERIFY(b.exec(QStringLiteral("DROP TABLE gone")));
    c.close();
  }
  QSqlDatabase::removeDatabase(QStringLiteral("f"));
  QVERIFY(fs::file_size(blank) > 0);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {missing, "no database at " + missing},
      {empty, "an empty file (0 bytes), not an EgoReach database"},
      {garbage, "not a database"},
      {foreign, "not an EgoReach database"},
      {blank, "an empty database, not an initialised EgoReach database"},
  };
  const auto files = folder_listing(dir.path().toStdString());
  for (const auto& [path, message] : cases) {
    const auto digests = database_digests(path);
    for (const OpenOptions& options : {read_only(), existing_only()}) {
      auto db = Database::open(DatabaseLocation::sqlite(path), options);
      QVERIFY2(!db.ok(), path.c_str());
      QVERIFY2(db.error().find(message) != std::string::npos, db.error().c_str());
      QVERIFY(database_digests(path) == digests);
    }
    auto checked = check_database(path);
    QVERIFY(!checked.ok());
    QVERIFY2(checked.error().find(message) != std::string::npos, checked.error().c_str());
    QVERIFY(database_digests(path) == digests);
  }
  QCOMPARE(folder_listing(dir.path().toStdString()), files);
  // An open that may create initialises what holds nothing, and still refuses the rest.
  for (const std::string& path : {empty, blank}) {
    auto db = Database::open(DatabaseLocation::sqlite(path));
    QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
    QCOMPARE(db.value().schema_version().value(), latest_schema_version());
  }
  for (const std::string& path : {garbage, foreign}) {
    const auto digests = database_digests(path);
    QVERIFY(!Database::open(DatabaseLocation::sqlite(path)).ok());
    QVERIFY(database_digests(path) == digests);
  }
  // Another application's database with a log of its own: asked whose it is on a
  // connection that cannot write, so even its own log is not replayed into it.
  const std::string theirs = dir.filePath(QStringLiteral("theirs.sqlite")).toStdString();
  {
    QSqlDatabase c = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("w"));
    c.setDatabaseName(QString::fromStdString(theirs + ".live"));
    QVERIFY(c.open());
    QSqlQuery q(c);
    QVERIFY(q.exec(QStringLiteral("PRAGMA journal_mode = WAL")));
    QVERIFY(q.exec(QStringLiteral("PRAGMA wal_autocheckpoint = 0")));
    QVERIFY(q.exec(QStringLiteral("CREATE TABLE songs (title TEXT)")));
    QVERIFY(q.exec(QStringLiteral("INSERT INTO songs VALUES ('only in the log')")));
    for (const char* suffix : {"", "-wal", "-shm"})
      fs::copy_file(theirs + ".live" + suffix, theirs + suffix);
    c.close();
  }
  QSqlDatabase::removeDatabase(QStringLiteral("w"));
  QVERIFY(fs::file_size(theirs + "-wal") > 0);
  const auto their_digests = database_digests(theirs);
  for (const OpenOptions& options : {OpenOptions{}, existing_only(), read_only()}) {
    auto db = Database::open(DatabaseLocation::sqlite(theirs), options);
    QVERIFY(!db.ok());
    QVERIFY2(db.error().find("not an EgoReach database") != std::string::npos, db.error().c_str());
    QVERIFY(database_digests(theirs) == their_digests);
  }
}

void TestReadOnlyOpen::a_foreign_log_is_refused_and_nothing_is_merged() {
  QTemporaryDir dir;
  const std::string clinic = dir.filePath(QStringLiteral("clinic.sqlite")).toStdString();
  make_clinic(clinic, 3, 4);
  // Another EgoReach clinic (same schema, same page size), its log as a killed game left it.
  QTemporaryDir other_dir;
  const std::string other = other_dir.filePath(QStringLiteral("other.sqlite")).toStdString();
  make_clinic(other, 1, 2);
  const std::string other_copy = other_dir.filePath(QStringLiteral("copy.sqlite")).toStdString();
  QVERIFY(copy_with_pending_log(other, other_copy, {"OTHER"}).empty());
  for (const char* with_shm : {"without its -shm", "with its -shm"}) {
    fs::copy_file(other_copy + "-wal", clinic + "-wal", fs::copy_options::overwrite_existing);
    if (std::string(with_shm) == "with its -shm")
      fs::copy_file(other_copy + "-shm", clinic + "-shm", fs::copy_options::overwrite_existing);
    const auto files = folder_listing(dir.path().toStdString());
    const auto digests = database_digests(clinic);
    for (const OpenOptions& options : {read_only(), existing_only(), OpenOptions{}}) {
      auto db = Database::open(DatabaseLocation::sqlite(clinic), options);
      QVERIFY2(!db.ok(), with_shm);
      QVERIFY2(db.error().find(clinic + "-wal") != std::string::npos &&
                   db.error().find("does not belong to this database") != std::string::npos,
               db.error().c_str());
    }
    QVERIFY(!check_database(clinic).ok());
    QTemporaryDir out;
    QVERIFY(!backup_database(clinic, out.filePath(QStringLiteral("b.sqlite")).toStdString()).ok());
    QVERIFY(folder_listing(out.path().toStdString()).empty());
    QVERIFY(database_digests(clinic) == digests);
    QCOMPARE(folder_listing(dir.path().toStdString()), files);
  }
  // Moved away, the clinic is whole.
  fs::remove(clinic + "-wal");
  fs::remove(clinic + "-shm");
  auto report = check_database(clinic);
  QVERIFY(report.ok() && report.value().ok());
}

void TestReadOnlyOpen::logs_that_cannot_be_the_databases_are_refused() {
  QTemporaryDir dir;
  const std::string clinic = dir.filePath(QStringLiteral("clinic.sqlite")).toStdString();
  make_clinic(clinic, 1, 1);
  const std::string copy = dir.filePath(QStringLiteral("copy.sqlite")).toStdString();
  QVERIFY(copy_with_pending_log(clinic, copy, {"X"}).empty());
  const std::string log = read_file(copy + "-wal");
  QVERIFY(log.size() > 32);
  // A log of a database with another page size.
  const std::string big = dir.filePath(QStringLiteral("big.sqlite")).toStdString();
  {
    QSqlDatabase c = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("b"));
    c.setDatabaseName(QString::fromStdString(big));
    QVERIFY(c.open());
    QSqlQuery q(c);
    QVERIFY(q.exec(QStringLiteral("PRAGMA page_size = 8192")));
    QVERIFY(q.exec(QStringLiteral("PRAGMA journal_mode = WAL")));
    QVERIFY(q.exec(QStringLiteral("PRAGMA wal_autocheckpoint = 0")));
    QVERIFY(q.exec(QStringLiteral("CREATE TABLE t (x)")));
    QVERIFY(q.exec(QStringLiteral("INSERT INTO t VALUES (1)")));
    fs::copy_file(big + "-wal", dir.filePath(QStringLiteral("big.wal")).toStdString());
    c.close();
  }
  QSqlDatabase::removeDatabase(QStringLiteral("b"));
  std::string damaged_header = log;
  damaged_header[17] = static_cast<char>(damaged_header[17] ^ 0x01);  // salt-1
  const std::vector<std::pair<std::string, std::string>> cases = {
      {std::string(4096, 'w'), "not an SQLite write-ahead log"},
      {log.substr(0, 20), "shorter than its header"},
      {damaged_header, "its header fails its checksum"},
      {read_file(dir.filePath(QStringLiteral("big.wal")).toStdString()),
       "its page size is 8192 bytes, the database's 4096"},
  };
  for (const auto& [bytes, message] : cases) {
    write_bytes(clinic + "-wal", bytes);
    const auto digests = database_digests(clinic);
    for (const OpenOptions& options : {read_only(), OpenOptions{}}) {
      auto db = Database::open(DatabaseLocation::sqlite(clinic), options);
      QVERIFY(!db.ok());
      QVERIFY2(db.error().find(message) != std::string::npos, db.error().c_str());
      QVERIFY2(db.error().find(clinic + "-wal") != std::string::npos, db.error().c_str());
    }
    QVERIFY(database_digests(clinic) == digests);
  }
  // An empty -wal holds nothing to replay: it is no reason to refuse.
  write_bytes(clinic + "-wal", "");
  QVERIFY(Database::open(DatabaseLocation::sqlite(clinic), read_only()).ok());

  // A log of five transactions damaged in the first: SQLite would drop all five, four of
  // them flushed after it. Damage in the last one only is what a crash leaves: accepted,
  // that transaction dropped as SQLite does.
  const std::string five = dir.filePath(QStringLiteral("five.sqlite")).toStdString();
  QVERIFY(copy_with_pending_log(clinic, five, {"T1", "T2", "T3", "T4", "T5"}).empty());
  const std::string good_log = read_file(five + "-wal");
  const std::size_t frame_bytes = 24 + 4096;
  const std::size_t frames = (good_log.size() - 32) / frame_bytes;
  QVERIFY(frames >= 5);
  std::string early = good_log;
  early[32 + 24 + 200] = static_cast<char>(early[32 + 24 + 200] ^ 0x20);  // frame 1's page
  write_bytes(five + "-wal", early);
  for (const OpenOptions& options : {read_only(), OpenOptions{}}) {
    auto db = Database::open(DatabaseLocation::sqlite(five), options);
    QVERIFY(!db.ok());
    QVERIFY2(db.error().find("is damaged: frame 1 fails its checksum") != std::string::npos,
             db.error().c_str());
  }
  // Damage in frame 1's header outside the checksummed bytes: a salt, or a zero page number.
  // SQLite takes either as the end of the log and would drop the five transactions.
  for (const std::size_t at : {std::size_t{32 + 8}, std::size_t{32 + 15}}) {
    std::string salt = good_log;
    salt[at] = static_cast<char>(salt[at] ^ 0x01);
    write_bytes(five + "-wal", salt);
    auto db = Database::open(DatabaseLocation::sqlite(five), read_only());
    QVERIFY(!db.ok());
    QVERIFY2(db.error().find("is damaged: frame 1 has a damaged salt or page number") !=
                 std::string::npos,
             db.error().c_str());
  }
  std::string zero_page = good_log;
  zero_page.replace(32, 4, std::string(4, '\0'));
  write_bytes(five + "-wal", zero_page);
  {
    auto db = Database::open(DatabaseLocation::sqlite(five), read_only());
    QVERIFY(!db.ok());
    QVERIFY2(db.error().find("is damaged: frame 1 has a damaged salt or page number") !=
                 std::string::npos,
             db.error().c_str());
  }
  // The commit frames of the five transactions.
  std::vector<std::size_t> commits;
  for (std::size_t f = 0; f < frames; ++f) {
    const std::size_t at = 32 + f * frame_bytes + 4;
    if (good_log[at] != 0 || good_log[at + 1] != 0 || good_log[at + 2] != 0 ||
        good_log[at + 3] != 0)
      commits.push_back(f);
  }
  QCOMPARE(commits.size(), std::size_t{5});
  // T4's commit frame damaged: T4 and T5 would be dropped, T5 committed after it.
  std::string fourth = good_log;
  const std::size_t in_fourth = 32 + commits[3] * frame_bytes + 24 + 300;
  fourth[in_fourth] = static_cast<char>(fourth[in_fourth] ^ 0x01);
  write_bytes(five + "-wal", fourth);
  {
    auto db = Database::open(DatabaseLocation::sqlite(five), read_only());
    QVERIFY(!db.ok());
    QVERIFY2(db.error().find("frame " + std::to_string(commits[3] + 1) +
                             " fails its checksum, and the 2 committed transactions") !=
                 std::string::npos,
             db.error().c_str());
  }
  // Only frame 1's stored checksum damaged: the frames after it are still known intact by
  // the checksum frame 1 should have had.
  std::string checksum_only = good_log;
  checksum_only[32 + 17] = static_cast<char>(checksum_only[32 + 17] ^ 0x40);
  write_bytes(five + "-wal", checksum_only);
  {
    auto db = Database::open(DatabaseLocation::sqlite(five), read_only());
    QVERIFY(!db.ok());
    QVERIFY2(db.error().find("frame 1 fails its checksum, and the 5 committed transactions") !=
                 std::string::npos,
             db.error().c_str());
  }
  std::string late = good_log;
  const std::size_t last = 32 + (frames - 1) * frame_bytes + 24 + 100;
  late[last] = static_cast<char>(late[last] ^ 0x20);
  write_bytes(five + "-wal", late);
  auto db = Database::open(DatabaseLocation::sqlite(five), read_only());
  QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
  // X was added to the clinic by the first copy above; T5 is dropped.
  QCOMPARE(pseudonyms(db.value()), (std::vector<std::string>{"S100", "T1", "T2", "T3", "T4", "X"}));
}

void TestReadOnlyOpen::a_change_while_reading_a_snapshot_is_detected() {
  QTemporaryDir dir;
  const std::string path = dir.filePath(QStringLiteral("clinic.sqlite")).toStdString();
  make_clinic(path, 1, 1);
  auto reader = Database::open(DatabaseLocation::sqlite(path), read_only());
  QVERIFY(reader.ok());
  QCOMPARE(reader.value().read_mode(), ReadMode::kImmutable);
  QVERIFY(reader.value().check_unchanged().ok());
  {
    // Another process's write lands in the file when it closes (its checkpoint).
    auto writer = Database::open(DatabaseLocation::sqlite(path));
    QVERIFY(writer.ok());
    QVERIFY(PatientRepository(writer.value()).create(therapist(), patient_named("NEW")).ok());
  }
  Status changed = reader.value().check_unchanged();
  QVERIFY(!changed.ok());
  QVERIFY2(
      changed.error().find("changed the database while it was being read") != std::string::npos,
      changed.error().c_str());
}

void TestReadOnlyOpen::postgresql_read_only_connections_cannot_write() {
  ScratchDatabase scratch(Backend::kPostgres);
  EGOREACH_REQUIRE_BACKEND(scratch);
  // A new server database holds nothing: only an open that may create initialises it.
  for (const OpenOptions& options : {read_only(), existing_only()}) {
    auto db = Database::open(scratch.location(), options);
    QVERIFY(!db.ok());
    QVERIFY2(db.error().find("an empty database") != std::string::npos, db.error().c_str());
  }
  {
    auto db = Database::open(scratch.location());
    QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
    seed_clinic(db.value(), 1, 1);
  }
  auto db = Database::open(scratch.location(), read_only());
  QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
  QCOMPARE(db.value().read_mode(), ReadMode::kServer);
  QCOMPARE(pseudonyms(db.value()), std::vector<std::string>{"S100"});
  // The server itself refuses a write on this connection, not only the repositories.
  QSqlQuery q(db.value().connection());
  QVERIFY(
      !q.exec(QStringLiteral("INSERT INTO patients (pseudonym, created_at_ms, "
                             "updated_at_ms) VALUES ('NO', 0, 0)")));
  QVERIFY2(q.lastError().text().contains(QStringLiteral("read-only")),
           qPrintable(q.lastError().text()));
  // Tables of another application: not an EgoReach database.
  ScratchDatabase other(Backend::kPostgres);
  {
    auto admin = Database::open(other.location());  // initialises it
    QVERIFY(admin.ok());
    QSqlQuery drop(admin.value().connection());
    QVERIFY(drop.exec(QStringLiteral("DROP TABLE egoreach_schema_version")));
  }
  auto foreign = Database::open(other.location(), existing_only());
  QVERIFY(!foreign.ok());
  QVERIFY2(foreign.error().find("not an EgoReach database") != std::string::npos,
           foreign.error().c_str());
}

void TestReadOnlyOpen::an_older_schema_is_refused_until_migrated_data() {
  QTest::addColumn<int>("backend");
  QTest::addColumn<int>("version");
  for (int v : schema_versions()) {
    if (v == latest_schema_version())
      continue;
    QTest::addRow("sqlite v%d", v) << static_cast<int>(Backend::kSqlite) << v;
    QTest::addRow("postgresql v%d", v) << static_cast<int>(Backend::kPostgres) << v;
  }
}

void TestReadOnlyOpen::an_older_schema_is_refused_until_migrated() {
  QFETCH(int, backend);
  QFETCH(int, version);
  ScratchDatabase scratch(static_cast<Backend>(backend));
  EGOREACH_REQUIRE_BACKEND(scratch);
  {
    OpenOptions old;
    old.target_version = version;
    auto db = Database::open(scratch.location(), old);
    QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
    insert_old_patient(db.value(), "OLD1");
  }
  const bool sqlite = scratch.location().backend == Backend::kSqlite;
  const std::string path = scratch.location().sqlite_path;
  const auto before = sqlite ? database_digests(path) : std::map<std::string, std::string>{};
  auto refused = Database::open(scratch.location(), read_only());
  QVERIFY(!refused.ok());
  const std::string& e = refused.error();
  QVERIFY2(e.find(scratch.location().describe()) != std::string::npos, e.c_str());
  QVERIFY2(e.find("schema version " + std::to_string(version) + ",") != std::string::npos,
           e.c_str());
  QVERIFY2(e.find("this build's " + std::to_string(latest_schema_version())) != std::string::npos,
           e.c_str());
  QVERIFY2(e.find("open it read-write once") != std::string::npos, e.c_str());
  if (sqlite)
    QCOMPARE(database_digests(path), before);
  {
    // Maintenance reads any version, as it is.
    OpenOptions any = read_only();
    any.accept_older_schema = true;
    auto db = Database::open(scratch.location(), any);
    QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
    QCOMPARE(db.value().schema_version().value(), version);
  }
  if (sqlite)
    QCOMPARE(database_digests(path), before);
  QVERIFY(Database::open(scratch.location(), existing_only()).ok());
  auto db = Database::open(scratch.location(), read_only());
  QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
  QCOMPARE(pseudonyms(db.value()), std::vector<std::string>{"OLD1"});
}

QTEST_GUILESS_MAIN(TestReadOnlyOpen)
#include "test_read_only_open.moc"
