// A seeded fuzz test of the database readers, run by CTest: corrupted copies of a small
// demo clinic (2 patients, 4 sessions of 4 trials played by the real games, with their
// recordings and details) go through every command that reads, as real processes:
//   random-page     1 to 64 random bytes written into a random page (any page)
//   content         random bytes in the pages holding recordings and trial details
//   truncated       the file cut at a random length (0 included)
//   foreign-wal     an intact copy beside the -wal of another clinic
//   damaged-wal     the clinic with a log a killed game left, random bytes in the log
// Asserted for every case: no command ends by a signal or hangs, each exits 0 or 1 with a
// message; the database, its -wal and -shm are byte for byte as they were (a damage
// record may appear beside them); db check reports damage for every content, truncated
// and foreign-wal case, and for every case where the content can no longer be read; after
// a check that found damage, writes are refused; an export that fails names the problem.
// Fixed seed, a budget of about a minute; the counts are printed at the end.
#include <QtTest>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include <QCryptographicHash>
#include <QProcess>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QTemporaryDir>

#include "db_test_support.h"
#include "egoreach/db/demo_clinic.h"
#include "session/demo_sessions.h"

using namespace egoreach;
using namespace egoreach::db::testing;
namespace fs = std::filesystem;

class TestCliDbFuzz : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void corrupted_copies_never_crash_a_command_nor_change_a_file();

 private:
  QTemporaryDir dir_;
  std::string clinic_;       // the pristine small clinic
  std::string foreign_wal_;  // another clinic's log
  std::string pending_;      // the clinic with a pending log (its -wal and -shm beside it)
  std::vector<ContentPage> content_pages_;
  std::int64_t pages_ = 0;
};

namespace {

constexpr auto kBudget = std::chrono::seconds(60);
constexpr std::uint32_t kSeed = 20240607;
constexpr int kPageSize = 4096;
// The transactions of the log a killed game left, one patient each.
const std::vector<std::string> kPending = {"PENDING-1", "PENDING-2", "PENDING-3",
                                           "PENDING-4", "PENDING-5", "PENDING-6"};

QString q(const std::string& s) {
  return QString::fromStdString(s);
}

struct Run {
  int code = -1;  // -1: killed by a signal, or hung
  QString out, err;
};

Run cli(const QStringList& args) {
  QProcess p;
  p.start(QStringLiteral(EGOREACH_BIN_DIR "/egoreach-cli"), args);
  Run r;
  if (!p.waitForFinished(60000)) {
    p.kill();
    p.waitForFinished();
    r.err = QStringLiteral("hung");
    return r;
  }
  r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = QString::fromUtf8(p.readAllStandardOutput());
  r.err = QString::fromUtf8(p.readAllStandardError());
  return r;
}

// A plain read of every row of every table, hashed, and of the checksummed columns alone:
// what a reader sees, independently of the code under test. Empty when unreadable.
struct Dump {
  bool readable = false;
  QByteArray all, checksummed;
};
Dump dump_of(const std::string& path) {
  Dump d;
  with_plain_reader(path, [&](QSqlDatabase& c) {
    QCryptographicHash all(QCryptographicHash::Sha256), sums(QCryptographicHash::Sha256);
    QSqlQuery tables(c);
    bool ok = tables.exec(
        QStringLiteral("SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name"));
    QStringList names;
    while (ok && tables.next())
      names << tables.value(0).toString();
    ok = ok && !tables.lastError().isValid() && !names.isEmpty();
    for (const QString& table : names) {
      QSqlQuery rows(c);
      ok = ok && rows.exec(QStringLiteral("SELECT * FROM %1 ORDER BY rowid").arg(table));
      while (ok && rows.next()) {
        for (int i = 0; i < rows.record().count(); ++i) {
          const QByteArray v = rows.value(i).toByteArray();
          all.addData(v);
          all.addData(QByteArrayView("\x1f", 1));
          const QString column = rows.record().fieldName(i);
          if ((table == QStringLiteral("motion_recordings") &&
               (column == QStringLiteral("data") || column == QStringLiteral("data_sha256"))) ||
              (table == QStringLiteral("trials") && column.startsWith(QStringLiteral("details"))))
            sums.addData(v);
        }
      }
      ok = ok && !rows.lastError().isValid();
    }
    d.readable = ok;
    d.all = all.result();
    d.checksummed = sums.result();
  });
  return d;
}

// The log of another clinic with many pages, as a game killed mid-session leaves it.
std::string foreign_log(const std::string& folder) {
  const std::string other = folder + "/other.sqlite";
  {
    auto db = egoreach::db::Database::open(egoreach::db::DatabaseLocation::sqlite(other));
    if (!db)
      return {};
    seed_clinic(db.value(), 2, 3);
  }
  const std::string copy = folder + "/other-copy.sqlite";
  if (!copy_with_pending_log(other, copy, {"STRANGER"}).empty())
    return {};
  return read_file(copy + "-wal");
}

void write_at(const std::string& path, std::int64_t offset, const std::string& bytes) {
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(offset);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

struct KindStats {
  int cases = 0, check_found = 0, check_passed = 0, unreadable = 0, changed_unchecked = 0;
  int last_transaction_lost = 0;
};

// How many of the pending patients SQLite itself sees in a private copy of the database and
// its log (a normal connection replays the log there): what the log still holds.
int pending_seen(const std::string& db, const std::string& scratch) {
  for (const char* suffix : {"", "-wal", "-shm"}) {
    fs::remove(scratch + suffix);
    if (fs::exists(db + suffix))
      fs::copy_file(db + suffix, scratch + suffix);
  }
  static int counter = 0;
  const QString name = QStringLiteral("pending-%1").arg(counter++);
  int seen = -1;
  {
    QSqlDatabase c = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
    c.setDatabaseName(q(scratch));
    QSqlQuery s(c);
    if (c.open() &&
        s.exec(QStringLiteral("SELECT COUNT(*) FROM patients WHERE pseudonym LIKE 'PENDING-%'")) &&
        s.next())
      seen = s.value(0).toInt();
    c.close();
  }
  QSqlDatabase::removeDatabase(name);
  return seen;
}

}  // namespace

void TestCliDbFuzz::initTestCase() {
  QVERIFY(dir_.isValid());
  clinic_ = dir_.filePath(QStringLiteral("clinic.sqlite")).toStdString();
  {
    auto db = db::Database::open(db::DatabaseLocation::sqlite(clinic_));
    QVERIFY(db.ok());
    db::DemoOptions options;
    options.patient_count = 2;
    options.sessions_per_patient = 0;
    options.password_cost = db::PasswordCost::minimal();
    auto clinic = db::create_demo_clinic(db.value(), options);
    QVERIFY2(clinic.ok(), clinic.ok() ? "" : clinic.error().c_str());
    auto played = session::play_demo_sessions(db.value(), clinic.value().patient_ids, 2, 4, 3);
    QVERIFY2(played.ok(), played.ok() ? "" : played.error().c_str());
    QCOMPARE(played.value().trials, 16);
  }
  const Run check = cli({"db", "check", "--db", q(clinic_)});
  QVERIFY2(check.code == 0, qPrintable(check.err));
  pages_ = static_cast<std::int64_t>(fs::file_size(clinic_)) / kPageSize;
  content_pages_ = content_pages(clinic_);
  QVERIFY(content_pages_.size() > 20);
  const std::string others = dir_.filePath(QStringLiteral("others")).toStdString();
  fs::create_directories(others);
  foreign_wal_ = foreign_log(others);
  QVERIFY(foreign_wal_.size() > 32);
  pending_ = dir_.filePath(QStringLiteral("pending.sqlite")).toStdString();
  const std::string seed = dir_.filePath(QStringLiteral("seed.sqlite")).toStdString();
  fs::copy_file(clinic_, seed);
  QVERIFY(copy_with_pending_log(seed, pending_, kPending).empty());
  qInfo("fuzz: clinic of %lld pages, %zu holding recordings and details, seed %u",
        static_cast<long long>(pages_), content_pages_.size(), kSeed);
}

void TestCliDbFuzz::corrupted_copies_never_crash_a_command_nor_change_a_file() {
  const char* kinds[] = {"random-page", "content", "truncated", "foreign-wal", "damaged-wal"};
  std::map<std::string, KindStats> stats;
  const Dump original = dump_of(clinic_);
  QVERIFY(original.readable);
  std::mt19937 rng(kSeed);
  const auto start = std::chrono::steady_clock::now();
  int n = 0;
  for (; std::chrono::steady_clock::now() - start < kBudget; ++n) {
    const std::string kind = kinds[n % 5];
    const std::string folder = dir_.filePath(QStringLiteral("case%1").arg(n)).toStdString();
    fs::create_directories(folder);
    const std::string db = folder + "/clinic.sqlite";
    const std::string what = "case " + std::to_string(n) + " (" + kind + ")";
    if (kind == "damaged-wal") {
      for (const char* suffix : {"", "-wal", "-shm"})
        fs::copy_file(pending_ + suffix, db + suffix);
    } else {
      fs::copy_file(clinic_, db);
    }
    if (kind == "random-page") {
      const std::int64_t page = rng() % pages_;
      const int length = 1 + static_cast<int>(rng() % 64);
      std::string bytes(static_cast<std::size_t>(length), '\0');
      for (char& b : bytes)
        b = static_cast<char>(rng());
      write_at(db, page * kPageSize + rng() % (kPageSize - length), bytes);
    } else if (kind == "content") {
      damage_content(db, content_pages_[rng() % content_pages_.size()], rng, 32);
    } else if (kind == "truncated") {
      fs::resize_file(db, rng() % fs::file_size(db));
    } else if (kind == "foreign-wal") {
      std::ofstream(db + "-wal", std::ios::binary) << foreign_wal_;
    } else {
      const auto size = fs::file_size(db + "-wal");
      std::string bytes(1 + rng() % 16, '\0');
      for (char& b : bytes)
        b = static_cast<char>(rng());
      write_at(db + "-wal", static_cast<std::int64_t>(rng() % (size - bytes.size())), bytes);
    }
    const auto digests = database_digests(db);
    const auto files = folder_listing(folder);
    const QString out = q(folder + "/out");
    const QString d = q(db);

    const Run check = cli({"db", "check", "--db", d});
    const std::vector<QStringList> reads = {
        {"patients", "list", "--db", d},
        {"export", "--db", d, "--patient", "1", "--format", "fhir", "--out", out + ".json"},
        {"export", "--db", d, "--patient", "P002", "--format", "csv", "--out", out + "-csv"},
        {"db", "backup", "--to", out + "-backup.sqlite", "--db", d},
        {"db", "restore", "--from", d, "--db", out + "-restored.sqlite"},
    };
    std::vector<Run> runs{check};
    for (const QStringList& args : reads)
      runs.push_back(cli(args));
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const Run& r = runs[i];
      const QString command = i == 0 ? QStringLiteral("db check") : reads[i - 1].join(' ');
      QVERIFY2(r.code == 0 || r.code == 1, qPrintable(q(what) + ": " + command + " exited " +
                                                      QString::number(r.code) + ": " + r.err));
      if (r.code == 1) {
        // A message (after any progress lines) naming the command.
        static const QRegularExpression message(QStringLiteral("(^|\\n)egoreach-cli \\S+"));
        QVERIFY2(r.err.contains(message), qPrintable(q(what) + ": " + r.err));
      }
    }
    const bool damage_reported = check.code != 0;
    if (damage_reported) {
      // Damage known: writes refused, and a backup or a restore from it refused too.
      const Run write = cli(
          {"simulate-session", "--db", d, "--patient", "1", "--game", "reaching", "--trials", "1"});
      QVERIFY2(write.code == 1, qPrintable(q(what) + ": simulate-session: " + write.err));
      QVERIFY2(runs[4].code == 1 && runs[5].code == 1, qPrintable(q(what)));
    }
    // Nothing written: the files as they were, at most a damage record beside them.
    QVERIFY2(database_digests(db) == digests, what.c_str());
    std::vector<std::string> now;
    for (const std::string& f : folder_listing(folder)) {
      if (f != "clinic.sqlite-damaged" && f.rfind("out", 0) != 0)
        now.push_back(f);
    }
    QVERIFY2(now == files, what.c_str());

    KindStats& s = stats[kind];
    ++s.cases;
    (damage_reported ? s.check_found : s.check_passed)++;
    if (kind == "content" || kind == "truncated" || kind == "foreign-wal") {
      QVERIFY2(damage_reported, qPrintable(q(what) + ": db check passed: " + check.out));
    }
    if (kind == "damaged-wal") {
      // SQLite drops a damaged log from the damage on: losing more than the last
      // transaction (which only a crash can cut short) must be reported.
      const int seen = pending_seen(db, folder + "/scratch.sqlite");
      const int all = static_cast<int>(kPending.size());
      if (seen == all - 1)
        ++s.last_transaction_lost;
      if (seen >= 0 && seen < all - 1) {
        QVERIFY2(damage_reported,
                 qPrintable(q(what) + ": the log lost " + QString::number(all - seen) +
                            " transactions, yet db check passed"));
      }
    }
    if (kind == "random-page") {
      const Dump seen = dump_of(db);
      if (!seen.readable) {
        ++s.unreadable;
        QVERIFY2(damage_reported, qPrintable(q(what) + ": unreadable, yet db check passed"));
      } else if (seen.checksummed != original.checksummed) {
        QVERIFY2(damage_reported, qPrintable(q(what) + ": checksummed bytes changed, yet db check "
                                                       "passed"));
      } else if (seen.all != original.all && !damage_reported) {
        ++s.changed_unchecked;  // a value no checksum covers (a REAL, a short text)
      }
    }
    fs::remove_all(folder);
  }
  int total = 0;
  for (const char* kind : kinds) {
    const KindStats& s = stats[kind];
    total += s.cases;
    qInfo(
        "fuzz: %-12s %4d cases: db check reported damage in %d, passed %d (unreadable %d, "
        "changed values without a checksum %d, only the last logged transaction lost %d)",
        kind, s.cases, s.check_found, s.check_passed, s.unreadable, s.changed_unchecked,
        s.last_transaction_lost);
  }
  qInfo("fuzz: %d cases (6 commands each, and a write after damage was found) in %lld s", total,
        static_cast<long long>(std::chrono::duration_cast<std::chrono::seconds>(
                                   std::chrono::steady_clock::now() - start)
                                   .count()));
  QVERIFY(total >= 10);
}

QTEST_GUILESS_MAIN(TestCliDbFuzz)
#include "test_cli_db_fuzz.moc"
