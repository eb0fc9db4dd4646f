// Every output of every command through the atomic output rules (core/io/atomic_file.h), as
// real processes: distort and retarget --out, export --format fhir|csv --out, db backup --to.
// A new file is 0600 (a folder 0700), an existing file keeps its mode, a link is followed and
// kept, a folder, a device, a FIFO or a socket is refused with an error naming it and left as
// it was, names at NAME_MAX and paths at PATH_MAX work, and no temporary file is ever left.
#include <QtTest>

#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <filesystem>
#include <functional>

#include "../core/support/file_fixtures.h"
#include "child_process.h"
#include "egoreach/db/database.h"
#include "egoreach/db/patients.h"
#include "humanoid_bvh.h"

using namespace egoreach;
using namespace egoreach::test;
namespace fs = std::filesystem;

class TestCliOutputs : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void init() { dir_ = std::make_unique<QTemporaryDir>(); }
  void file_outputs_follow_the_rules_data();
  void file_outputs_follow_the_rules();
  void csv_export_writes_a_new_folder_or_nothing();
  void an_output_never_replaces_an_input();

 private:
  std::string path(const std::string& name) const {
    return dir_->filePath(QString::fromStdString(name)).toStdString();
  }
  static std::vector<std::string> entries(const std::string& folder) {
    return folder_entries(folder);
  }
  QTemporaryDir fixtures_;
  std::unique_ptr<QTemporaryDir> dir_;  // a fresh output folder for each test function
  std::string humanoid_, target_, database_, patient_;
};

namespace {

void put(const std::string& file, const std::string& content, mode_t mode) {
  QFile f(QString::fromStdString(file));
  if (!f.open(QIODevice::WriteOnly))
    qFatal("cannot write %s", file.c_str());
  f.write(content.data(), static_cast<qint64>(content.size()));
  f.close();
  ::chmod(file.c_str(), mode);
}

// What a command's output looks like when complete, to tell it from any earlier content.
bool looks_complete(const std::string& kind, const std::string& content) {
  if (kind == "bvh")
    return content.rfind("HIERARCHY\n", 0) == 0 && content.back() == '\n';
  if (kind == "fhir")
    return content.find("\"resourceType\": \"Bundle\"") != std::string::npos;
  return content.rfind("SQLite format 3", 0) == 0;
}

}  // namespace

void TestCliOutputs::initTestCase() {
  QVERIFY(fixtures_.isValid());
  humanoid_ = fixtures_.filePath("humanoid.bvh").toStdString();
  target_ = fixtures_.filePath("target.bvh").toStdString();
  put(humanoid_, humanoid_bvh(10), 0600);
  put(target_, humanoid_bvh(1, 1.5f), 0600);
  database_ = fixtures_.filePath("clinic.sqlite").toStdString();
  auto database = db::Database::open(db::DatabaseLocation::sqlite(database_));
  QVERIFY2(database.ok(), database.ok() ? "" : database.error().c_str());
  db::PatientData patient;
  patient.pseudonym = "O001";
  patient.handedness = "left";
  patient.affected_side = "left";
  patient.height_m = 1.6;
  auto id =
      db::PatientRepository(database.value()).create(db::Principal::local_operator(), patient);
  QVERIFY(id.ok());
  patient_ = std::to_string(id.value());
}

void TestCliOutputs::file_outputs_follow_the_rules_data() {
  QTest::addColumn<QString>("kind");
  QTest::addColumn<QStringList>("before");  // the arguments before the output path
  QTest::addColumn<QString>("option");
  QTest::addColumn<QStringList>("after");
  auto row = [](const char* name, const char* kind, const QStringList& before, const char* option,
                const QStringList& after) {
    QTest::newRow(name) << kind << before << option << after;
  };
  const QString in = QString::fromStdString(humanoid_);
  row("distort", "bvh", {"distort", "--in", in}, "--out", {"--gain-db", "3"});
  row("retarget", "bvh", {"retarget", "--in", in, "--target", QString::fromStdString(target_)},
      "--out", {"--gain-db", "1"});
  row("export fhir", "fhir",
      {"export", "--db", QString::fromStdString(database_), "--patient",
       QString::fromStdString(patient_), "--format", "fhir"},
      "--out", {});
  row("db backup", "sqlite", {"db", "backup", "--db", QString::fromStdString(database_)}, "--to",
      {});
}

void TestCliOutputs::file_outputs_follow_the_rules() {
  QFETCH(QString, kind);
  QFETCH(QStringList, before);
  QFETCH(QString, option);
  QFETCH(QStringList, after);
  auto run = [&](const std::string& out) {
    std::vector<std::string> args;
    for (const QString& a : before)
      args.push_back(a.toStdString());
    args.push_back(option.toStdString());
    args.push_back(out);
    for (const QString& a : after)
      args.push_back(a.toStdString());
    return run_child("egoreach-cli", args, 2LL << 30, 60);
  };
  const std::string k = kind.toStdString();
  auto succeeds = [&](const std::string& out) {
    const ChildRun r = run(out);
    if (r.exit_code != 0)
      qWarning("%s", r.err.c_str());
    return r.exit_code == 0;
  };
  auto refuses = [&](const std::string& out, const std::string& what) {
    const ChildRun r = run(out);
    const bool ok = r.exit_code != 0 && r.signal == 0 && !r.timed_out &&
                    r.err.find(out) != std::string::npos &&
                    r.err.find("it is " + what) != std::string::npos;
    if (!ok)
      qWarning("exit %d, signal %d: %s", r.exit_code, r.signal, r.err.c_str());
    return ok;
  };

  // New file: owner-only, whatever the umask was (the child inherits the test's, 022).
  const mode_t previous_mask = ::umask(022);
  QVERIFY(succeeds(path("new.out")));
  QVERIFY(looks_complete(k, file_content(path("new.out"))));
  QCOMPARE(mode_of(path("new.out")) & 07777, mode_t{0600});
  // Existing file: replaced, its mode kept.
  put(path("shared.out"), "old", 0644);
  QVERIFY(succeeds(path("shared.out")));
  QVERIFY(looks_complete(k, file_content(path("shared.out"))));
  QCOMPARE(mode_of(path("shared.out")) & 07777, mode_t{0644});
  ::umask(previous_mask);
  // A link: its target replaced, the link kept.
  fs::create_directory(path("real"));
  put(path("real/target.out"), "old", 0640);
  fs::create_symlink("real/target.out", path("link.out"));
  QVERIFY(succeeds(path("link.out")));
  QVERIFY(fs::is_symlink(path("link.out")));
  QVERIFY(looks_complete(k, file_content(path("real/target.out"))));
  QCOMPARE(mode_of(path("real/target.out")) & 07777, mode_t{0640});

  // Refused, left as they were: a folder, a FIFO, a socket, a device.
  fs::create_directory(path("folder.out"));
  QVERIFY(refuses(path("folder.out"), "a folder"));
  QVERIFY(fs::is_directory(path("folder.out")) && fs::is_empty(path("folder.out")));
  QVERIFY(::mkfifo(path("fifo.out").c_str(), 0600) == 0);
  QVERIFY(refuses(path("fifo.out"), "a FIFO"));
  QVERIFY(S_ISFIFO(mode_of(path("fifo.out"))));
  const std::string socket_path = path("s.out");
  const int sock = bind_socket(socket_path);
  QVERIFY(sock >= 0);
  QVERIFY(refuses(socket_path, "a socket"));
  ::close(sock);
  QVERIFY(S_ISSOCK(mode_of(socket_path)));
  const std::string device = character_device(path("null.out"));
  QVERIFY(refuses(device, "a device"));
  QVERIFY(S_ISCHR(mode_of(device)));
  fs::create_symlink(device, path("to_device.out"));
  QVERIFY(refuses(path("to_device.out"), "a device"));
  QVERIFY(fs::is_symlink(path("to_device.out")) && S_ISCHR(mode_of(device)));

  // A name of NAME_MAX bytes, twice (new, then replaced).
  const std::string longest = path(std::string(NAME_MAX, 'n'));
  QVERIFY(succeeds(longest));
  QVERIFY(succeeds(longest));
  QVERIFY(looks_complete(k, file_content(longest)));
  // A path of PATH_MAX - 1 bytes (SQLite opens files by a path of at most 512 bytes, so a
  // backup cannot go that deep).
  if (k != "sqlite") {
    std::string folder = dir_->path().toStdString();
    while (folder.size() + 1 + 200 + 2 < PATH_MAX) {
      folder += "/" + std::string(200, 'd');
      QVERIFY(::mkdir(folder.c_str(), 0700) == 0);
    }
    folder += "/" + std::string(PATH_MAX - 1 - folder.size() - 1 - 2, 'e');
    QVERIFY(::mkdir(folder.c_str(), 0700) == 0);
    const std::string deep = folder + "/x";
    QCOMPARE(deep.size(), std::size_t{PATH_MAX - 1});
    QVERIFY(succeeds(deep));
    QVERIFY(looks_complete(k, file_content(deep)));
    QVERIFY(no_temporary_in(entries(folder)));
  }
  QVERIFY(no_temporary_in(entries(dir_->path().toStdString())));
  QVERIFY(no_temporary_in(entries(path("real"))));
}

void TestCliOutputs::csv_export_writes_a_new_folder_or_nothing() {
  auto run = [&](const std::string& out) {
    return run_child("egoreach-cli", {"export", "--db", database_, "--patient", patient_,
                                      "--format", "csv", "--out", out});
  };
  const mode_t previous_mask = ::umask(022);
  const ChildRun made = run(path("export"));
  ::umask(previous_mask);
  QVERIFY2(made.exit_code == 0, made.err.c_str());
  QCOMPARE(mode_of(path("export")) & 07777, mode_t{0700});
  QCOMPARE(entries(path("export")),
           (std::vector<std::string>{"scores.csv", "sessions.csv", "trials.csv"}));
  for (const char* file : {"scores.csv", "sessions.csv", "trials.csv"})
    QCOMPARE(mode_of(path("export") + "/" + file) & 07777, mode_t{0600});
  // Anything already there is refused and left alone.
  put(path("file"), "mine", 0644);
  fs::create_symlink("nowhere", path("dangling"));
  QVERIFY(::mkfifo(path("fifo").c_str(), 0600) == 0);
  for (const char* taken : {"export", "file", "dangling", "fifo"}) {
    const ChildRun r = run(path(taken));
    QVERIFY(r.exit_code != 0 && !r.timed_out);
    QVERIFY2(r.err.find(path(taken) + ": it already exists") != std::string::npos, r.err.c_str());
  }
  QCOMPARE(entries(path("export")),
           (std::vector<std::string>{"scores.csv", "sessions.csv", "trials.csv"}));
  QCOMPARE(file_content(path("file")), std::string("mine"));
  QVERIFY(fs::is_symlink(path("dangling")) && !fs::exists(path("nowhere")));
  QVERIFY(S_ISFIFO(mode_of(path("fifo"))));
  QVERIFY(no_temporary_in(entries(dir_->path().toStdString())));
}

// distort, retarget and track refuse an --out that is one of their inputs, named directly,
// through another path or through a symbolic link; the input stays byte for byte.
void TestCliOutputs::an_output_never_replaces_an_input() {
  const std::string in = path("in.bvh");
  const std::string target = path("target.bvh");
  put(in, humanoid_bvh(10), 0600);
  put(target, humanoid_bvh(1, 1.5f), 0600);
  const std::string link = path("link.bvh");
  QVERIFY(::symlink(in.c_str(), link.c_str()) == 0);
  const std::string dotted = dir_->path().toStdString() + "/./in.bvh";
  const std::string in_before = file_content(in);
  const std::string target_before = file_content(target);
  const std::vector<std::vector<std::string>> commands = {
      {"distort", "--in", in, "--gain-db", "3", "--out"},
      {"retarget", "--in", in, "--target", target, "--out"},
      {"track", "--in", in, "--out"},
  };
  for (const auto& command : commands) {
    for (const std::string& out : {in, dotted, link}) {
      std::vector<std::string> args = command;
      args.push_back(out);
      const ChildRun r = run_child("egoreach-cli", args, 2LL << 30, 60);
      QVERIFY2(r.exit_code == 1 && r.err.find("is the --in file") != std::string::npos,
               (command[0] + " --out " + out + ": " + r.err).c_str());
    }
  }
  std::vector<std::string> over_target = commands[1];
  over_target.push_back(target);
  const ChildRun r = run_child("egoreach-cli", over_target, 2LL << 30, 60);
  QVERIFY2(r.exit_code == 1 && r.err.find("is the --target file") != std::string::npos,
           r.err.c_str());
  QVERIFY(file_content(in) == in_before);
  QVERIFY(file_content(target) == target_before);
  QVERIFY(std::filesystem::is_symlink(link));
  // A different output is written as before.
  std::vector<std::string> fine = commands[0];
  fine.push_back(path("out.bvh"));
  QCOMPARE(run_child("egoreach-cli", fine, 2LL << 30, 60).exit_code, 0);
}

QTEST_GUILESS_MAIN(TestCliOutputs)
#include "test_cli_outputs.moc"
