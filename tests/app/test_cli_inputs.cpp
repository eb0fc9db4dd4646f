// Every command that reads a user's file, run as a real process on hostile input: /dev/zero,
// a 2 GB file, a 100 MB line, a declared frame count the file does not hold, absurd values,
// options outside the product's range. Each is refused with an error naming the file (and
// line) or the option, writes nothing, and its peak resident memory (measured by wait4 on the
// child) stays bounded; extreme but valid input and options never produce a file with a
// non-finite value.
#include <QtTest>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <string>
#include <vector>

#include "child_process.h"
#include "egoreach/core/motion/bvh.h"
#include "egoreach/db/database.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/programs.h"
#include "humanoid_bvh.h"

using namespace egoreach;
using namespace egoreach::test;

class TestCliInputs : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void hostile_files_are_refused_with_bounded_memory_data();
  void hostile_files_are_refused_with_bounded_memory();
  void absurd_values_are_refused_with_file_and_line_data();
  void absurd_values_are_refused_with_file_and_line();
  void options_outside_the_product_range_are_refused_data();
  void options_outside_the_product_range_are_refused();
  void extreme_valid_input_never_writes_non_finite_values_data();
  void extreme_valid_input_never_writes_non_finite_values();

 private:
  std::string path(const std::string& name) const {
    return dir_.filePath(QString::fromStdString(name)).toStdString();
  }
  std::string write(const std::string& name, const std::string& content) const {
    QFile file(QString::fromStdString(path(name)));
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(content.data(), static_cast<qint64>(content.size())) !=
            static_cast<qint64>(content.size()))
      qFatal("cannot write %s", name.c_str());
    return path(name);
  }
  QTemporaryDir dir_;
  std::string humanoid_, target_, database_;
  std::string patient_;
};

namespace {

// The peak any refusal below may reach: the executable itself is about 10-20 MiB.
constexpr long long kBoundedPeakBytes = 64LL << 20;

// `text` with the line that starts with `prefix` replaced.
std::string replace_line(const std::string& text, const std::string& prefix,
                         const std::string& line) {
  const std::size_t at = text.find("\n" + prefix) + 1;
  return text.substr(0, at) + line + text.substr(text.find('\n', at));
}

int line_of(const std::string& text, const std::string& prefix) {
  const std::size_t at = text.find("\n" + prefix) + 1;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

std::string sparse(const std::string& file, long long bytes) {
  if (!make_sparse_file(file, bytes))
    qFatal("cannot create %s", file.c_str());
  return file;
}

QStringList qt(const std::vector<std::string>& args) {
  QStringList list;
  for (const std::string& a : args)
    list << QString::fromStdString(a);
  return list;
}

std::vector<std::string> std_args(const QStringList& args) {
  std::vector<std::string> out;
  for (const QString& a : args)
    out.push_back(a.toStdString());
  return out;
}

}  // namespace

void TestCliInputs::initTestCase() {
  QVERIFY(dir_.isValid());
  humanoid_ = write("humanoid.bvh", humanoid_bvh(30));
  target_ = write("target.bvh", humanoid_bvh(1, 1.5f));
  database_ = path("clinic.sqlite");
  auto database = db::Database::open(db::DatabaseLocation::sqlite(database_));
  QVERIFY2(database.ok(), database.ok() ? "" : database.error().c_str());
  const db::Principal op = db::Principal::local_operator();
  db::PatientData patient;
  patient.pseudonym = "I001";
  patient.handedness = "right";
  patient.affected_side = "right";
  patient.height_m = 1.7;
  auto id = db::PatientRepository(database.value()).create(op, patient);
  QVERIFY(id.ok());
  patient_ = std::to_string(id.value());
  db::ProgramData program;
  program.patient_id = id.value();
  program.name = "inputs";
  program.games = {"reaching"};
  program.trials_per_session = 2;
  program.gain_policy = "fixed";
  program.gain_db = 1.0;
  program.min_gain_db = -1.0;
  program.max_gain_db = 2.0;
  QVERIFY(db::ProgramRepository(database.value()).create(op, program).ok());
}

void TestCliInputs::hostile_files_are_refused_with_bounded_memory_data() {
  QTest::addColumn<QString>("program");
  QTest::addColumn<QStringList>("args");
  QTest::addColumn<QString>("expected");
  const std::string two_gb = sparse(path("two_gb.bvh"), 2LL << 30);
  const std::string one_line = sparse(path("one_line.bvh"), 100LL << 20);
  const std::string two_gb_csv = sparse(path("two_gb.csv"), 2LL << 30);
  // A frame count the text cannot hold, and one it can only hold in blank lines: the reader
  // reserves that much without touching it, so the memory is not resident.
  const std::string one_frame = humanoid_bvh(1);
  const std::string header = one_frame.substr(0, one_frame.find("Frames:"));
  const auto channels =
      static_cast<std::size_t>(parse_bvh(one_frame, "one frame").value().channels_per_frame);
  const std::string lying = write("lying.bvh", header + "Frames: 2147483647\nFrame Time: 0.01\n");
  const std::string blank =
      write("blank.bvh", header + "Frames: 150000\nFrame Time: 0.01\n" +
                             std::string(std::size_t{150000} * 2 * channels, '\n'));
  const std::string out = path("never.bvh");
  auto row = [](const char* name, const char* program, const std::vector<std::string>& args,
                const std::string& expected) {
    QTest::newRow(name) << program << qt(args) << QString::fromStdString(expected);
  };
  const char* bvh_line = "line longer than 1 MiB (the limit for a BVH file)";
  row("distort --in /dev/zero", "egoreach-cli",
      {"distort", "--in", "/dev/zero", "--out", out, "--gain-db", "3"},
      std::string("/dev/zero:1: ") + bvh_line);
  row("distort --in 2 GB", "egoreach-cli",
      {"distort", "--in", two_gb, "--out", out, "--gain-db", "3"},
      two_gb + ": larger than 512 MiB (the limit for a BVH file)");
  row("distort --in 100 MB line", "egoreach-cli",
      {"distort", "--in", one_line, "--out", out, "--gain-db", "3"}, one_line + ":1: " + bvh_line);
  row("distort --in lying frame count", "egoreach-cli",
      {"distort", "--in", lying, "--out", out, "--gain-db", "3"},
      "frame count 2147483647 is more than the file can hold");
  row("distort --in frames in blank lines", "egoreach-cli",
      {"distort", "--in", blank, "--out", out, "--gain-db", "3"},
      "file ends after 0 frame lines, but 'Frames: 150000'");
  row("distort --body /dev/zero", "egoreach-cli",
      {"distort", "--in", humanoid_, "--out", out, "--gain-db", "3", "--body", "/dev/zero"},
      "/dev/zero:1: line longer than 4 KiB (the limit for a body calibration)");
  row("retarget --in /dev/zero", "egoreach-cli",
      {"retarget", "--in", "/dev/zero", "--target", target_, "--out", out},
      std::string("/dev/zero:1: ") + bvh_line);
  row("retarget --target /dev/zero", "egoreach-cli",
      {"retarget", "--in", humanoid_, "--target", "/dev/zero", "--out", out},
      std::string("/dev/zero:1: ") + bvh_line);
  row("retarget --target 2 GB", "egoreach-cli",
      {"retarget", "--in", humanoid_, "--target", two_gb, "--out", out}, "larger than 512 MiB");
  row("retarget --source-body /dev/zero", "egoreach-cli",
      {"retarget", "--in", humanoid_, "--target", target_, "--out", out, "--source-body",
       "/dev/zero"},
      "/dev/zero:1: line longer than 4 KiB");
  row("metrics --in /dev/zero", "egoreach-cli", {"metrics", "--in", "/dev/zero"},
      "/dev/zero:1: line longer than 4 KiB (the limit for a trajectory file)");
  row("metrics --in 2 GB", "egoreach-cli", {"metrics", "--in", two_gb_csv},
      two_gb_csv + ": larger than 16 MiB (the limit for a trajectory file)");
  // Valid lines, but 50,001 samples 0.1 us apart set the median interval for 50,000 samples
  // 0.099 s apart: resampled at that interval, the grid would hold 5e10 samples.
  std::string irregular = "t,x,y,z\n";
  char sample[96];
  double t = 0.0;
  for (int i = 0; i < 100000; ++i) {
    t += i <= 50000 ? 1e-7 : 0.099;
    std::snprintf(sample, sizeof sample, "%.12f,%.6f,0,0\n", t, i * 1e-5);
    irregular += sample;
  }
  row("metrics --in irregular sampling", "egoreach-cli",
      {"metrics", "--in", write("irregular.csv", irregular)}, "sampling too irregular to resample");
  row("egoreach-play --motion /dev/zero", "egoreach-play",
      {"--game", "reaching", "--db", database_, "--patient", patient_, "--headless", "--motion",
       "/dev/zero"},
      std::string("/dev/zero:1: ") + bvh_line);
  row("egoreach-play --motion 100 MB line", "egoreach-play",
      {"--game", "reaching", "--db", database_, "--patient", patient_, "--headless", "--motion",
       one_line},
      one_line + ":1: " + bvh_line);
}

void TestCliInputs::hostile_files_are_refused_with_bounded_memory() {
  QFETCH(QString, program);
  QFETCH(QStringList, args);
  QFETCH(QString, expected);
  const ChildRun run = run_child(program.toStdString(), std_args(args));
  QVERIFY2(!run.timed_out && run.signal == 0,
           qPrintable(
               QString("signal %1, err: %2").arg(run.signal).arg(QString::fromStdString(run.err))));
  QVERIFY2(run.exit_code != 0, run.out.c_str());
  QVERIFY2(run.err.find(expected.toStdString()) != std::string::npos, run.err.c_str());
  QVERIFY(!QFile::exists(QString::fromStdString(path("never.bvh"))));
  qInfo("peak resident memory %lld KiB", run.peak_resident_bytes / 1024);
  QVERIFY2(run.peak_resident_bytes < kBoundedPeakBytes,
           qPrintable(QString("peak %1 bytes").arg(run.peak_resident_bytes)));
}

void TestCliInputs::absurd_values_are_refused_with_file_and_line_data() {
  QTest::addColumn<QStringList>("args");
  QTest::addColumn<QString>("expected");
  const std::string valid = humanoid_bvh(3);
  const std::string frame_line = valid.substr(valid.find("Frame Time:"));
  const int first_frame = line_of(valid, "Frame Time:") + 1;
  const std::string first_values = frame_line.substr(frame_line.find('\n') + 1);
  const std::string huge_position =
      write("huge_position.bvh", valid.substr(0, valid.find(first_values)) + "1e308" +
                                     first_values.substr(first_values.find(' ')));
  const std::string huge_time =
      write("huge_time.bvh", replace_line(valid, "Frame Time:", "Frame Time: 1e308"));
  std::string calibration;
  for (int i = 0; i < 31; ++i)
    calibration += i == 0 ? "1e308, 0, 0\n" : "0.1, 1, 0\n";
  const std::string huge_calibration = write("huge.csv", calibration);
  const std::string inf_trajectory = write("inf.csv", "t,x,y,z\n0,0,0,0\n0.01,inf,0,0\n");
  const std::string out = path("never.bvh");
  auto row = [](const char* name, const std::vector<std::string>& args,
                const std::string& expected) {
    QTest::newRow(name) << qt(args) << QString::fromStdString(expected);
  };
  row("distort: position 1e308", {"distort", "--in", huge_position, "--out", out, "--gain-db", "3"},
      huge_position + ":" + std::to_string(first_frame) +
          ": frame 0: 'Hips' Xposition '1e308' is beyond 1 km (read as metres)");
  row("retarget: position 1e308",
      {"retarget", "--in", huge_position, "--target", target_, "--out", out},
      huge_position + ":" + std::to_string(first_frame) + ": frame 0: 'Hips' Xposition");
  row("retarget: target position 1e308",
      {"retarget", "--in", humanoid_, "--target", huge_position, "--out", out},
      huge_position + ":" + std::to_string(first_frame) + ":");
  row("distort: frame time 1e308", {"distort", "--in", huge_time, "--out", out, "--gain-db", "3"},
      huge_time + ":" + std::to_string(first_frame - 1) +
          ": Frame Time '1e308' is outside [0.0001, 10] s");
  row("distort: calibration 1e308",
      {"distort", "--in", humanoid_, "--out", out, "--gain-db", "3", "--body", huge_calibration},
      huge_calibration + ":1: '1e308' is beyond 1e5 (1 km in centimetres)");
  row("metrics: inf", {"metrics", "--in", inf_trajectory},
      inf_trajectory + ":3: 'inf' is beyond 1 km");
}

void TestCliInputs::absurd_values_are_refused_with_file_and_line() {
  QFETCH(QStringList, args);
  QFETCH(QString, expected);
  const ChildRun run = run_child("egoreach-cli", std_args(args));
  QCOMPARE(run.signal, 0);
  QCOMPARE(run.exit_code, 1);
  QVERIFY2(run.err.find(expected.toStdString()) != std::string::npos, run.err.c_str());
  QVERIFY(run.out.empty());
  QVERIFY(!QFile::exists(QString::fromStdString(path("never.bvh"))));
}

void TestCliInputs::options_outside_the_product_range_are_refused_data() {
  QTest::addColumn<QString>("program");
  QTest::addColumn<QStringList>("args");
  QTest::addColumn<QString>("expected");
  const std::string out = path("never.bvh");
  const std::vector<std::string> distort = {"distort", "--in", humanoid_, "--out", out};
  const std::vector<std::string> retarget = {"retarget", "--in",  humanoid_, "--target",
                                             target_,    "--out", out};
  auto row = [](const std::string& name, const char* program, std::vector<std::string> args,
                const std::vector<std::string>& more, const std::string& expected) {
    args.insert(args.end(), more.begin(), more.end());
    QTest::newRow(name.c_str()) << program << qt(args) << QString::fromStdString(expected);
  };
  const std::string gain_range = "must be within -20.0 dB (x0.010) to +20.0 dB (x100.0), got ";
  for (const auto& [name, base] :
       {std::pair{"distort", distort}, std::pair{"retarget", retarget}}) {
    const std::string n = name;
    row(n + " --gain-db 400", "egoreach-cli", base, {"--gain-db", "400"},
        "option --gain-db of " + n + " " + gain_range + "'400'");
    row(n + " --gain-db -20.5", "egoreach-cli", base, {"--gain-db", "-20.5"},
        gain_range + "'-20.5'");
    row(n + " --gain-db 1e308", "egoreach-cli", base, {"--gain-db", "1e308"},
        gain_range + "'1e308'");
    row(n + " exponential --strength 11", "egoreach-cli", base,
        {"--function", "exponential", "--strength", "11", "--action-range", "0.3"},
        "option --strength of " + n +
            " must be within -10 to 10 for the exponential function, got '11'");
    row(n + " cosine --strength -1.5", "egoreach-cli", base,
        {"--function", "cosine", "--strength", "-1.5", "--action-range", "0.3"},
        "must be within -1 to 1 m for the cosine function, got '-1.5'");
    row(n + " --action-range 0", "egoreach-cli", base,
        {"--function", "cosine", "--strength", "0.1", "--action-range", "0"},
        "option --action-range of " + n + " must be within 0.01 to 2 m, got '0'");
    row(n + " --action-range 2.5", "egoreach-cli", base,
        {"--function", "exponential", "--strength", "1", "--action-range", "2.5"},
        "must be within 0.01 to 2 m, got '2.5'");
    row(n + " --proximity-exponent 0", "egoreach-cli", base,
        {"--gain-db", "1", "--proximity-exponent", "0"},
        "option --proximity-exponent of " + n + " must be within 0.25 to 8, got '0'");
    row(n + " --proximity-exponent 40", "egoreach-cli", base,
        {"--gain-db", "1", "--proximity-exponent", "40"}, "must be within 0.25 to 8, got '40'");
    row(n + " --proximity-exponent nan", "egoreach-cli", base,
        {"--gain-db", "1", "--proximity-exponent", "nan"}, "expects a number, got 'nan'");
  }
  const std::string reach = path("absent.csv");
  row("metrics --onset-threshold 0.6", "egoreach-cli", {"metrics", "--in", reach},
      {"--onset-threshold", "0.6"},
      "option --onset-threshold of metrics must be within 0 to 0.5 of peak speed, got '0.6'");
  row("metrics --max-gap 5", "egoreach-cli", {"metrics", "--in", reach}, {"--max-gap", "5"},
      "option --max-gap of metrics must be within 0.001 to 1 s, got '5'");
  row("simulate-session --trials 1001", "egoreach-cli",
      {"simulate-session", "--db", database_, "--patient", patient_, "--game", "reaching"},
      {"--trials", "1001"},
      "option --trials of simulate-session must be an integer from 1 to 1000, got '1001'");
  row("egoreach-play --trials 0", "egoreach-play",
      {"--game", "reaching", "--db", database_, "--patient", patient_, "--headless"},
      {"--trials", "0"}, "option --trials of egoreach-play must be an integer from 1 to 1000");
  row("calibration-study --runs 100000", "egoreach-cli", {"calibration-study"},
      {"--runs", "100000"},
      "option --runs of calibration-study must be an integer from 1 to 10000, got '100000'");
}

void TestCliInputs::options_outside_the_product_range_are_refused() {
  QFETCH(QString, program);
  QFETCH(QStringList, args);
  QFETCH(QString, expected);
  const ChildRun run = run_child(program.toStdString(), std_args(args));
  QCOMPARE(run.signal, 0);
  QVERIFY2(run.exit_code == 1 || run.exit_code == 2, run.err.c_str());
  QVERIFY2(run.err.find(expected.toStdString()) != std::string::npos, run.err.c_str());
  QVERIFY(!QFile::exists(QString::fromStdString(path("never.bvh"))));
}

// The range's own edges, on inputs at their bounds: the command either writes a file that
// reads back (so every value is finite and within bounds) or refuses, naming the frame,
// with nothing written.
void TestCliInputs::extreme_valid_input_never_writes_non_finite_values_data() {
  QTest::addColumn<QStringList>("args");
  const std::string far = write("far.bvh", humanoid_bvh(20, 1.7f, 990.0));
  const std::string spun = write("spun.bvh", humanoid_bvh(20, 1.7f, 0.0, 9e5));
  const std::string out = path("extreme.bvh");
  auto row = [&](const std::string& name, const std::vector<std::string>& args) {
    QTest::newRow(name.c_str()) << qt(args);
  };
  for (const std::string& in : {humanoid_, far, spun}) {
    const std::string tag = QFileInfo(QString::fromStdString(in)).baseName().toStdString();
    for (const char* gain : {"20", "-20"}) {
      row(tag + " distort " + gain + " dB", {"distort", "--in", in, "--out", out, "--gain-db", gain,
                                             "--effectors", "all", "--proximity-exponent", "8"});
      row(tag + " retarget " + gain + " dB",
          {"retarget", "--in", in, "--target", target_, "--out", out, "--gain-db", gain});
    }
    for (const char* strength : {"10", "-10"}) {
      row(tag + " exponential " + strength,
          {"distort", "--in", in, "--out", out, "--function", "exponential", "--strength", strength,
           "--action-range", "0.01", "--proximity-exponent", "0.25"});
    }
    row(tag + " cosine", {"distort", "--in", in, "--out", out, "--function", "cosine", "--strength",
                          "1", "--action-range", "2"});
  }
}

void TestCliInputs::extreme_valid_input_never_writes_non_finite_values() {
  QFETCH(QStringList, args);
  const QString out = QString::fromStdString(path("extreme.bvh"));
  QFile::remove(out);
  const ChildRun run = run_child("egoreach-cli", std_args(args));
  QCOMPARE(run.signal, 0);
  if (run.exit_code == 0) {
    auto written = read_bvh_file(out.toStdString());
    QVERIFY2(written.ok(), written.ok() ? "" : written.error().c_str());
    QVERIFY(check_bvh_motion(written.value()).ok());
    QVERIFY(written.value().frame_count == 20 || written.value().frame_count == 30);
  } else {
    QVERIFY2(run.err.find("nothing was written") != std::string::npos &&
                 run.err.find("frame ") != std::string::npos,
             run.err.c_str());
    QVERIFY(!QFile::exists(out));
  }
}

QTEST_GUILESS_MAIN(TestCliInputs)
#include "test_cli_inputs.moc"
