// Row checksums (schema version 7): SHA-256 of the stored bytes of every motion recording
// and trial details, written with the row, computed by the migration for rows that existed
// before, verified on every read (an error naming table, row, trial and session, and no
// write afterwards) and by the check, on SQLite and PostgreSQL. On SQLite, random bytes
// written into the pages that hold recordings and details are found, row by row, exactly
// where the stored bytes differ.
#include <QtTest>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include <QSqlError>
#include <QSqlQuery>

#include "db_test_support.h"
#include "egoreach/db/accounts.h"
#include "egoreach/db/maintenance.h"
#include "egoreach/db/row_checksums.h"
#include "egoreach/db/schema.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"

using namespace egoreach;
using namespace egoreach::db;
using namespace egoreach::db::testing;
namespace fs = std::filesystem;

Q_DECLARE_METATYPE(egoreach::db::Backend)

class TestRowChecksums : public QObject {
  Q_OBJECT
 private slots:
  void checksum_is_sha256_of_the_stored_bytes();
  void commit_writes_the_checksums_of_what_is_stored_data() { backends(); }
  void commit_writes_the_checksums_of_what_is_stored();
  void migration_7_computes_checksums_of_existing_rows_data() { backends(); }
  void migration_7_computes_checksums_of_existing_rows();
  void damaged_rows_are_named_errors_and_stop_writes_data() { backends(); }
  void damaged_rows_are_named_errors_and_stop_writes();
  void damage_found_is_recorded_until_a_clean_check();
  void damaged_enumerations_are_errors_not_aborts();
  void random_bytes_in_recording_and_detail_pages_are_found();

 private:
  static void backends() {
    QTest::addColumn<Backend>("backend");
    QTest::newRow("sqlite") << Backend::kSqlite;
    QTest::newRow("postgresql") << Backend::kPostgres;
  }
};

namespace {

QVariant scalar(const Database& db, const QString& sql) {
  QSqlQuery q(db.connection());
  if (!q.exec(sql) || !q.next())
    return {};
  return q.value(0);
}

bool exec(const Database& db, const QString& sql, const QVariantList& binds = {}) {
  QSqlQuery q(db.connection());
  q.prepare(sql);
  for (const QVariant& b : binds)
    q.addBindValue(b);
  const bool ok = q.exec();
  if (!ok)
    qWarning("%s: %s", qPrintable(sql), qPrintable(q.lastError().text()));
  return ok;
}

std::string bytes_of(const QVariant& v) {
  const QByteArray b = v.typeId() == QMetaType::QString ? v.toString().toUtf8() : v.toByteArray();
  return b.toStdString();
}

// Every (id, stored bytes) of a column, read with plain SQL.
std::map<std::int64_t, std::string> stored(const Database& db, const char* table,
                                           const char* column) {
  std::map<std::int64_t, std::string> out;
  QSqlQuery q(db.connection());
  q.exec(QStringLiteral("SELECT id, %1 FROM %2 WHERE %1 IS NOT NULL").arg(column, table));
  while (q.next())
    out[q.value(0).toLongLong()] = bytes_of(q.value(1));
  return out;
}

// Every row's stored value and checksum: a damaged page may hold either.
std::map<std::int64_t, std::string> stored_with_checksum(const Database& db, const char* table,
                                                         const char* column, const char* checksum) {
  std::map<std::int64_t, std::string> out;
  QSqlQuery q(db.connection());
  q.exec(QStringLiteral("SELECT id, %1, %3 FROM %2").arg(column, table, checksum));
  while (q.next())
    out[q.value(0).toLongLong()] = bytes_of(q.value(1)) + "|" + bytes_of(q.value(2));
  return out;
}

// Every stored value of `column` has the checksum of its bytes in `checksum`.
void verify_checksums(const Database& db, const char* table, const char* column,
                      const char* checksum) {
  for (const auto& [id, bytes] : stored(db, table, column)) {
    QCOMPARE(
        scalar(db, QStringLiteral("SELECT %1 FROM %2 WHERE id = %3").arg(checksum, table).arg(id))
            .toString()
            .toStdString(),
        checksum_of(bytes));
  }
}

}  // namespace

void TestRowChecksums::checksum_is_sha256_of_the_stored_bytes() {
  // FIPS 180-2 test vectors.
  QCOMPARE(checksum_of(""),
           std::string("e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"));
  QCOMPARE(checksum_of("abc"),
           std::string("ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));
  QCOMPARE(checksum_of("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
           std::string("248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1"));
  QCOMPARE(checksum_of(std::string(1000000, 'a')),
           std::string("cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0"));
  // Binary bytes, zeros included, are hashed as they are.
  QVERIFY(checksum_of(std::string("\0\1", 2)) != checksum_of(std::string("\0\2", 2)));
  QCOMPARE(checksum_of(std::string("\0", 1)),
           std::string("6e340b9cffb37a989ca544e6bb780a2c78901d3fb33738768511a30617afa01d"));
}

void TestRowChecksums::commit_writes_the_checksums_of_what_is_stored() {
  QFETCH(Backend, backend);
  ScratchDatabase scratch(backend);
  EGOREACH_REQUIRE_BACKEND(scratch);
  auto opened = Database::open(scratch.location());
  QVERIFY2(opened.ok(), opened.ok() ? "" : opened.error().c_str());
  const Database& db = opened.value();
  // A new database has the checksums (and whatever later versions add).
  QCOMPARE(db.schema_version().value(), latest_schema_version());
  QVERIFY(latest_schema_version() >= kRowChecksumVersion);
  const auto ids = seed_clinic(db, 2, 3);
  QCOMPARE(ids.size(), std::size_t{6});
  // A trial without details or motion: both checksums stay NULL.
  auto running = SessionRepository(db).start(therapist(), 1, std::nullopt, "g", 5).value();
  TrialRecord bare;
  bare.session_id = running.id;
  bare.started_at_ms = bare.ended_at_ms = 5;
  const std::int64_t bare_id = TrialRepository(db).commit(therapist(), bare).value();

  const auto data = stored(db, "motion_recordings", "data");
  const auto details = stored(db, "trials", "details");
  QCOMPARE(data.size(), std::size_t{6});
  QCOMPARE(details.size(), std::size_t{6});
  verify_checksums(db, "motion_recordings", "data", "data_sha256");
  verify_checksums(db, "trials", "details", "details_sha256");
  if (QTest::currentTestFailed())
    return;
  QVERIFY(scalar(db, QStringLiteral("SELECT details_sha256 FROM trials WHERE id = %1").arg(bare_id))
              .isNull());
  // What is read back verifies.
  auto trials = TrialRepository(db).list_for_patient(therapist(), 1);
  QVERIFY2(trials.ok(), trials.ok() ? "" : trials.error().c_str());
  QCOMPARE(trials.value().size(), std::size_t{4});
  auto motion = TrialRepository(db).motion(therapist(), ids.front());
  QVERIFY2(motion.ok(), motion.ok() ? "" : motion.error().c_str());
  QCOMPARE(motion.value()->bytes, data.begin()->second);
  auto report = check_database(db);
  QVERIFY2(report.ok() && report.value().ok(), report.ok() ? "" : report.error().c_str());
  QVERIFY(report.value().checksums_verified);
  QCOMPARE(report.value().rows_verified, std::int64_t{6 + 7});  // recordings, then all trials
}

void TestRowChecksums::migration_7_computes_checksums_of_existing_rows() {
  QFETCH(Backend, backend);
  ScratchDatabase scratch(backend);
  EGOREACH_REQUIRE_BACKEND(scratch);
  std::map<std::int64_t, std::string> data_before, details_before;
  {
    OpenOptions v4;
    v4.target_version = 4;
    auto old = Database::open(scratch.location(), v4);
    QVERIFY2(old.ok(), old.ok() ? "" : old.error().c_str());
    const Database& db = old.value();
    const std::int64_t p = insert_old_patient(db, "OLD");
    auto s = SessionRepository(db).start(therapist(), p, std::nullopt, "g", 1000).value();
    // Rows as version 4 stored them: no checksum columns yet. Binary data with every byte
    // value, details with non-ASCII text, one trial without details.
    for (int k = 0; k < 5; ++k) {
      std::string blob;
      for (int i = 0; i < 3000 + k; ++i)
        blob += static_cast<char>((i * 37 + k) % 256);
      const QString details = k == 4 ? QString()
                                     : QStringLiteral("{\"k\": %1, \"note\": \"caf\u00e9 %2\"}")
                                           .arg(k)
                                           .arg(QString(200, QLatin1Char('x')));
      QVERIFY(
          exec(db,
               QStringLiteral("INSERT INTO trials (session_id, trial_index, started_at_ms, "
                              "ended_at_ms, target_x_m, target_y_m, target_z_m, gain_db, "
                              "success, details) VALUES (?, ?, 1000, 2000, 0, 1, 0, 1.5, 1, ?)"),
               {QVariant::fromValue(static_cast<qlonglong>(s.id)), QVariant(k),
                k == 4 ? QVariant(QMetaType::fromType<QString>()) : QVariant(details)}));
      const qlonglong trial = scalar(db, QStringLiteral("SELECT MAX(id) FROM trials")).toLongLong();
      QVERIFY(exec(db,
                   QStringLiteral("INSERT INTO motion_recordings (trial_id, format_version, "
                                  "joint_count, frame_count, data) VALUES (?, 1, 1, 0, ?)"),
                   {QVariant(trial), QVariant(QByteArray::fromStdString(blob))}));
    }
    data_before = stored(db, "motion_recordings", "data");
    details_before = stored(db, "trials", "details");
  }
  QCOMPARE(data_before.size(), std::size_t{5});
  QCOMPARE(details_before.size(), std::size_t{4});
  auto opened = Database::open(scratch.location());
  QVERIFY2(opened.ok(), opened.ok() ? "" : opened.error().c_str());
  const Database& db = opened.value();
  QCOMPARE(db.schema_version().value(), latest_schema_version());
  // The bytes are untouched, and each has the checksum of those bytes.
  QCOMPARE(stored(db, "motion_recordings", "data"), data_before);
  QCOMPARE(stored(db, "trials", "details"), details_before);
  verify_checksums(db, "motion_recordings", "data", "data_sha256");
  verify_checksums(db, "trials", "details", "details_sha256");
  if (QTest::currentTestFailed())
    return;
  QCOMPARE(scalar(db, QStringLiteral("SELECT COUNT(*) FROM trials WHERE details IS NULL AND "
                                     "details_sha256 IS NULL"))
               .toInt(),
           1);
  auto report = check_database(db);
  QVERIFY(report.ok() && report.value().ok());
  QCOMPARE(report.value().rows_verified, std::int64_t{10});
  if (backend == Backend::kSqlite) {
    QCOMPARE(scalar(db, QStringLiteral("PRAGMA application_id")).toLongLong(),
             static_cast<qlonglong>(kApplicationId));
  }
}

void TestRowChecksums::damaged_rows_are_named_errors_and_stop_writes() {
  QFETCH(Backend, backend);
  ScratchDatabase scratch(backend);
  EGOREACH_REQUIRE_BACKEND(scratch);
  std::vector<std::int64_t> ids;
  qlonglong recording = 0, recording_session = 0, details_trial = 0, details_session = 0;
  {
    auto opened = Database::open(scratch.location());
    QVERIFY(opened.ok());
    const Database& db = opened.value();
    ids = seed_clinic(db, 2, 3);
    // Change stored bytes behind the repositories' back, as damage would.
    recording =
        scalar(db,
               QStringLiteral("SELECT id FROM motion_recordings WHERE trial_id = %1").arg(ids[1]))
            .toLongLong();
    recording_session =
        scalar(db, QStringLiteral("SELECT session_id FROM trials WHERE id = %1").arg(ids[1]))
            .toLongLong();
    QByteArray data =
        scalar(db,
               QStringLiteral("SELECT data FROM motion_recordings WHERE id = %1").arg(recording))
            .toByteArray();
    data[data.size() / 2] = static_cast<char>(data[data.size() / 2] ^ 0x10);
    QVERIFY(exec(db, QStringLiteral("UPDATE motion_recordings SET data = ? WHERE id = ?"),
                 {QVariant(data), QVariant(recording)}));
    details_trial = ids[4];
    details_session =
        scalar(db, QStringLiteral("SELECT session_id FROM trials WHERE id = %1").arg(details_trial))
            .toLongLong();
    QVERIFY(exec(db, QStringLiteral("UPDATE trials SET details = '{\"samples\": []}' WHERE id = ?"),
                 {QVariant(details_trial)}));
  }
  OpenOptions keep_record_out;
  keep_record_out.record_damage = false;  // the record has its own test below
  auto opened = Database::open(scratch.location(), keep_record_out);
  QVERIFY2(opened.ok(), opened.ok() ? "" : opened.error().c_str());
  const Database& db = opened.value();
  TrialRepository trials(db);
  // Undamaged rows read as before.
  QVERIFY(trials.motion(therapist(), ids[0]).ok());
  QVERIFY(trials.list_for_patient(therapist(), 1).ok());
  QVERIFY(!db.damaged());
  // A damaged recording: an error naming table, row, trial and session.
  auto motion = trials.motion(therapist(), ids[1]);
  QVERIFY(!motion.ok());
  const std::string named_recording = "table motion_recordings id " + std::to_string(recording) +
                                      " (trial " + std::to_string(ids[1]) + ", session " +
                                      std::to_string(recording_session) + ")";
  QVERIFY2(motion.error().find(named_recording) != std::string::npos, motion.error().c_str());
  QVERIFY2(motion.error().find("checksum") != std::string::npos, motion.error().c_str());
  QVERIFY(db.damaged());
  // Damaged details: the list is an error, not a list without that trial.
  auto listed = trials.list_for_session(therapist(), details_session);
  QVERIFY(!listed.ok());
  QVERIFY2(listed.error().find("table trials id " + std::to_string(details_trial) + " (session " +
                               std::to_string(details_session) + ")") != std::string::npos,
           listed.error().c_str());
  // The check names exactly these two rows.
  auto report = check_database(db);
  QVERIFY(report.ok());
  QVERIFY(!report.value().ok());
  QVERIFY(report.value().integrity_ok);  // the pages are sound: only content changed
  std::set<std::string> named;
  for (const DamagedRow& row : report.value().damaged_rows)
    named.insert(row.describe());
  QCOMPARE(named.size(), std::size_t{2});
  QVERIFY(named.count(named_recording + ": the checksum of data does not match") == 1);
  QVERIFY(named.count("table trials id " + std::to_string(details_trial) + " (session " +
                      std::to_string(details_session) +
                      "): the checksum of details does not match") == 1);
  // This connection found damage: it writes nothing more.
  auto s = SessionRepository(db).start(therapist(), 1, std::nullopt, "g", 9);
  QVERIFY(!s.ok());
  QVERIFY2(s.error().find("found damaged") != std::string::npos, s.error().c_str());
  // A missing checksum is damage too.
  {
    auto other = Database::open(scratch.location(), keep_record_out);
    QVERIFY(other.ok());
    QVERIFY(exec(other.value(),
                 QStringLiteral("UPDATE motion_recordings SET data_sha256 = NULL WHERE id = ?"),
                 {QVariant(recording)}));
  }
  auto again = check_database(db);
  QVERIFY(again.ok());
  bool missing = false;
  for (const DamagedRow& row : again.value().damaged_rows)
    missing = missing || row.problem == "no checksum of data";
  QVERIFY(missing);
}

void TestRowChecksums::damage_found_is_recorded_until_a_clean_check() {
  QTemporaryDir dir;
  const std::string path = dir.filePath(QStringLiteral("c.sqlite")).toStdString();
  std::vector<std::int64_t> ids;
  QByteArray original;
  {
    auto db = Database::open(DatabaseLocation::sqlite(path));
    ids = seed_clinic(db.value(), 1, 2);
    original =
        scalar(db.value(), QStringLiteral("SELECT details FROM trials WHERE id = %1").arg(ids[0]))
            .toString()
            .toUtf8();
    QVERIFY(exec(db.value(), QStringLiteral("UPDATE trials SET details = '{}' WHERE id = ?"),
                 {QVariant::fromValue(static_cast<qlonglong>(ids[0]))}));
  }
  // A read that meets the damage records it beside the database.
  {
    auto db = Database::open(DatabaseLocation::sqlite(path), [] {
      OpenOptions o;
      o.read_only = true;
      return o;
    }());
    QVERIFY(db.ok());
    QVERIFY(!TrialRepository(db.value()).list_for_patient(therapist(), 1).ok());
  }
  const std::string record = read_file(path + "-damaged");
  QVERIFY2(record.find("table trials id " + std::to_string(ids[0])) != std::string::npos,
           record.c_str());
  QCOMPARE(static_cast<int>(fs::status(path + "-damaged").permissions() & fs::perms::all),
           static_cast<int>(fs::perms::owner_read | fs::perms::owner_write));
  // Every read-write open is refused while the record exists; reading still works.
  auto refused = Database::open(DatabaseLocation::sqlite(path));
  QVERIFY(!refused.ok());
  QVERIFY2(refused.error().find("recorded as damaged") != std::string::npos,
           refused.error().c_str());
  auto reader = Database::open(DatabaseLocation::sqlite(path), read_only_options());
  QVERIFY(reader.ok());
  QVERIFY(reader.value().damage_record().has_value());
  // The check appends its findings; once repaired, a clean check removes the record.
  auto checked = check_database(path);
  QVERIFY(checked.ok() && !checked.value().ok());
  QCOMPARE(checked.value().record_written.value_or(""), path + "-damaged");
  {
    OpenOptions repair;
    repair.refuse_if_damaged = false;
    auto db = Database::open(DatabaseLocation::sqlite(path), repair);
    QVERIFY(db.ok());
    QVERIFY(exec(db.value(), QStringLiteral("UPDATE trials SET details = ? WHERE id = ?"),
                 {QVariant(QString::fromUtf8(original)),
                  QVariant::fromValue(static_cast<qlonglong>(ids[0]))}));
  }
  auto clean = check_database(path);
  QVERIFY(clean.ok());
  QVERIFY(clean.value().ok());
  QCOMPARE(clean.value().record_removed.value_or(""), path + "-damaged");
  QVERIFY(!fs::exists(path + "-damaged"));
  QVERIFY(Database::open(DatabaseLocation::sqlite(path)).ok());
}

void TestRowChecksums::damaged_enumerations_are_errors_not_aborts() {
  QTemporaryDir dir;
  const std::string path = dir.filePath(QStringLiteral("e.sqlite")).toStdString();
  {
    auto db = Database::open(DatabaseLocation::sqlite(path));
    seed_clinic(db.value(), 1, 1);
    AccountRepository(db.value(), PasswordCost::minimal())
        .create(Principal::local_operator(),
                {"someone", "Some One", Role::kTherapist, "long enough password", std::nullopt})
        .value();
    // Values the CHECK constraints keep out, as a damaged page could hold them.
    QVERIFY(exec(db.value(), QStringLiteral("PRAGMA ignore_check_constraints = ON")));
    QVERIFY(exec(db.value(), QStringLiteral("UPDATE sessions SET status = 'zzz'")));
    QVERIFY(exec(db.value(), QStringLiteral("UPDATE users SET role = 'ruler'")));
  }
  auto db = Database::open(DatabaseLocation::sqlite(path), read_only_options());
  QVERIFY(db.ok());
  auto sessions = SessionRepository(db.value()).list_for_patient(therapist(), 1);
  QVERIFY(!sessions.ok());
  QVERIFY2(sessions.error().find("table sessions id 1") != std::string::npos &&
               sessions.error().find("zzz") != std::string::npos,
           sessions.error().c_str());
  QVERIFY(!SessionRepository(db.value()).get(therapist(), 1).ok());
  auto accounts = AccountRepository(db.value()).list(Principal::local_operator());
  QVERIFY(!accounts.ok());
  QVERIFY2(accounts.error().find("table users id 1") != std::string::npos &&
               accounts.error().find("ruler") != std::string::npos,
           accounts.error().c_str());
  QVERIFY(db.value().damaged());
}

void TestRowChecksums::random_bytes_in_recording_and_detail_pages_are_found() {
  QTemporaryDir dir;
  const std::string original = dir.filePath(QStringLiteral("clinic.sqlite")).toStdString();
  {
    auto db = Database::open(DatabaseLocation::sqlite(original));
    seed_clinic(db.value(), 3, 4);
  }
  const std::vector<ContentPage> pages = content_pages(original);
  std::map<std::int64_t, std::string> data_before, details_before;
  {
    auto db = Database::open(DatabaseLocation::sqlite(original), read_only_options());
    QVERIFY(db.ok());
    data_before = stored_with_checksum(db.value(), "motion_recordings", "data", "data_sha256");
    details_before = stored_with_checksum(db.value(), "trials", "details", "details_sha256");
  }
  QVERIFY(pages.size() > 20);
  std::mt19937 rng(20240607);
  int cases = 0;
  for (int c = 0; c < 20; ++c) {
    const std::string copy = dir.filePath(QStringLiteral("copy%1.sqlite").arg(c)).toStdString();
    fs::copy_file(original, copy);
    damage_content(copy, pages[rng() % pages.size()], rng, 16);
    // The rows whose stored bytes changed, read independently with plain SQL.
    std::set<std::string> expected;
    {
      auto db = Database::open(DatabaseLocation::sqlite(copy), read_only_options());
      QVERIFY(db.ok());
      for (const auto& [id, bytes] :
           stored_with_checksum(db.value(), "motion_recordings", "data", "data_sha256")) {
        if (bytes != data_before[id])
          expected.insert("motion_recordings " + std::to_string(id));
      }
      for (const auto& [id, bytes] :
           stored_with_checksum(db.value(), "trials", "details", "details_sha256")) {
        if (bytes != details_before[id])
          expected.insert("trials " + std::to_string(id));
      }
    }
    QCOMPARE(expected.size(), std::size_t{1});
    const auto before = database_digests(copy);
    auto report = check_database(copy);
    QVERIFY2(report.ok(), report.ok() ? "" : report.error().c_str());
    QVERIFY(!report.value().ok());
    std::set<std::string> found;
    for (const DamagedRow& row : report.value().damaged_rows)
      found.insert(row.table + " " + std::to_string(row.id));
    QCOMPARE(found, expected);
    QVERIFY(database_digests(copy) == before);  // the check writes only its record
    QVERIFY(fs::exists(copy + "-damaged"));
    auto writer = Database::open(DatabaseLocation::sqlite(copy));
    QVERIFY(!writer.ok());
    ++cases;
  }
  QCOMPARE(cases, 20);
}

QTEST_GUILESS_MAIN(TestRowChecksums)
#include "test_row_checksums.moc"
