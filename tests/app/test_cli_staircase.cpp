// egoreach-cli staircase and calibration-study end to end: the built executable is started
// and a simulated observer answers through its pipes, line by line (SPEC section 8). Every
// run ends, saying why on standard error, and answers that never cross give a censored
// jnd line.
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
  void same_answer_always_ends_censored();
  void psi_with_the_same_answer_is_censored();
  void bad_answer_is_an_error();
  void closed_input_is_an_error();
  void endless_answer_line_is_an_error();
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

// Parses "jnd <dB> se <dB> trials <n>" and, when `censored` is given, an optional
// " censored below|above" (left empty without it); without `censored` the suffix is refused.
bool parse_final(const QString& line, double& jnd, double& se, int& trials,
                 QString* censored = nullptr) {
  const QStringList w = line.split(' ');
  const bool suffix = w.size() == 8 && w[6] == "censored" && (w[7] == "below" || w[7] == "above");
  if (!(w.size() == 6 || (suffix && censored)) || w[0] != "jnd" || w[2] != "se" || w[4] != "trials")
    return false;
  if (censored)
    *censored = suffix ? w[7] : QString();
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

void TestCliStaircase::same_answer_always_ends_censored() {
  // The thesis staircase from 9 dB with a patient who always gives the same answer: every
  // run ends, says why on standard error, and reports the bound the answers support.
  // Always "yes", --stop any: 20 trials up to 18.5 dB, censored above 18.5. --stop all:
  // the 7 reversals never come; 20 dB (the default maximum) at trial 23, then 5 "yes"
  // there end it at trial 27: censored above 20. Always "no": down to 0 dB at trial 19;
  // --stop any ends at 20, --stop all after 5 "no" at 0 dB, trial 23: censored below 0.
  struct Case {
    QString answer, stop;
    int trials;
    double jnd;
    QString censored, why;
  };
  const QList<Case> cases{
      {"yes", "any", 20, 18.5, "above", "stop rule met"},
      {"yes", "all", 27, 20.0, "above", "5 answers in a row asked for more than the maximum 20 dB"},
      {"no", "any", 20, 0.0, "below", "stop rule met"},
      {"no", "all", 23, 0.0, "below", "5 answers in a row asked for less than the minimum 0 dB"},
  };
  for (const Case& c : cases) {
    for (const QString estimate : {"reversals", "fit"}) {
      const QString where = "always " + c.answer + ", --stop " + c.stop + ", " + estimate;
      const Session s =
          play({"--stop", c.stop, "--estimate", estimate}, [&](double) { return c.answer; });
      QVERIFY2(s.exit_code == 0, qPrintable(where + ": " + s.error_output));
      QVERIFY2(s.levels.size() == c.trials, qPrintable(where));
      for (const double level : s.levels)
        QVERIFY(level >= 0.0 && level <= 20.0);
      double jnd = 0, se = 0;
      int trials = 0;
      QString censored;
      QVERIFY2(parse_final(s.final_line, jnd, se, trials, &censored),
               qPrintable(where + ": " + s.final_line));
      QCOMPARE(trials, c.trials);
      QVERIFY2(censored == c.censored, qPrintable(where + ": " + s.final_line));
      QVERIFY(std::isnan(se));
      if (estimate == "reversals") {
        QCOMPARE(jnd, c.jnd);
      } else {
        // The fit's one-sided 95 % bound lies near the levels where the answers stopped.
        QVERIFY2(std::abs(jnd - c.jnd) < 1.0, qPrintable(where + ": " + s.final_line));
      }
      QVERIFY2(s.error_output.contains("egoreach-cli staircase: ended: " + c.why),
               qPrintable(where + ": " + s.error_output));
      QVERIFY2(s.error_output.contains("the answers do not locate the JND: it lies " + c.censored),
               qPrintable(where + ": " + s.error_output));
    }
  }
  // A run that reverses but cannot meet a stop rule of 500 reversals: the hard cap of 200
  // trials (or --max-trials) ends it, and says so.
  int n = 0;
  const Session capped = play({"--stop-reversals", "500", "--stop", "all", "--max-trials", "60"},
                              [&](double) { return n++ % 2 == 0 ? "yes" : "no"; });
  QCOMPARE(capped.exit_code, 0);
  QCOMPARE(capped.levels.size(), 60);
  QVERIFY2(capped.error_output.contains("the cap of 60 trials was reached before the stop rule"),
           qPrintable(capped.error_output));
  double jnd = 0, se = 0;
  int trials = 0;
  QVERIFY2(parse_final(capped.final_line, jnd, se, trials), qPrintable(capped.final_line));
  // The thesis default still ends quietly on its rule, located.
  const Session thesis = play({}, [](double level) { return level > 2.0 ? "no" : "yes"; });
  QVERIFY2(parse_final(thesis.final_line, jnd, se, trials), qPrintable(thesis.final_line));
  QVERIFY(thesis.error_output.contains("ended: stop rule met (6 reversals and 20 trials"));
  QVERIFY(!thesis.error_output.contains("censored"));
}

void TestCliStaircase::psi_with_the_same_answer_is_censored() {
  for (const QString answer : {"yes", "no"}) {
    const Session s = play({"--method", "psi"}, [&](double) { return answer; });
    QCOMPARE(s.exit_code, 0);
    QCOMPARE(s.levels.size(), 40);
    double jnd = 0, se = 0;
    int trials = 0;
    QString censored;
    QVERIFY2(parse_final(s.final_line, jnd, se, trials, &censored), qPrintable(s.final_line));
    QCOMPARE(censored, answer == "yes" ? QString("above") : QString("below"));
    QVERIFY(jnd >= 0.0 && jnd <= 10.0);
    QVERIFY(std::isnan(se));
    QVERIFY2(s.error_output.contains("ended: 40 trials (--stop-trials)"),
             qPrintable(s.error_output));
  }
}

void TestCliStaircase::bad_answer_is_an_error() {
  const auto [code, err] = run_with_input({"staircase"}, "yes\nno\nmaybe\n");
  QVERIFY(code != 0);
  QVERIFY2(err.contains("trial 3") && err.contains("maybe"), qPrintable(err));
}

void TestCliStaircase::endless_answer_line_is_an_error() {
  // /dev/zero as standard input: no line end, ever. The run refuses the answer once it is
  // longer than a word could be, quoting a short, escaped excerpt.
  QProcess process;
  process.setStandardInputFile("/dev/zero");
  process.start(cli_path(), {"staircase"});
  QVERIFY(process.waitForFinished(20000));
  QVERIFY(process.exitCode() != 0);
  const QString err = QString::fromUtf8(process.readAllStandardError());
  QVERIFY2(err.contains("trial 1") && err.contains("longer than 256 bytes"), qPrintable(err));
  QVERIFY2(err.size() < 300, qPrintable(err));
  QVERIFY(err.contains("\\x00"));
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
      {"staircase", "--max", "inf"},
      {"staircase", "--max-trials", "0"},
      {"staircase", "--stop-trials", "300"},  // above the cap of 200 trials
      {"staircase", "--stop-at-bound", "-1"},
      {"staircase", "--method", "psi", "--max-trials", "10"},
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
  QCOMPARE(lines[1].simplified(),
           QString("method staircases trials rmse_db bias_db censored failures"));
  for (int i = 2; i < lines.size(); ++i) {
    const QStringList cells = lines[i].simplified().split(' ');
    QCOMPARE(cells.size(), 7);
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
