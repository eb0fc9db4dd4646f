// The findings of an outside review, each replayed with the real executables on a demo
// clinic made by `egoreach-cli demo` (6 patients, 18 sessions, 360 trials), each showing
// the files unchanged afterwards (SHA-256 of the database, its -wal and -shm, and the
// folder's listing):
//   - db restore from an empty or foreign file is refused; a real restore says what it
//     replaced and keeps it as a safety copy;
//   - a -wal of another database is refused by every command, read or write; nothing merged;
//   - a 0-byte database is never turned into a clinic (only db init creates);
//   - random bytes in recording and trial-detail pages are found by db check, which names
//     the rows; writes are refused afterwards; exports fail naming the row, never abort;
//   - read commands work on read-only media (0444 file in a 0555 folder, as another user);
//   - a database another process has open is read, backed up, and not restored under it.
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <random>

#include <unistd.h>
#include <QProcess>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>

#include "db_test_support.h"
#include "egoreach/db/schema.h"

using namespace egoreach::db::testing;
namespace fs = std::filesystem;

class TestCliDbSafety : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void restore_from_an_empty_or_foreign_file_changes_nothing();
  void a_foreign_wal_is_refused_by_every_command();
  void an_empty_file_is_never_turned_into_a_clinic();
  void damaged_copies_are_found_and_refuse_writes();
  void read_commands_work_on_read_only_media();
  void a_database_in_use_by_another_process_is_read_but_not_restored();

 private:
  struct Run {
    int code = -1;  // -1: did not exit normally (a signal, a hang)
    QString out, err;
  };
  static Run run(const QString& program, const QStringList& args, const QStringList& prefix = {});
  static Run cli(const QStringList& args) {
    return run(QStringLiteral(EGOREACH_BIN_DIR "/egoreach-cli"), args);
  }
  static Run play(const QStringList& args) {
    return run(QStringLiteral(EGOREACH_BIN_DIR "/egoreach-play"), args);
  }
  // A fresh copy of the demo clinic in its own folder.
  std::string clinic_copy(const char* name);
  QString path(const char* name) const { return dir_.filePath(QString::fromUtf8(name)); }

  QTemporaryDir dir_;
  std::string demo_;
};

namespace {

QString q(const std::string& s) {
  return QString::fromStdString(s);
}

// Every command that reads or writes a clinic, on `db` (outputs into `out`).
std::vector<QStringList> every_command(const std::string& db, const QString& out) {
  const QString d = q(db);
  return {
      {"patients", "list", "--db", d},
      {"db", "check", "--db", d},
      {"db", "backup", "--to", out + "/backup.sqlite", "--db", d},
      {"export", "--db", d, "--patient", "1", "--format", "csv", "--out", out + "/csv"},
      {"export", "--db", d, "--patient", "1", "--format", "fhir", "--out", out + "/p.json"},
      {"simulate-session", "--db", d, "--patient", "1", "--game", "reaching", "--trials", "2"},
      {"db", "init", "--db", d},
      {"demo", "--db", d},
  };
}

// Counts of a database, read independently with plain SQL.
QString counts_of(const std::string& path) {
  QString out;
  with_plain_reader(path, [&](QSqlDatabase& c) {
    QSqlQuery s(c);
    if (s.exec(QStringLiteral("SELECT (SELECT COUNT(*) FROM patients), (SELECT COUNT(*) FROM "
                              "sessions), (SELECT COUNT(*) FROM trials)")) &&
        s.next()) {
      out = QStringLiteral("%1 patients, %2 sessions, %3 trials")
                .arg(s.value(0).toLongLong())
                .arg(s.value(1).toLongLong())
                .arg(s.value(2).toLongLong());
    }
  });
  return out;
}

}  // namespace

TestCliDbSafety::Run TestCliDbSafety::run(const QString& program, const QStringList& args,
                                          const QStringList& prefix) {
  QProcess p;
  if (prefix.isEmpty()) {
    p.start(program, args);
  } else {
    p.start(prefix.front(), prefix.mid(1) + QStringList{program} + args);
  }
  Run r;
  if (!p.waitForFinished(120000)) {
    p.kill();
    p.waitForFinished();
    r.err = QStringLiteral("did not finish: ") + args.join(' ');
    return r;
  }
  r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = QString::fromUtf8(p.readAllStandardOutput());
  r.err = QString::fromUtf8(p.readAllStandardError());
  return r;
}

void TestCliDbSafety::initTestCase() {
  QVERIFY(dir_.isValid());
  demo_ = path("demo.sqlite").toStdString();
  const Run r = cli({"demo", "--db", q(demo_)});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  QCOMPARE(counts_of(demo_), QStringLiteral("6 patients, 18 sessions, 360 trials"));
}

std::string TestCliDbSafety::clinic_copy(const char* name) {
  const fs::path folder = fs::path(dir_.path().toStdString()) / name;
  fs::create_directories(folder);
  const std::string copy = (folder / "clinic.sqlite").string();
  fs::copy_file(demo_, copy, fs::copy_options::overwrite_existing);
  return copy;
}

void TestCliDbSafety::restore_from_an_empty_or_foreign_file_changes_nothing() {
  const std::string clinic = clinic_copy("restore");
  const std::string folder = fs::path(clinic).parent_path().string();
  QTemporaryDir sources;
  const std::string empty = sources.filePath(QStringLiteral("empty.sqlite")).toStdString();
  std::ofstream(empty, std::ios::binary).close();
  const std::string foreign = sources.filePath(QStringLiteral("foreign.sqlite")).toStdString();
  const std::string pretender = sources.filePath(QStringLiteral("pretender.sqlite")).toStdString();
  {
    QSqlDatabase c = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("r"));
    c.setDatabaseName(q(foreign));
    QVERIFY(c.open());
    QSqlQuery s(c);
    QVERIFY(s.exec(QStringLiteral("CREATE TABLE notes (text TEXT)")));
    c.close();
    // Claims a schema version but has none of the tables.
    c.setDatabaseName(q(pretender));
    QVERIFY(c.open());
    QSqlQuery t(c);
    QVERIFY(t.exec(QStringLiteral("CREATE TABLE patients (x)")));
    QVERIFY(t.exec(QStringLiteral("PRAGMA user_version = 3")));
    c.close();
  }
  QSqlDatabase::removeDatabase(QStringLiteral("r"));
  const QString listed = cli({"patients", "list", "--db", q(clinic)}).out;
  QCOMPARE(listed.count(QLatin1Char('\n')), 6);
  for (const auto& [source, message] :
       std::vector<std::pair<std::string, QString>>{{empty, "an empty file (0 bytes)"},
                                                    {foreign, "not an EgoReach database"},
                                                    {pretender, "not an EgoReach database"}}) {
    const auto digests = database_digests(clinic);
    const auto source_digest = file_digest(source);
    const auto files = folder_listing(folder);
    const Run r = cli({"db", "restore", "--from", q(source), "--db", q(clinic)});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(message) && r.err.contains(QStringLiteral("nothing was changed")),
             qPrintable(r.err));
    QVERIFY(!r.out.contains(QStringLiteral("restored")));
    QVERIFY(database_digests(clinic) == digests);
    QCOMPARE(file_digest(source), source_digest);
    QCOMPARE(folder_listing(folder), files);
  }
  QCOMPARE(cli({"patients", "list", "--db", q(clinic)}).out, listed);

  // A real restore: back to a backup after a session was added, saying what it replaced.
  const QString backup = path("restore-backup.sqlite");
  QCOMPARE(cli({"db", "backup", "--to", backup, "--db", q(clinic)}).code, 0);
  const Run played = cli({"simulate-session", "--db", q(clinic), "--patient", "2", "--game",
                          "reaching", "--trials", "3"});
  QVERIFY2(played.code == 0, qPrintable(played.err));
  const QString before = counts_of(clinic);
  QCOMPARE(before, QStringLiteral("6 patients, 19 sessions, 363 trials"));
  const Run r = cli({"db", "restore", "--from", backup, "--db", q(clinic)});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  QVERIFY2(r.out.contains(QStringLiteral("now 6 patients, 18 sessions, 360 trials (schema "
                                         "version %1)")
                              .arg(egoreach::db::latest_schema_version())),
           qPrintable(r.out));
  QVERIFY2(r.out.contains(QStringLiteral("replaced ") + before), qPrintable(r.out));
  QCOMPARE(counts_of(clinic), QStringLiteral("6 patients, 18 sessions, 360 trials"));
  const QRegularExpression kept(QStringLiteral("kept as (\\S+)"));
  const auto match = kept.match(r.out);
  QVERIFY(match.hasMatch());
  const std::string safety = match.captured(1).toStdString();
  QCOMPARE(fs::path(safety).parent_path(), fs::path(clinic).parent_path());
  QCOMPARE(static_cast<int>(fs::status(safety).permissions() & fs::perms::all), 0600);
  QCOMPARE(counts_of(safety), before);
  QCOMPARE(cli({"db", "check", "--db", q(safety)}).code, 0);
}

void TestCliDbSafety::a_foreign_wal_is_refused_by_every_command() {
  const std::string clinic = clinic_copy("foreign-wal");
  const std::string folder = fs::path(clinic).parent_path().string();
  // The log of another clinic, as a game killed mid-session leaves it.
  QTemporaryDir other;
  const std::string o = other.filePath(QStringLiteral("o.sqlite")).toStdString();
  QCOMPARE(cli({"db", "init", "--db", q(o)}).code, 0);
  const std::string oc = other.filePath(QStringLiteral("oc.sqlite")).toStdString();
  QVERIFY(copy_with_pending_log(o, oc, {"STRANGER"}).empty());
  fs::copy_file(oc + "-wal", clinic + "-wal");
  fs::copy_file(oc + "-shm", clinic + "-shm");
  QTemporaryDir out;
  const auto digests = database_digests(clinic);
  const auto files = folder_listing(folder);
  for (const QStringList& args : every_command(clinic, out.path())) {
    const Run r = cli(args);
    QVERIFY2(r.code == 1, qPrintable(args.join(' ') + ": " + r.err));
    QVERIFY2(r.err.contains(q(clinic) + QStringLiteral("-wal")) &&
                 r.err.contains(QStringLiteral("does not belong to this database")),
             qPrintable(args.join(' ') + ": " + r.err));
    QVERIFY(database_digests(clinic) == digests);
    QCOMPARE(folder_listing(folder), files);
  }
  const Run p = play(
      {"--game", "reaching", "--db", q(clinic), "--patient", "1", "--headless", "--trials", "1"});
  QCOMPARE(p.code, 1);
  QVERIFY2(p.err.contains(QStringLiteral("does not belong to this database")), qPrintable(p.err));
  const Run restore = cli({"db", "restore", "--from", q(demo_), "--db", q(clinic)});
  QCOMPARE(restore.code, 1);
  QVERIFY(database_digests(clinic) == digests);
  QCOMPARE(folder_listing(folder), files);
  QVERIFY(folder_listing(out.path().toStdString()).empty());
}

void TestCliDbSafety::an_empty_file_is_never_turned_into_a_clinic() {
  const fs::path folder = fs::path(dir_.path().toStdString()) / "empty";
  fs::create_directories(folder);
  const std::string empty = (folder / "clinic.sqlite").string();
  std::ofstream(empty, std::ios::binary).close();
  QTemporaryDir out;
  auto commands = every_command(empty, out.path());
  commands.resize(6);  // the commands that may not create (not db init, not demo)
  for (const QStringList& args : commands) {
    const Run r = cli(args);
    QVERIFY2(r.code == 1, qPrintable(args.join(' ')));
    QVERIFY2(r.err.contains(q(empty) + QStringLiteral(": an empty file (0 bytes), not an "
                                                      "EgoReach database")),
             qPrintable(args.join(' ') + ": " + r.err));
    QCOMPARE(fs::file_size(empty), std::uintmax_t{0});
    QCOMPARE(folder_listing(folder.string()), std::vector<std::string>{"clinic.sqlite"});
  }
  const Run p = play({"--game", "reaching", "--db", q(empty), "--patient", "1", "--headless"});
  QCOMPARE(p.code, 1);
  QVERIFY2(p.err.contains(QStringLiteral("an empty file (0 bytes)")), qPrintable(p.err));
  QCOMPARE(fs::file_size(empty), std::uintmax_t{0});
  QVERIFY(folder_listing(out.path().toStdString()).empty());
  // Creating is what db init is for.
  const Run init = cli({"db", "init", "--db", q(empty)});
  QVERIFY2(init.code == 0, qPrintable(init.err));
  QVERIFY(fs::file_size(empty) > 0);
}

void TestCliDbSafety::damaged_copies_are_found_and_refuse_writes() {
  // The pages holding recordings and details, each with the table it belongs to.
  const std::vector<ContentPage> pages = content_pages(demo_);
  std::vector<ContentPage> detail_pages;
  for (const ContentPage& p : pages) {
    if (p.table == "trials")
      detail_pages.push_back(p);
  }
  QVERIFY(pages.size() > 100 && !detail_pages.empty());
  std::mt19937 rng(7);
  int found = 0;
  const int copies = 20;
  for (int c = 0; c < copies; ++c) {
    const std::string copy = clinic_copy("damaged");
    fs::remove(copy + "-damaged");
    // Half the copies damage trial details, half recordings (most pages are recordings).
    const ContentPage& page =
        c % 2 == 0 ? detail_pages[rng() % detail_pages.size()] : pages[rng() % pages.size()];
    damage_content(copy, page, rng, 32);
    const std::string damaged_digest = file_digest(copy);
    const Run check = cli({"db", "check", "--db", q(copy)});
    QVERIFY2(check.code == 1, qPrintable(QStringLiteral("copy %1: %2").arg(c).arg(check.out)));
    const QRegularExpression named(QStringLiteral("damaged row: table %1 id \\d+ \\((trial \\d+, "
                                                  ")?session (\\d+)\\)")
                                       .arg(q(page.table)));
    const auto match = named.match(check.err);
    QVERIFY2(match.hasMatch(), qPrintable(check.err));
    ++found;
    QVERIFY(fs::exists(copy + "-damaged"));
    // Writes are refused now; the database is not written.
    const Run write = cli({"simulate-session", "--db", q(copy), "--patient", "1", "--game",
                           "reaching", "--trials", "1"});
    QCOMPARE(write.code, 1);
    QVERIFY2(write.err.contains(QStringLiteral("recorded as damaged")), qPrintable(write.err));
    const Run game = play(
        {"--game", "reaching", "--db", q(copy), "--patient", "1", "--headless", "--trials", "1"});
    QCOMPARE(game.code, 1);
    // Exports of every patient: complete, or an error naming the damaged row; never a signal.
    for (int patient = 1; patient <= 6; ++patient) {
      const QString out = path("damaged-export.json");
      QFile::remove(out);
      const Run e = cli({"export", "--db", q(copy), "--patient", QString::number(patient),
                         "--format", "fhir", "--out", out});
      QVERIFY2(e.code == 0 || e.code == 1, qPrintable(e.err));
      if (e.code == 1) {
        QVERIFY2(e.err.contains(QStringLiteral("damaged row: table trials")), qPrintable(e.err));
        QVERIFY(!QFile::exists(out));
      }
    }
    QCOMPARE(file_digest(copy), damaged_digest);
  }
  QCOMPARE(found, copies);
}

void TestCliDbSafety::read_commands_work_on_read_only_media() {
  const std::string clinic = clinic_copy("read-only");
  const std::string folder = fs::path(clinic).parent_path().string();
  // A log as a killed game left it, with a patient only in the log, beside a second file.
  const std::string logged = (fs::path(folder) / "logged.sqlite").string();
  QVERIFY(copy_with_pending_log(clinic, logged, {"IN-THE-LOG"}).empty());
  fs::remove(logged + "-shm");
  for (const auto& entry : fs::directory_iterator(folder))
    fs::permissions(entry.path(), fs::perms(0444));
  fs::permissions(folder, fs::perms(0555));
  // As another user when run as root: root may write anything, another user may not.
  const QStringList as_other =
      ::geteuid() == 0 ? QStringList{"setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"}
                       : QStringList{};
  QTemporaryDir out;
  fs::permissions(out.path().toStdString(), fs::perms::all);
  fs::permissions(dir_.path().toStdString(), fs::perms(0755));
  const auto digests = database_digests(clinic);
  const auto logged_digests = database_digests(logged);
  const auto files = folder_listing(folder);
  QString bin = QStringLiteral(EGOREACH_BIN_DIR "/egoreach-cli");
  QTemporaryDir tools;
  if (!as_other.isEmpty()) {
    // The build tree may be out of the other user's reach: a copy of the executable.
    fs::permissions(tools.path().toStdString(), fs::perms(0755));
    const QString copy = tools.filePath(QStringLiteral("egoreach-cli"));
    QVERIFY(QFile::copy(bin, copy));
    fs::permissions(copy.toStdString(), fs::perms(0755));
    bin = copy;
  }
  const std::vector<QStringList> reads = {
      {"patients", "list", "--db", q(clinic)},
      {"db", "check", "--db", q(clinic)},
      {"db", "backup", "--to", out.path() + "/b.sqlite", "--db", q(clinic)},
      {"export", "--db", q(clinic), "--patient", "P003", "--format", "csv", "--out",
       out.path() + "/csv"},
      {"export", "--db", q(clinic), "--patient", "2", "--format", "fhir", "--out",
       out.path() + "/p.json"},
  };
  for (const QStringList& args : reads) {
    const Run r = run(bin, args, as_other);
    QVERIFY2(r.code == 0, qPrintable(args.join(' ') + ": " + r.err));
    QVERIFY(database_digests(clinic) == digests);
    QCOMPARE(folder_listing(folder), files);
  }
  QVERIFY(QFile::exists(out.path() + "/b.sqlite"));
  QCOMPARE(counts_of(out.path().toStdString() + "/b.sqlite"), counts_of(clinic));
  QVERIFY(QFile::exists(out.path() + "/csv/trials.csv"));
  // The log is read, not merged (and no -shm is made for it).
  const Run listed = run(bin, {"patients", "list", "--db", q(logged)}, as_other);
  QVERIFY2(listed.code == 0, qPrintable(listed.err));
  QVERIFY(listed.out.contains(QStringLiteral("IN-THE-LOG")));
  QCOMPARE(listed.out.count(QLatin1Char('\n')), 7);
  QVERIFY(database_digests(logged) == logged_digests);
  QCOMPARE(folder_listing(folder), files);
  // Writing is refused with a clear error, and nothing changes.
  const Run write = run(bin,
                        {"simulate-session", "--db", q(clinic), "--patient", "1", "--game",
                         "reaching", "--trials", "1"},
                        as_other);
  QCOMPARE(write.code, 1);
  QVERIFY2(write.err.contains(q(clinic)), qPrintable(write.err));
  QVERIFY(database_digests(clinic) == digests);
  QCOMPARE(folder_listing(folder), files);
  fs::permissions(folder, fs::perms::owner_all);
}

void TestCliDbSafety::a_database_in_use_by_another_process_is_read_but_not_restored() {
  const std::string clinic = clinic_copy("in-use");
  const QString backup = path("in-use-backup.sqlite");
  QCOMPARE(cli({"db", "backup", "--to", backup, "--db", q(clinic)}).code, 0);
  // A dashboard-like process that keeps the database open, reading and writing.
  QProcess user;
  user.start(QStringLiteral(EGOREACH_DB_TEST_WORKER), {"dashboard", q(clinic), "3", "600"});
  QVERIFY(user.waitForStarted());
  for (int i = 0; i < 200 && !fs::exists(clinic + "-shm"); ++i)
    QTest::qWait(50);
  QVERIFY(fs::exists(clinic + "-shm"));
  // Reading works through SQLite's locks; restoring under it is refused.
  const Run listed = cli({"patients", "list", "--db", q(clinic)});
  QVERIFY2(listed.code == 0, qPrintable(listed.err));
  QCOMPARE(listed.out.count(QLatin1Char('\n')), 6);
  const Run checked = cli({"db", "check", "--db", q(clinic)});
  QVERIFY2(checked.code == 0, qPrintable(checked.err));
  const Run copied = cli({"db", "backup", "--to", path("in-use-live.sqlite"), "--db", q(clinic)});
  QVERIFY2(copied.code == 0, qPrintable(copied.err));
  const Run restore = cli({"db", "restore", "--from", backup, "--db", q(clinic)});
  QCOMPARE(restore.code, 1);
  QVERIFY2(restore.err.contains(QStringLiteral("in use by another process")),
           qPrintable(restore.err));
  QVERIFY(user.state() == QProcess::Running);
  user.kill();
  user.waitForFinished();
  // Once it is gone (killed: its log is left behind, and read), restoring works.
  const Run after = cli({"db", "restore", "--from", backup, "--db", q(clinic)});
  QVERIFY2(after.code == 0, qPrintable(after.err));
  QCOMPARE(counts_of(clinic), QStringLiteral("6 patients, 18 sessions, 360 trials"));
}

QTEST_GUILESS_MAIN(TestCliDbSafety)
#include "test_cli_db_safety.moc"
