// Backup, restore and check: a round trip keeps every row, a backup runs while another
// connection writes, a corrupt source or backup is refused with a clear error and is not
// modified, and a failed backup leaves no half-written file.
#include <QtTest>

#include <filesystem>
#include <fstream>

#include <QSqlQuery>

#include "db_test_support.h"
#include "egoreach/db/maintenance.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/schema.h"

using namespace egoreach;
using namespace egoreach::db;
using namespace egoreach::db::testing;
namespace fs = std::filesystem;

class TestBackup : public QObject {
  Q_OBJECT
 private slots:
  void backup_and_restore_round_trip();
  void backup_while_another_connection_writes();
  void check_reports_corruption();
  void corrupt_or_newer_sources_are_refused_untouched();
  void failed_backup_leaves_nothing_behind();
};

namespace {

std::vector<std::string> pseudonyms(const std::string& path) {
  auto db = Database::open(DatabaseLocation::sqlite(path));
  if (!db)
    return {db.error()};
  auto list = PatientRepository(db.value()).list(therapist());
  std::vector<std::string> out;
  for (const PatientSummary& p : list.value())
    out.push_back(p.pseudonym);
  return out;
}

void add_patients(const std::string& path, int from, int count) {
  auto db = Database::open(DatabaseLocation::sqlite(path));
  PatientRepository patients(db.value());
  for (int i = from; i < from + count; ++i) {
    PatientData d;
    d.pseudonym = "P" + std::to_string(1000 + i);
    d.notes = std::string(1000, 'n');
    patients.create(therapist(), d).value();
  }
}

// The files of a folder, less SQLite's own -wal and -shm of the live database (a
// read-only reader, as a backup is, leaves them for the next writer to clean up).
std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name != "live.sqlite-wal" && name != "live.sqlite-shm")
      out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

void TestBackup::backup_and_restore_round_trip() {
  QTemporaryDir dir;
  const std::string live = dir.filePath(QStringLiteral("live.sqlite")).toStdString();
  const std::string copy = dir.filePath(QStringLiteral("copy.sqlite")).toStdString();
  add_patients(live, 0, 50);
  int progress_calls = 0, last_done = -1, last_total = -1;
  QVERIFY(backup_database(live, copy, [&](int done, int total) {
            ++progress_calls;
            last_done = done;
            last_total = total;
          }).ok());
  QVERIFY(progress_calls > 0);
  QCOMPARE(last_done, last_total);
  QCOMPARE(static_cast<int>(fs::status(copy).permissions() & fs::perms::all),
           static_cast<int>(fs::perms::owner_read | fs::perms::owner_write));
  const auto before = pseudonyms(live);
  QCOMPARE(before.size(), std::size_t{50});
  QCOMPARE(pseudonyms(copy), before);
  auto report = check_database(copy);
  QVERIFY(report.ok() && report.value().integrity_ok);
  QCOMPARE(report.value().schema_version, latest_schema_version());

  // Change the live database, then restore: back to the backup's content.
  add_patients(live, 50, 10);
  QCOMPARE(pseudonyms(live).size(), std::size_t{60});
  const std::string backup_bytes = read_file(copy);
  auto restored = restore_database(copy, live);
  QVERIFY2(restored.ok(), restored.ok() ? "" : restored.error().c_str());
  QCOMPARE(pseudonyms(live), before);
  QVERIFY(read_file(copy) == backup_bytes);  // the backup is never modified
  // Restoring into a new file creates it.
  const std::string fresh = dir.filePath(QStringLiteral("fresh.sqlite")).toStdString();
  QVERIFY(restore_database(copy, fresh).ok());
  QCOMPARE(pseudonyms(fresh), before);
}

void TestBackup::backup_while_another_connection_writes() {
  QTemporaryDir dir;
  const std::string live = dir.filePath(QStringLiteral("live.sqlite")).toStdString();
  const std::string copy = dir.filePath(QStringLiteral("copy.sqlite")).toStdString();
  add_patients(live, 0, 400);  // about 100 pages: several backup steps
  auto writer = Database::open(DatabaseLocation::sqlite(live));
  QVERIFY(writer.ok());
  PatientRepository patients(writer.value());
  int added = 0;
  // Each progress step lets the writer commit: the backup restarts or copies a
  // consistent snapshot, never a mix.
  QVERIFY(backup_database(live, copy, [&](int, int) {
            if (added < 5) {
              PatientData d;
              d.pseudonym = "W" + std::to_string(added++);
              patients.create(therapist(), d).value();
            }
          }).ok());
  auto report = check_database(copy);
  QVERIFY(report.ok() && report.value().integrity_ok);
  const auto copied = pseudonyms(copy);
  QVERIFY(copied.size() >= 400 && copied.size() <= 405);
}

void TestBackup::check_reports_corruption() {
  QTemporaryDir dir;
  const std::string path = dir.filePath(QStringLiteral("c.sqlite")).toStdString();
  add_patients(path, 0, 200);
  auto ok = check_database(path);
  QVERIFY(ok.ok());
  QVERIFY(ok.value().integrity_ok);
  QVERIFY(ok.value().problems.empty());
  // Overwrite the middle of the file (b-tree pages of the patients table) with noise.
  const auto size = fs::file_size(path);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size / 2 / 4096 * 4096));
    for (int i = 0; i < 4096 * 3; ++i)
      f.put(static_cast<char>((i * 131) % 256));
  }
  const std::string damaged = read_file(path);
  auto report = check_database(path);
  if (report.ok()) {
    QVERIFY(!report.value().integrity_ok);
    QVERIFY(!report.value().problems.empty());
  } else {
    QVERIFY2(report.error().find(path) != std::string::npos, report.error().c_str());
  }
  QVERIFY(read_file(path) == damaged);  // checking never repairs or rewrites
}

void TestBackup::corrupt_or_newer_sources_are_refused_untouched() {
  QTemporaryDir dir;
  const std::string garbage = dir.filePath(QStringLiteral("garbage.sqlite")).toStdString();
  { std::ofstream(garbage, std::ios::binary) << std::string(5000, 'z'); }
  const std::string out = dir.filePath(QStringLiteral("out.sqlite")).toStdString();
  Status b = backup_database(garbage, out);
  QVERIFY(!b.ok());
  QVERIFY2(b.error().find(garbage) != std::string::npos, b.error().c_str());
  QVERIFY(!fs::exists(out));
  // Restoring from garbage leaves the target as it was.
  const std::string target = dir.filePath(QStringLiteral("target.sqlite")).toStdString();
  add_patients(target, 0, 3);
  const std::string target_bytes = read_file(target);
  auto r = restore_database(garbage, target);
  QVERIFY(!r.ok());
  QVERIFY2(r.error().find("not a database") != std::string::npos, r.error().c_str());
  QVERIFY(read_file(target) == target_bytes);
  QCOMPARE(pseudonyms(target).size(), std::size_t{3});
  // A backup from a newer build is refused.
  const std::string newer = dir.filePath(QStringLiteral("newer.sqlite")).toStdString();
  {
    auto db = Database::open(DatabaseLocation::sqlite(newer));
    QSqlQuery q(db.value().connection());
    QVERIFY(q.exec(QStringLiteral("PRAGMA user_version = 99")));
  }
  auto n = restore_database(newer, target);
  QVERIFY(!n.ok());
  QVERIFY2(n.error().find("newer") != std::string::npos, n.error().c_str());
  QCOMPARE(pseudonyms(target).size(), std::size_t{3});
}

void TestBackup::failed_backup_leaves_nothing_behind() {
  QTemporaryDir dir;
  const std::string live = dir.filePath(QStringLiteral("live.sqlite")).toStdString();
  add_patients(live, 0, 5);
  const auto before = files_in(dir.path().toStdString());
  for (const std::string& dest : {std::string("/proc/egoreach-backup.sqlite"),
                                  std::string("/nonexistent-egoreach/backup.sqlite")}) {
    Status s = backup_database(live, dest);
    QVERIFY(!s.ok());
    QVERIFY2(s.error().find(dest) != std::string::npos, s.error().c_str());
    QVERIFY(!fs::exists(dest));
  }
  // A destination that is a folder: the copy is made, the rename fails, the copy goes.
  const std::string folder = dir.filePath(QStringLiteral("a-folder")).toStdString();
  fs::create_directory(folder);
  fs::create_directory(folder + "/keep");
  const auto with_folder = files_in(dir.path().toStdString());
  QVERIFY(!backup_database(live, folder).ok());
  QCOMPARE(files_in(dir.path().toStdString()), with_folder);
  QVERIFY(fs::is_directory(folder + "/keep"));
  QCOMPARE(with_folder, (std::vector<std::string>{"a-folder", "live.sqlite"}));
  QCOMPARE(before, std::vector<std::string>{"live.sqlite"});
}

QTEST_GUILESS_MAIN(TestBackup)
#include "test_backup.moc"
