// The thesis calibration run: 16 interleaved staircases, never the same one twice in a row
// while another runs, familiarisation first and kept out of every estimate, replayable; a
// patient whose answers never cross gets censored estimates.
#include <QtTest>

#include <cmath>
#include <set>
#include <tuple>
#include <vector>

#include "egoreach/core/calibration/calibration_run.h"
#include "egoreach/core/calibration/simulated_observer.h"

using namespace egoreach::calibration;

class TestCalibrationRun : public QObject {
  Q_OBJECT
 private slots:
  void has_every_condition_once();
  void no_immediate_repeat_while_another_runs();
  void familiarisation_comes_first_and_is_excluded();
  void same_seed_replays_the_run();
  void signs_are_estimated_separately();
  void bad_configuration_is_refused();
  void answers_that_never_cross_are_censored();
};

namespace {

// Plays a run with a simulated patient of thresholds 3 dB (amplify) and 1.5 dB (hinder);
// familiarisation answers follow the thesis instructions unless `flip_familiarisation`.
CalibrationRun play(std::uint64_t seed, bool flip_familiarisation = false) {
  CalibrationRunConfig config;
  config.seed = seed;
  CalibrationRun run = CalibrationRun::create(config).value();
  SimulatedObserver amplify({3.0, 1.0, 0.02, 0.02}, 0.0, seed + 100);
  SimulatedObserver hinder({1.5, 1.0, 0.02, 0.02}, 0.0, seed + 200);
  while (!run.finished()) {
    const CalibrationTrial& t = run.current();
    if (t.familiarisation) {
      // Thesis: always "yes" in the first (0 dB), always "no" in the second (large gain).
      const bool large = t.staircase == kFamiliarisationLargeGain;
      run.record(large != flip_familiarisation ? Answer::no : Answer::yes);
    } else {
      run.record((t.sign == DistortionSign::amplify ? amplify : hinder).respond(t.level_db));
    }
  }
  return run;
}

}  // namespace

void TestCalibrationRun::has_every_condition_once() {
  const CalibrationRun run = CalibrationRun::create(CalibrationRunConfig{}).value();
  // 2 signs x 2 start values x 4 target sequences.
  QCOMPARE(run.conditions().size(), std::size_t{16});
  std::set<std::tuple<int, double, int>> distinct;
  for (const StaircaseCondition& c : run.conditions()) {
    distinct.insert({static_cast<int>(c.sign), c.start_db, static_cast<int>(c.sequence)});
    QVERIFY(c.start_db == 0.0 || c.start_db == 9.0);
  }
  QCOMPARE(distinct.size(), std::size_t{16});
}

void TestCalibrationRun::no_immediate_repeat_while_another_runs() {
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const CalibrationRun run = play(seed);
    const auto& trials = run.trials();
    // Index of each staircase's last trial: it has finished after that trial.
    std::vector<std::size_t> last(run.conditions().size(), 0);
    std::vector<std::size_t> count(run.conditions().size(), 0);
    for (std::size_t i = 0; i < trials.size(); ++i) {
      if (trials[i].familiarisation)
        continue;
      last[static_cast<std::size_t>(trials[i].staircase)] = i;
      ++count[static_cast<std::size_t>(trials[i].staircase)];
    }
    for (std::size_t s = 0; s < count.size(); ++s) {
      QCOMPARE(count[s], run.staircase(s).trials().size());
      QVERIFY(run.staircase(s).finished());
    }
    for (std::size_t i = 1; i < trials.size(); ++i) {
      if (trials[i].familiarisation || trials[i].staircase != trials[i - 1].staircase)
        continue;
      // A repeat is allowed only if every other staircase had already ended.
      for (std::size_t s = 0; s < last.size(); ++s) {
        if (static_cast<int>(s) == trials[i].staircase)
          continue;
        QVERIFY2(last[s] < i, qPrintable(QString("seed %1 trial %2: staircase %3 repeated while "
                                                 "staircase %4 still ran")
                                             .arg(seed)
                                             .arg(i)
                                             .arg(trials[i].staircase)
                                             .arg(s)));
      }
    }
  }
}

void TestCalibrationRun::familiarisation_comes_first_and_is_excluded() {
  const CalibrationRun run = play(7);
  const auto& trials = run.trials();
  // Defaults: 3 trials at 0 dB, then 3 at +9 dB, before any staircase trial.
  for (std::size_t i = 0; i < 6; ++i) {
    QVERIFY(trials[i].familiarisation);
    QVERIFY(trials[i].answer.has_value());
    QCOMPARE(trials[i].gain_db, i < 3 ? 0.0 : 9.0);
    QCOMPARE(trials[i].staircase, i < 3 ? kFamiliarisationNoGain : kFamiliarisationLargeGain);
  }
  for (std::size_t i = 6; i < trials.size(); ++i)
    QVERIFY(!trials[i].familiarisation);

  // The answers of a sign exclude the familiarisation trials.
  std::size_t amplify_trials = 0;
  for (const auto& t : trials) {
    if (!t.familiarisation && t.sign == DistortionSign::amplify)
      ++amplify_trials;
  }
  QCOMPARE(run.answers(DistortionSign::amplify).size(), amplify_trials);

  // Opposite familiarisation answers, same seed: every estimate is unchanged.
  const CalibrationRun flipped = play(7, true);
  QVERIFY(flipped.trials()[0].answer != run.trials()[0].answer);
  for (const DistortionSign sign : {DistortionSign::amplify, DistortionSign::hinder}) {
    QCOMPARE(flipped.reversal_estimate(sign, 4).value().jnd_db,
             run.reversal_estimate(sign, 4).value().jnd_db);
    QCOMPARE(flipped.fit(sign, FitOptions{}).value().function.threshold_db,
             run.fit(sign, FitOptions{}).value().function.threshold_db);
  }
}

void TestCalibrationRun::same_seed_replays_the_run() {
  const CalibrationRun a = play(11);
  const CalibrationRun b = play(11);
  const CalibrationRun c = play(12);
  QCOMPARE(a.trials().size(), b.trials().size());
  for (std::size_t i = 0; i < a.trials().size(); ++i) {
    QCOMPARE(a.trials()[i].staircase, b.trials()[i].staircase);
    QCOMPARE(a.trials()[i].level_db, b.trials()[i].level_db);
    QVERIFY(a.trials()[i].answer == b.trials()[i].answer);
  }
  // Another seed orders the staircases differently.
  bool differs = a.trials().size() != c.trials().size();
  for (std::size_t i = 0; !differs && i < a.trials().size(); ++i) {
    differs = a.trials()[i].staircase != c.trials()[i].staircase;
  }
  QVERIFY(differs);

  // The order alone (no answers from an observer) replays too.
  CalibrationRunConfig config;
  config.seed = 99;
  CalibrationRun x = CalibrationRun::create(config).value();
  CalibrationRun y = CalibrationRun::create(config).value();
  for (int i = 0; i < 50; ++i) {
    QCOMPARE(x.current().staircase, y.current().staircase);
    x.record(i % 3 == 0 ? Answer::no : Answer::yes);
    y.record(i % 3 == 0 ? Answer::no : Answer::yes);
  }
}

void TestCalibrationRun::signs_are_estimated_separately() {
  // The simulated patient notices hindrance at 1.5 dB and amplification at 3 dB: averaged
  // over 20 seeded runs the two JNDs must come out in that order and near those values
  // (each run's reversal mean has a spread of a few tenths of a dB; 0.6 dB is generous).
  double amplify = 0.0;
  double hinder = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const CalibrationRun run = play(seed);
    amplify += run.fit(DistortionSign::amplify, FitOptions{}).value().function.threshold_db / 20;
    hinder += run.fit(DistortionSign::hinder, FitOptions{}).value().function.threshold_db / 20;
    for (const auto& t : run.trials()) {
      QCOMPARE(t.gain_db, sign_factor(t.sign) * t.level_db);
    }
  }
  QVERIFY2(std::abs(amplify - 3.0) < 0.6, qPrintable(QString::number(amplify)));
  QVERIFY2(std::abs(hinder - 1.5) < 0.6, qPrintable(QString::number(hinder)));
}

void TestCalibrationRun::bad_configuration_is_refused() {
  CalibrationRunConfig config;
  config.signs.clear();
  QVERIFY(!CalibrationRun::create(config).ok());
  config = {};
  config.sequences.clear();
  QVERIFY(!CalibrationRun::create(config).ok());
  config = {};
  config.start_levels_db = {0.0, -1.0};  // below the 0 dB floor
  QVERIFY(!CalibrationRun::create(config).ok());
  config = {};
  config.familiarisation_trials = -1;
  QVERIFY(!CalibrationRun::create(config).ok());
}

void TestCalibrationRun::answers_that_never_cross_are_censored() {
  // Amplification never noticed ("yes" whatever the level, up to the 6 dB of the game's
  // default safety limit), hindrance always noticed ("no" even at 0 dB).
  CalibrationRunConfig config;
  config.familiarisation_trials = 0;
  config.start_levels_db = {0.0, 6.0};
  config.staircase.max_db = 6.0;
  CalibrationRun run = CalibrationRun::create(config).value();
  int trials = 0;
  while (!run.finished() && trials < 10000) {
    run.record(run.current().sign == DistortionSign::amplify ? Answer::yes : Answer::no);
    ++trials;
  }
  QVERIFY(run.finished());
  // Each amplification staircase rises to 6 dB and stops after 5 "yes" there (the one from
  // 0 dB after 13 + 4 trials, the one from 6 dB after 5); each hindrance staircase comes
  // down to 0 dB and stops after 5 "no" there.
  for (std::size_t i = 0; i < run.conditions().size(); ++i) {
    const bool amplify = run.conditions()[i].sign == DistortionSign::amplify;
    QCOMPARE(run.staircase(i).end(), amplify ? StaircaseEnd::at_maximum : StaircaseEnd::at_minimum);
  }
  const JndEstimate up = run.reversal_estimate(DistortionSign::amplify, 4).value();
  QCOMPARE(up.censoring, Censoring::above);
  QCOMPARE(up.jnd_db, 6.0);
  QVERIFY(std::isnan(up.se_db));
  const JndEstimate down = run.reversal_estimate(DistortionSign::hinder, 4).value();
  QCOMPARE(down.censoring, Censoring::below);
  QCOMPARE(down.jnd_db, 0.0);
  const PsychometricFit fit_up = run.fit(DistortionSign::amplify, FitOptions{}).value();
  QCOMPARE(fit_up.censoring, Censoring::above);
  // Forty "yes" at 6 dB: the JND is above a bound just over 6 dB (6.18 dB).
  QVERIFY2(fit_up.function.threshold_db > 6.0 && fit_up.function.threshold_db < 7.0,
           qPrintable(QString::number(fit_up.function.threshold_db)));
  const PsychometricFit fit_down = run.fit(DistortionSign::hinder, FitOptions{}).value();
  QCOMPARE(fit_down.censoring, Censoring::below);
  // Forty "no" at 0 dB, where nothing was distorted: the JND is below a bound under 0 dB
  // (-0.18 dB), i.e. this patient reports a distortion whatever is shown.
  QVERIFY2(fit_down.function.threshold_db < 0.0 && fit_down.function.threshold_db > -1.0,
           qPrintable(QString::number(fit_down.function.threshold_db)));

  // Only some staircases censored: the sign's thesis estimate is a mean, not a bound.
  CalibrationRun mixed = CalibrationRun::create(config).value();
  SimulatedObserver patient({2.0, 0.5, 0.02, 0.02}, 0.0, 8);
  while (!mixed.finished()) {
    const CalibrationTrial& t = mixed.current();
    const bool from_zero =
        mixed.conditions()[static_cast<std::size_t>(t.staircase)].start_db == 0.0;
    // The staircases from 0 dB see a real patient; those from 6 dB a patient who always
    // notices: censored below.
    mixed.record(from_zero ? patient.respond(t.level_db) : Answer::no);
  }
  QCOMPARE(mixed.reversal_estimate(DistortionSign::amplify, 4).value().censoring, Censoring::none);
}

QTEST_APPLESS_MAIN(TestCalibrationRun)
#include "test_calibration_run.moc"
