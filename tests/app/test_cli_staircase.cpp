// egoreach-cli staircase and calibration-study end to end: the built executable is started
// and a simulated observer answers through its pipes, line by line (SPEC section 8).
#include <QProcess>
#include <QtTest>

#include <cmath>
#include <functional>

class TestCliStaircase : public QObject {
  Q_OBJECT
 private slots:
  void thesis_default_with_a_step_observer();
  void updown_three_down_one_up_stop_all();
  void fit_estimate_reports_the_half_point();
  void psi_with_a_simulated_observer();
  void psi_stops_on_interval_width();
  void bad_answer_is_an_error();
  void closed_input_is_an_error();
  void contradictory_options_are_errors();
  void calibration_study_prints_its_table();
};

namespace {

QString cli_path() {
  return QStringLiteral(EGOREACH_BIN_DIR "/egoreach-cli");
}

struct Session {
  QList<double> levels;  // level of each trial line, in order
  QString final_line;    // the "jnd ..." line
  int exit_code = -1;
  QString error_output;
};

// Plays the protocol: waits for each line (so it only works if the tool flushes), checks its
// form, and answers with `observer(level)`.
Session play(const QStringList& args, const std::function<QString(double)>& observer,
             int max_trials = 400) {
  Session session;
  QProcess process;
  process.start(cli_path(), QStringList{"staircase"} + args);
  if (!process.waitForStarted(10000)) {
    session.error_output = "could not start " + cli_path();
    return session;
  }
  int expected_trial = 1;
  while (true) {
    while (!process.canReadLine()) {
      if (!process.waitForReadyRead(10000))
        break;
    }
    if (!process.canReadLine())
      break;
    const QString line = QString::fromUtf8(process.readLine()).trimmed();
    const QStringList words = line.split(' ');
    if (words.size() == 4 && words[0] == "trial" && words[2] == "level") {
      if (words[1].toInt() != expected_trial || session.levels.size() >= max_trials)
        break;
      ++expected_trial;
      bool ok = false;
      const double level = words[3].toDouble(&ok);
      if (!ok)
        break;
      session.levels.append(level);
      process.write((observer(level) + "\n").toUtf8());
      continue;
    }
    session.final_line = line;
    break;
  }
  process.closeWriteChannel();
  process.waitForFinished(10000);
  session.exit_code = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -2;
  session.error_output = QString::fromUtf8(process.readAllStandardError());
  return session;
}

// Parses "jnd <dB> se <dB> trials <n>".
bool parse_final(const QString& line, double& jnd, double& se, int& trials) {
  const QStringList w = line.split(' ');
  if (w.size() != 6 || w[0] != "jnd" || w[2] != "se" || w[4] != "trials")
    return false;
  bool a = false, b = false, c = false;
  jnd = w[1].toDouble(&a);
  se = w[3] == "nan" ? std::nan("") : w[3].toDouble(&b);
  b = b || w[3] == "nan" || w[3] == "inf";
  trials = w[5].toInt(&c);
  return a && b && c;
}

// Runs the tool with a fixed stdin and returns (exit code, stderr).
std::pair<int, QString> run_with_input(const QStringList& args, const QByteArray& input) {
  QProcess process;
  process.start(cli_path(), args);
  process.waitForStarted(10000);
  process.write(input);
  process.closeWriteChannel();
  process.waitForFinished(20000);
  return {process.exitCode(), QString::fromUtf8(process.readAllStandardError())};
}

}  // namespace

void TestCliStaircase::thesis_default_with_a_step_observer() {
  // Observer: "no" exactly when the level is above 2 dB. Thesis defaults, start 9 dB:
  // trials 1-14 present 9.0, 8.5, ..., 2.5 (all "no", no reversal); trial 15 at 2.0 "yes":
  // reversal 1 at 2.0, step 0.25 -> 2.25; then 2.25 no (rev 2), 2.0 yes (rev 3), 2.25 no
  // (rev 4), 2.0 yes (rev 5), 2.25 no (rev 6) at trial 20: the 20-trial limit ends it.
  // Last 4 reversals 2.0, 2.25, 2.0, 2.25: jnd 2.125, se = 0.144338 / 2 = 0.0721688.
  const Session s = play({}, [](double level) { return level > 2.0 ? "no" : "yes"; });
  QCOMPARE(s.exit_code, 0);
  QCOMPARE(s.levels.size(), 20);
  for (int i = 0; i < 14; ++i)
    QCOMPARE(s.levels[i], 9.0 - 0.5 * i);
  const QList<double> tail{2.0, 2.25, 2.0, 2.25, 2.0, 2.25};
  QCOMPARE(s.levels.mid(14), tail);
  double jnd = 0, se = 0;
  int trials = 0;
  QVERIFY2(parse_final(s.final_line, jnd, se, trials), qPrintable(s.final_line));
  QCOMPARE(jnd, 2.125);
  QVERIFY(std::abs(se - 0.0721688) < 1e-6);
  QCOMPARE(trials, 20);
}

void TestCliStaircase::updown_three_down_one_up_stop_all() {
  // The worked example of test_staircase: start 5, steps 1, 0.5, 0.25, 3-down/1-up (a "no"
  // counts towards a step down), stop on 4 reversals AND 10 trials. Answers scripted by
  // trial number; expected levels and the end after 12 trials as derived there. JND with
  // --jnd-last-k 3: (3.5 + 3.25 + 3.75) / 3 = 3.5.
  const QStringList answers{"no",  "no", "yes", "no", "no", "no",
                            "yes", "no", "yes", "no", "no", "no"};
  int n = 0;
  const Session s =
      play({"--method", "updown", "--start",          "5", "--steps",       "1,0.5,0.25",
            "--n-up",   "1",      "--n-down",         "3", "--min",         "0",
            "--max",    "10",     "--stop-reversals", "4", "--stop-trials", "10",
            "--stop",   "all",    "--jnd-last-k",     "3"},
           [&](double) { return n < answers.size() ? answers[n++] : "yes"; });
  QCOMPARE(s.exit_code, 0);
  const QList<double> levels{5, 4, 3, 3.5, 3.5, 3.5, 3.25, 3.5, 3.5, 3.75, 3.75, 3.75};
  QCOMPARE(s.levels, levels);
  double jnd = 0, se = 0;
  int trials = 0;
  QVERIFY2(parse_final(s.final_line, jnd, se, trials), qPrintable(s.final_line));
  QCOMPARE(jnd, 3.5);
  QCOMPARE(trials, 12);
}

void TestCliStaircase::fit_estimate_reports_the_half_point() {
  // A seeded probabilistic observer at 3 dB (spread 0.7 dB): P(no) = Phi((x - 3) / 0.7).
  // 60 trials of a 1-up/1-down staircase from 0 dB; the fit's threshold should land within
  // 3 of its own standard errors of 3 dB and the se must be finite and positive.
  quint64 state = 12345;
  auto uniform = [&]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  const Session s =
      play({"--start", "0", "--stop-reversals", "0", "--stop-trials", "60", "--estimate", "fit"},
           [&](double level) {
             const double p = 0.5 * std::erfc(-(level - 3.0) / 0.7 / std::sqrt(2.0));
             return uniform() < p ? "no" : "yes";
           });
  QCOMPARE(s.exit_code, 0);
  double jnd = 0, se = 0;
  int trials = 0;
  QVERIFY2(parse_final(s.final_line, jnd, se, trials), qPrintable(s.final_line));
  QCOMPARE(trials, 60);
  QVERIFY(se > 0.0 && std::isfinite(se));
  QVERIFY2(std::abs(jnd - 3.0) < 3.0 * se, qPrintable(s.final_line));
}

void TestCliStaircase::psi_with_a_simulated_observer() {
  // A step observer at 4 dB: psi's levels stay in [1, 8], it ends at 25 trials and its
  // posterior mean lands between the highest "yes" level and the lowest "no" level seen.
  const Session s = play({"--method", "psi", "--min", "1", "--max", "8", "--stop-trials", "25"},
                         [](double level) { return level > 4.0 ? "no" : "yes"; });
  QCOMPARE(s.exit_code, 0);
  QCOMPARE(s.levels.size(), 25);
  double highest_yes = 1.0, lowest_no = 8.0;
  for (const double level : s.levels) {
    QVERIFY(level >= 1.0 && level <= 8.0);
    if (level > 4.0)
      lowest_no = std::min(lowest_no, level);
    if (level <= 4.0)
      highest_yes = std::max(highest_yes, level);
  }
  double jnd = 0, se = 0;
  int trials = 0;
  QVERIFY2(parse_final(s.final_line, jnd, se, trials), qPrintable(s.final_line));
  QCOMPARE(trials, 25);
  QVERIFY2(jnd > highest_yes - 0.3 && jnd < lowest_no + 0.3, qPrintable(s.final_line));
  QVERIFY(se > 0.0 && se < 1.0);
}

void TestCliStaircase::psi_stops_on_interval_width() {
  const Session s = play({"--method", "psi", "--stop-trials", "300", "--stop-ci-width", "1.5"},
                         [](double level) { return level > 3.0 ? "no" : "yes"; });
  QCOMPARE(s.exit_code, 0);
  QVERIFY(s.levels.size() < 300);
  double jnd = 0, se = 0;
  int trials = 0;
  QVERIFY2(parse_final(s.final_line, jnd, se, trials), qPrintable(s.final_line));
  QCOMPARE(trials, s.levels.size());
}

void TestCliStaircase::bad_answer_is_an_error() {
  const auto [code, err] = run_with_input({"staircase"}, "yes\nno\nmaybe\n");
  QVERIFY(code != 0);
  QVERIFY2(err.contains("trial 3") && err.contains("maybe"), qPrintable(err));
}

void TestCliStaircase::closed_input_is_an_error() {
  const auto [code, err] = run_with_input({"staircase"}, "no\nno\n");
  QVERIFY(code != 0);
  QVERIFY2(err.contains("closed") && err.contains("trial 3"), qPrintable(err));
  const auto [psi_code, psi_err] = run_with_input({"staircase", "--method", "psi"}, "");
  QVERIFY(psi_code != 0);
  QVERIFY2(psi_err.contains("closed"), qPrintable(psi_err));
}

void TestCliStaircase::contradictory_options_are_errors() {
  const QList<QStringList> bad{
      {"staircase", "--method", "psi", "--steps", "0.5"},
      {"staircase", "--method", "psi", "--estimate", "fit"},
      {"staircase", "--method", "updown", "--stop-ci-width", "1"},
      {"staircase", "--method", "quest"},
      {"staircase", "--min", "5", "--max", "1"},
      {"staircase", "--start", "12", "--max", "10"},
      {"staircase", "--stop-reversals", "0", "--stop-trials", "0"},
      {"staircase", "--estimate", "median"},
      {"staircase", "--estimate", "fit", "--jnd-last-k", "3"},
      {"staircase", "--stop", "some"},
      {"staircase", "--steps", "0.5,,0.25"},
      {"staircase", "--n-down", "0"},
      {"staircase", "--gain", "3"},
      {"staircase", "--method", "psi", "--min", "4", "--max", "4"},
  };
  for (const QStringList& args : bad) {
    const auto [code, err] = run_with_input(args, "yes\nyes\n");
    QVERIFY2(code != 0, qPrintable(args.join(' ')));
    QVERIFY2(err.startsWith("egoreach-cli staircase: "), qPrintable(args.join(' ') + ": " + err));
  }
}

void TestCliStaircase::calibration_study_prints_its_table() {
  QProcess process;
  process.start(cli_path(), {"calibration-study", "--runs", "4", "--seed", "3"});
  QVERIFY(process.waitForFinished(60000));
  QCOMPARE(process.exitCode(), 0);
  const QStringList lines =
      QString::fromUtf8(process.readAllStandardOutput()).split('\n', Qt::SkipEmptyParts);
  // A comment line, a header and 3 x 2 staircase rows + 6 psi rows by default.
  QCOMPARE(lines.size(), 2 + 6 + 6);
  QVERIFY(lines[0].startsWith("# "));
  QCOMPARE(lines[1].simplified(), QString("method staircases trials rmse_db bias_db failures"));
  for (int i = 2; i < lines.size(); ++i) {
    const QStringList cells = lines[i].simplified().split(' ');
    QCOMPARE(cells.size(), 6);
    QVERIFY(cells[0] == "staircase-reversals" || cells[0] == "staircase-fit" || cells[0] == "psi");
    bool ok = false;
    QVERIFY(cells[2].toDouble(&ok) > 0.0 && ok);
    QVERIFY(cells[3].toDouble(&ok) >= 0.0 && ok);
  }
  const auto [code, err] = run_with_input({"calibration-study", "--runs", "0"}, "");
  QVERIFY(code != 0);
  QVERIFY(!err.isEmpty());
}

QTEST_GUILESS_MAIN(TestCliStaircase)
#include "test_cli_staircase.moc"
