// The psychometric model, the simulated observer and the three JND estimators (reversal
// mean, maximum-likelihood fit, psi-marginal), checked on hand-derived values and on
// hundreds of seeded simulated runs with known thresholds; answers that do not locate the
// threshold give a censored estimate (a bound, checked against a brute-force profile
// likelihood), so that every simulated patient gets a JND.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <vector>

#include "egoreach/core/calibration/calibration_run.h"
#include "egoreach/core/calibration/efficiency_study.h"
#include "egoreach/core/calibration/psi_method.h"
#include "egoreach/core/calibration/psychometric.h"
#include "egoreach/core/calibration/psychometric_fit.h"
#include "egoreach/core/calibration/simulated_observer.h"
#include "egoreach/core/calibration/staircase.h"

using namespace egoreach::calibration;

class TestEstimators : public QObject {
  Q_OBJECT
 private slots:
  void normal_cdf_reference_values();
  void threshold_is_the_half_point_for_any_guess_and_lapse();
  void bad_psychometric_functions_are_refused();
  void observer_answers_at_its_reported_threshold();
  void fit_recovers_threshold_and_its_standard_error();
  void fit_reports_half_point_not_inflection();
  void fit_refuses_bad_input();
  void fit_censors_answers_that_do_not_locate_the_threshold();
  void every_simulated_patient_gets_a_jnd_from_the_fit();
  void thesis_reversal_mean_recovers_threshold();
  void psi_recovers_threshold_with_calibrated_interval();
  void psi_stops_on_credible_interval_width();
  void psi_is_deterministic_and_stays_in_range();
  void psi_refuses_bad_configuration();
  void psi_censors_at_the_ends_of_its_range();
  void psi_beats_thesis_staircase_in_half_the_trials();
};

namespace {

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v)
    s += x;
  return s / static_cast<double>(v.size());
}

double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v)
    s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}

// Brute force of the one-sided 95 % profile-likelihood bound: the negative log-likelihood
// of the answers minimised over 2000 log-spaced spreads in [0.1, 10] dB, walked from `from`
// towards `to` on a 0.05 dB grid of thresholds; the first grid cell where it exceeds the
// walk's minimum by chi2(1; 0.90) / 2 is searched again on a 0.0005 dB grid.
double brute_force_bound(const std::vector<LevelAnswer>& data, double from, double to) {
  const auto profile = [&](double threshold) {
    double best = INFINITY;
    for (int j = 0; j <= 2000; ++j) {
      const double spread = 0.1 * std::pow(100.0, j / 2000.0);
      const PsychometricFunction f{threshold, spread, 0.02, 0.02};
      double nll = 0.0;
      for (const LevelAnswer& a : data) {
        const double p = f.probability_no(a.level_db);
        nll -= std::log(a.answer == Answer::no ? p : 1.0 - p);
      }
      best = std::min(best, nll);
    }
    return best;
  };
  const double direction = to > from ? 1.0 : -1.0;
  const int steps = static_cast<int>(std::abs(to - from) / 0.05);
  std::vector<double> values;
  for (int k = 0; k <= steps; ++k)
    values.push_back(profile(from + direction * 0.05 * k));
  const double limit = *std::min_element(values.begin(), values.end()) + 2.7055434540954142 / 2.0;
  for (int k = 1; k <= steps; ++k) {
    if (values[static_cast<std::size_t>(k)] > limit) {
      const double cell = from + direction * 0.05 * (k - 1);
      for (int i = 1; i <= 100; ++i) {
        if (profile(cell + direction * 0.0005 * i) > limit)
          return cell + direction * 0.0005 * i;
      }
    }
  }
  return to;
}

}  // namespace

void TestEstimators::normal_cdf_reference_values() {
  // Tabulated values of the standard normal distribution.
  QVERIFY(std::abs(normal_cdf(0.0) - 0.5) < 1e-15);
  QVERIFY(std::abs(normal_cdf(1.0) - 0.8413447460685429) < 1e-12);
  QVERIFY(std::abs(normal_cdf(-1.959963984540054) - 0.025) < 1e-12);
  QVERIFY(std::abs(inverse_normal_cdf(0.975) - 1.959963984540054) < 1e-10);
  QVERIFY(std::abs(inverse_normal_cdf(0.1) + 1.2815515655446004) < 1e-10);
  for (const double p : {1e-6, 0.01, 0.3, 0.5, 0.77, 0.999}) {
    QVERIFY(std::abs(normal_cdf(inverse_normal_cdf(p)) - p) < 1e-12 * p);
  }
}

void TestEstimators::threshold_is_the_half_point_for_any_guess_and_lapse() {
  for (const double guess : {0.0, 0.02, 0.1, 0.3}) {
    for (const double lapse : {0.0, 0.05, 0.2}) {
      const PsychometricFunction f{2.5, 0.8, guess, lapse};
      QVERIFY(std::abs(f.probability_no(2.5) - 0.5) < 1e-12);
      // Far below: only false alarms; far above: everything but lapses.
      QVERIFY(std::abs(f.probability_no(-50.0) - guess) < 1e-12);
      QVERIFY(std::abs(f.probability_no(60.0) - (1.0 - lapse)) < 1e-12);
      QVERIFY(f.probability_no(2.4) < 0.5 && f.probability_no(2.6) > 0.5);
    }
  }
  // guess = lapse: the half point is the inflection, z0 = 0; guess 0.1, lapse 0.02:
  // z0 = Phi^-1(0.4 / 0.88) = Phi^-1(0.454545) = -0.114185.
  QVERIFY(std::abs(half_point_offset(0.05, 0.05)) < 1e-12);
  QVERIFY(std::abs(half_point_offset(0.1, 0.02) + 0.114185) < 1e-5);
}

void TestEstimators::bad_psychometric_functions_are_refused() {
  QVERIFY(validate(PsychometricFunction{2.0, 1.0, 0.02, 0.02}).ok());
  QVERIFY(!validate(PsychometricFunction{2.0, 0.0, 0.02, 0.02}).ok());
  QVERIFY(!validate(PsychometricFunction{2.0, 1.0, 0.5, 0.02}).ok());  // P(no) never 0.5
  QVERIFY(!validate(PsychometricFunction{2.0, 1.0, 0.02, -0.1}).ok());
  QVERIFY(!validate(PsychometricFunction{NAN, 1.0, 0.02, 0.02}).ok());
}

void TestEstimators::observer_answers_at_its_reported_threshold() {
  // 20000 answers at the reported threshold: the "no" frequency is 0.5 with a binomial
  // standard deviation of sqrt(0.25 / 20000) = 0.0035; 0.015 is over 4 of them.
  SimulatedObserver biased({2.0, 1.0, 0.02, 0.02}, 1.0, 5);
  QCOMPARE(biased.reported_threshold_db(), 3.0);
  int no = 0;
  for (int i = 0; i < 20000; ++i)
    no += biased.respond(3.0) == Answer::no ? 1 : 0;
  QVERIFY2(std::abs(no / 20000.0 - 0.5) < 0.015, qPrintable(QString::number(no)));
  // At the unbiased threshold it answers "no" less: P(no | 2 dB) = P_f(1 dB) < 0.5.
  QVERIFY(biased.probability_no(2.0) < 0.3);
  // The same seed gives the same answers.
  SimulatedObserver a({2.0, 1.0, 0.02, 0.02}, 0.0, 9);
  SimulatedObserver b({2.0, 1.0, 0.02, 0.02}, 0.0, 9);
  for (int i = 0; i < 100; ++i)
    QVERIFY(a.respond(2.0) == b.respond(2.0));
}

void TestEstimators::fit_recovers_threshold_and_its_standard_error() {
  // 300 runs of the method of constant stimuli: 10 answers at each of 0, 0.5, ..., 6 dB from
  // an observer at 3 dB, spread 1 dB. If the fit is unbiased and its standard error comes
  // from the right Fisher information, then (a) the mean estimate is within 0.1 dB of 3 dB
  // (the ML estimate's finite-sample bias is O(1/n): measured -0.03 dB, a sixth of one run's
  // se; the sampling error of the mean over 300 runs is 0.01 dB), (b) the spread of the estimates
  // matches the mean reported se within 20 % (the sampling error of an SD over 300 runs is ~4 %),
  // (c) about 95 % of the 1.96-se intervals cover the truth (binomial sd 1.3 %).
  const PsychometricFunction truth{3.0, 1.0, 0.02, 0.02};
  std::vector<double> estimates, ses;
  int covered = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    SimulatedObserver observer(truth, 0.0, seed);
    std::vector<LevelAnswer> data;
    for (int level = 0; level <= 12; ++level) {
      for (int k = 0; k < 10; ++k) {
        const double x = 0.5 * level;
        data.push_back({x, observer.respond(x)});
      }
    }
    const PsychometricFit fit = fit_psychometric(data, FitOptions{}).value();
    QVERIFY(!fit.spread_at_bound);
    estimates.push_back(fit.function.threshold_db);
    ses.push_back(fit.threshold_se_db);
    if (std::abs(fit.function.threshold_db - 3.0) < 1.96 * fit.threshold_se_db)
      ++covered;
  }
  const double mean_se = mean(ses);
  std::vector<double> deviations;
  for (const double e : estimates)
    deviations.push_back(e - mean(estimates));
  const double sd = rms(deviations);
  qInfo("mean %f sd %f mean se %f covered %d / 300", mean(estimates), sd, mean_se, covered);
  QVERIFY2(std::abs(mean(estimates) - 3.0) < 0.1,
           qPrintable(QString("mean %1 se %2").arg(mean(estimates)).arg(mean_se)));
  QVERIFY2(std::abs(sd / mean_se - 1.0) < 0.2,
           qPrintable(QString("sd %1 se %2").arg(sd).arg(mean_se)));
  QVERIFY2(covered >= 270 && covered <= 298, qPrintable(QString::number(covered)));
}

void TestEstimators::fit_reports_half_point_not_inflection() {
  // Guess 0.1, lapse 0.02, spread 2 dB: the inflection of Phi lies at
  // threshold - spread * z0 = 3 + 2 * 0.114185 = 3.228 dB, 0.23 dB from the half point.
  // With 6000 answers the threshold se is about 0.05 dB, so the fit must land nearer 3.0.
  const PsychometricFunction truth{3.0, 2.0, 0.1, 0.02};
  SimulatedObserver observer(truth, 0.0, 77);
  std::vector<LevelAnswer> data;
  for (int rep = 0; rep < 500; ++rep) {
    for (int level = 0; level <= 11; ++level) {
      const double x = 0.5 * level;
      data.push_back({x, observer.respond(x)});
    }
  }
  FitOptions options;
  options.guess_rate = 0.1;
  options.lapse_rate = 0.02;
  const PsychometricFit fit = fit_psychometric(data, options).value();
  QVERIFY2(std::abs(fit.function.threshold_db - 3.0) < 3.0 * fit.threshold_se_db,
           qPrintable(QString("%1 +- %2").arg(fit.function.threshold_db).arg(fit.threshold_se_db)));
  QVERIFY(fit.threshold_se_db < 0.07);
  QVERIFY(std::abs(fit.function.spread_db - 2.0) < 0.4);
}

void TestEstimators::fit_refuses_bad_input() {
  QVERIFY(!fit_psychometric({}, FitOptions{}).ok());
  QVERIFY(!fit_psychometric(std::vector<LevelAnswer>{{NAN, Answer::no}}, FitOptions{}).ok());
  const std::vector<LevelAnswer> mixed{{1.0, Answer::yes}, {2.0, Answer::no}};
  FitOptions bad;
  bad.guess_rate = 0.6;
  QVERIFY(!fit_psychometric(mixed, bad).ok());
  bad = {};
  bad.min_spread_db = 0.0;
  QVERIFY(!fit_psychometric(mixed, bad).ok());
  // Perfectly separated answers: the spread hits its lower bound and the fit says so; the
  // threshold lies between the last "yes" (1 dB) and the first "no" (2 dB).
  const PsychometricFit step = fit_psychometric(mixed, FitOptions{}).value();
  QVERIFY(step.spread_at_bound);
  QVERIFY(step.function.threshold_db > 1.0 && step.function.threshold_db < 2.0);
}

void TestEstimators::fit_censors_answers_that_do_not_locate_the_threshold() {
  // All "yes" up to 2 dB: the JND lies above (nothing was noticed); all "no" down to 1 dB:
  // below. The bound is where the profile likelihood has fallen by chi2(1; 0.90) / 2 from
  // its best, within 0.002 dB of a brute-force search (the answers: lo..hi = 1..2 dB, so
  // the box is [0, 3] dB).
  const std::vector<LevelAnswer> all_yes{
      {1.0, Answer::yes}, {2.0, Answer::yes}, {2.0, Answer::yes}};
  const std::vector<LevelAnswer> all_no{{1.0, Answer::no}, {1.0, Answer::no}, {2.0, Answer::no}};
  const PsychometricFit above = fit_psychometric(all_yes, FitOptions{}).value();
  QCOMPARE(above.censoring, Censoring::above);
  QVERIFY(std::isnan(above.threshold_se_db));
  QVERIFY(std::isnan(above.jnd().se_db));
  QCOMPARE(above.jnd().censoring, Censoring::above);
  const double above_bound = brute_force_bound(all_yes, 3.0, 0.0);
  QVERIFY2(std::abs(above.function.threshold_db - above_bound) < 0.002,
           qPrintable(QString("%1 vs %2").arg(above.function.threshold_db).arg(above_bound)));
  const PsychometricFit below = fit_psychometric(all_no, FitOptions{}).value();
  QCOMPARE(below.censoring, Censoring::below);
  const double below_bound = brute_force_bound(all_no, 0.0, 3.0);
  QVERIFY2(std::abs(below.function.threshold_db - below_bound) < 0.002,
           qPrintable(QString("%1 vs %2").arg(below.function.threshold_db).arg(below_bound)));
  // The bounds lie near the levels presented: above 2 dB less a little, below 1 dB plus a
  // little (a patient who said "yes" twice at 2 dB may still have a threshold just under it).
  QVERIFY(above.function.threshold_db > 1.0 && above.function.threshold_db < 2.0);
  QVERIFY(below.function.threshold_db > 1.0 && below.function.threshold_db < 2.0);

  // A thesis staircase from 9 dB as a simulated patient at 1.75 dB answered it: a lapse
  // ("yes" at 8.5 dB) halved the step on the second trial, so 20 trials only came down to
  // 4.5 dB, every other answer "no". The likelihood is highest at the lower edge of the box
  // (0 dB): the answers say the JND is below a bound, 4.59 dB, as the brute force finds.
  std::vector<LevelAnswer> descent{{9.0, Answer::no}, {8.5, Answer::yes}};
  for (int i = 0; i < 18; ++i)
    descent.push_back({8.75 - 0.25 * i, Answer::no});
  const PsychometricFit low = fit_psychometric(descent, FitOptions{}).value();
  QCOMPARE(low.censoring, Censoring::below);
  const double low_bound = brute_force_bound(descent, 0.0, 13.5);
  QVERIFY2(std::abs(low.function.threshold_db - low_bound) < 0.002,
           qPrintable(QString("%1 vs %2").arg(low.function.threshold_db).arg(low_bound)));
  QVERIFY(low.function.threshold_db > 4.5 && low.function.threshold_db < 5.0);
  // Answers that cross are not censored.
  const std::vector<LevelAnswer> crossing{
      {1.0, Answer::yes}, {1.5, Answer::no}, {1.25, Answer::yes}, {1.5, Answer::yes},
      {1.75, Answer::no}, {1.5, Answer::no}, {1.25, Answer::no},  {1.0, Answer::yes}};
  const PsychometricFit located = fit_psychometric(crossing, FitOptions{}).value();
  QCOMPARE(located.censoring, Censoring::none);
  QVERIFY(located.function.threshold_db > 1.0 && located.function.threshold_db < 1.75);
}

void TestEstimators::every_simulated_patient_gets_a_jnd_from_the_fit() {
  // What `egoreach-cli staircase --estimate fit` runs by default: one thesis staircase from
  // 9 dB, then the fit on its 20 trials. 600 seeded simulated patients, thresholds uniform
  // in [0.1, 6] dB, spreads log-uniform in [0.5, 2] dB (the efficiency study's patients and
  // lower thresholds). Every one gets a JND; the censored ones (68 of 600: low thresholds,
  // or a lapse early on that halved the step, so the staircase spends its 20 trials
  // descending) are bounds that hold for 90 % of them or more (a one-sided 95 % bound).
  SeededRng draws(606);
  int censored = 0, censored_right = 0, located = 0;
  std::vector<double> errors;
  for (int run = 0; run < 600; ++run) {
    const PsychometricFunction truth{
        draws.uniform(0.1, 6.0), std::exp(draws.uniform(std::log(0.5), std::log(2.0))), 0.02, 0.02};
    SimulatedObserver observer(truth, 0.0, draws.next_seed());
    UpDownStaircase staircase = UpDownStaircase::create(thesis_staircase_config(9.0)).value();
    std::vector<LevelAnswer> data;
    while (!staircase.finished()) {
      const double level = staircase.current_level_db();
      const Answer answer = observer.respond(level);
      staircase.record(answer);
      data.push_back({level, answer});
    }
    const egoreach::Result<PsychometricFit> fit = fit_psychometric(data, FitOptions{});
    QVERIFY2(fit.ok(), fit.ok() ? "" : fit.error().c_str());
    const JndEstimate jnd = fit.value().jnd();
    QVERIFY(std::isfinite(jnd.jnd_db));
    QCOMPARE(jnd.trials, static_cast<int>(data.size()));
    if (jnd.censoring == Censoring::none) {
      ++located;
      errors.push_back(jnd.jnd_db - truth.threshold_db);
      continue;
    }
    ++censored;
    QVERIFY(std::isnan(jnd.se_db));
    const bool holds = jnd.censoring == Censoring::below ? truth.threshold_db < jnd.jnd_db
                                                         : truth.threshold_db > jnd.jnd_db;
    censored_right += holds ? 1 : 0;
  }
  const QString summary = QString("%1 located (rmse %2 dB), %3 censored, %4 of them right")
                              .arg(located)
                              .arg(rms(errors))
                              .arg(censored)
                              .arg(censored_right);
  qInfo("%s", qPrintable(summary));
  QVERIFY2(censored > 20, qPrintable(summary));  // the case the bound is for does occur
  QVERIFY2(censored_right >= 0.9 * censored, qPrintable(summary));
}

void TestEstimators::thesis_reversal_mean_recovers_threshold() {
  // Patients at 2 dB, spread 0.5 dB (P(no) goes from 0.16 to 0.84 over +-0.5 dB).
  // (a) The thesis staircase from 0 dB: 1-up/1-down oscillates around P(no) = 0.5 and
  //     reaches 7 reversals within 20 trials; its reversal mean is centred on the threshold
  //     within a fraction of the 0.25 dB step. Over 400 patients: |bias| < 0.1 dB (the
  //     sampling error of the mean is 0.25 / sqrt(400) = 0.0125 dB) and RMSE < 0.35 dB
  //     (reversals of one staircase scatter by about one step, 0.25 dB).
  // (b) From 9 dB, 14 of the 20 trials go to descending 7 dB at 0.5 dB a trial, leaving too
  //     few trials for reversals: the last reversals are still above the threshold and the
  //     estimate is biased upwards (by more than 0.5 dB). This is a property of the thesis
  //     protocol, and the reason for the fit: on all trials of those same staircases it is
  //     unbiased (|bias| < 0.1 dB) and more precise than their reversal mean.
  std::vector<double> from_zero, from_nine, fit_errors;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    const PsychometricFunction truth{2.0, 0.5, 0.02, 0.02};
    for (const double start : {0.0, 9.0}) {
      UpDownStaircase s = UpDownStaircase::create(thesis_staircase_config(start)).value();
      SimulatedObserver observer(truth, 0.0, seed * 7919 + static_cast<std::uint64_t>(start));
      while (!s.finished())
        s.record(observer.respond(s.current_level_db()));
      const double error = estimate_from_reversals(s, 4).value().jnd_db - 2.0;
      (start == 0.0 ? from_zero : from_nine).push_back(error);
    }
    if (seed > 200)
      continue;
    CalibrationRunConfig config;
    config.signs = {DistortionSign::amplify};
    config.sequences = {TargetSequence::chest_air_chest};
    config.familiarisation_trials = 0;
    config.seed = seed;
    CalibrationRun run = CalibrationRun::create(config).value();
    SimulatedObserver observer(truth, 0.0, seed * 104729);
    while (!run.finished())
      run.record(observer.respond(run.current().level_db));
    fit_errors.push_back(
        run.fit(DistortionSign::amplify, FitOptions{}).value().function.threshold_db - 2.0);
  }
  const QString summary = QString(
                              "from 0: bias %1 rmse %2; from 9: bias %3 rmse %4; fit: bias "
                              "%5 rmse %6")
                              .arg(mean(from_zero))
                              .arg(rms(from_zero))
                              .arg(mean(from_nine))
                              .arg(rms(from_nine))
                              .arg(mean(fit_errors))
                              .arg(rms(fit_errors));
  qInfo("%s", qPrintable(summary));
  QVERIFY2(std::abs(mean(from_zero)) < 0.1, qPrintable(summary));
  QVERIFY2(rms(from_zero) < 0.35, qPrintable(summary));
  QVERIFY2(mean(from_nine) > 0.5, qPrintable(summary));
  QVERIFY2(std::abs(mean(fit_errors)) < 0.1, qPrintable(summary));
  QVERIFY2(rms(fit_errors) < rms(from_nine), qPrintable(summary));
}

void TestEstimators::psi_recovers_threshold_with_calibrated_interval() {
  // 300 simulated patients, thresholds uniform in [1, 5] dB, spread 1 dB, 40 trials each.
  // With 40 trials near the threshold the posterior sd is ~0.3 dB: bounds |bias| < 0.15 dB
  // (a uniform prior on [0, 10] dB pulls estimates slightly towards 5 dB, and 4 standard
  // errors of the mean are 0.07 dB), RMSE < 0.45 dB, and the 95 % credible interval covers
  // the truth in 85-99 % of runs (it is a Bayesian interval on a grid, not exact).
  SeededRng draws(2024);
  std::vector<double> errors;
  int covered = 0;
  for (int run = 0; run < 300; ++run) {
    const double threshold = draws.uniform(1.0, 5.0);
    SimulatedObserver observer({threshold, 1.0, 0.02, 0.02}, 0.0, draws.next_seed());
    PsiStaircase psi = PsiStaircase::create(PsiConfig{}).value();
    while (!psi.finished())
      psi.record(observer.respond(psi.current_level_db()));
    const PsiEstimate e = psi.estimate();
    QCOMPARE(e.trials, 40);
    QVERIFY(e.ci_low_db <= e.jnd_db && e.jnd_db <= e.ci_high_db);
    errors.push_back(e.jnd_db - threshold);
    if (e.ci_low_db <= threshold && threshold <= e.ci_high_db)
      ++covered;
  }
  const QString summary =
      QString("bias %1 rmse %2 covered %3 / 300").arg(mean(errors)).arg(rms(errors)).arg(covered);
  qInfo("%s", qPrintable(summary));
  QVERIFY2(std::abs(mean(errors)) < 0.15, qPrintable(summary));
  QVERIFY2(rms(errors) < 0.45, qPrintable(summary));
  QVERIFY2(covered >= 255 && covered <= 297, qPrintable(summary));
}

void TestEstimators::psi_stops_on_credible_interval_width() {
  PsiConfig config;
  config.stop_trials = 200;
  config.stop_ci_width_db = 1.5;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SimulatedObserver observer({3.0, 0.7, 0.02, 0.02}, 0.0, seed);
    PsiStaircase psi = PsiStaircase::create(config).value();
    while (!psi.finished())
      psi.record(observer.respond(psi.current_level_db()));
    const PsiEstimate e = psi.estimate();
    // It ends on the width, long before the 200-trial cap.
    QVERIFY(e.trials < 200);
    QVERIFY(e.ci_high_db - e.ci_low_db <= 1.5);
  }
  // Before the end the interval is wider (else it would have stopped earlier).
  SimulatedObserver observer({3.0, 0.7, 0.02, 0.02}, 0.0, 1);
  PsiStaircase psi = PsiStaircase::create(config).value();
  while (!psi.finished()) {
    const PsiEstimate before = psi.estimate();
    QVERIFY(before.ci_high_db - before.ci_low_db > 1.5);
    psi.record(observer.respond(psi.current_level_db()));
  }
}

void TestEstimators::psi_is_deterministic_and_stays_in_range() {
  PsiConfig config;
  config.min_db = 1.0;
  config.max_db = 7.0;
  config.stop_trials = 30;
  PsiStaircase a = PsiStaircase::create(config).value();
  PsiStaircase b = PsiStaircase::create(config).value();
  for (int i = 0; i < 30; ++i) {
    QCOMPARE(a.current_level_db(), b.current_level_db());
    QVERIFY(a.current_level_db() >= 1.0 && a.current_level_db() <= 7.0);
    // A deterministic observer at 4 dB.
    const Answer answer = a.current_level_db() > 4.0 ? Answer::no : Answer::yes;
    a.record(answer);
    b.record(answer);
  }
  QVERIFY(a.finished());
  // A step observer at 4 dB: the posterior mean lands near 4 dB.
  QVERIFY2(std::abs(a.estimate().jnd_db - 4.0) < 0.5,
           qPrintable(QString::number(a.estimate().jnd_db)));
}

void TestEstimators::psi_refuses_bad_configuration() {
  auto refused = [](auto change) {
    PsiConfig c;
    change(c);
    return !PsiStaircase::create(c).ok();
  };
  QVERIFY(refused([](PsiConfig& c) { c.min_db = 5.0, c.max_db = 5.0; }));
  QVERIFY(refused([](PsiConfig& c) { c.min_db = -1.0; }));
  QVERIFY(refused([](PsiConfig& c) { c.stop_trials = 0; }));
  QVERIFY(refused([](PsiConfig& c) { c.stop_ci_width_db = -1.0; }));
  QVERIFY(refused([](PsiConfig& c) { c.lapse_rates.clear(); }));
  QVERIFY(refused([](PsiConfig& c) { c.credible_mass = 1.0; }));
  QVERIFY(refused([](PsiConfig& c) { c.level_count = 1; }));
  QVERIFY(!refused([](PsiConfig&) {}));
}

void TestEstimators::psi_censors_at_the_ends_of_its_range() {
  // Always "yes" (nothing noticed up to 10 dB), always "no", a patient at 15 dB (beyond the
  // range) and one at 3 dB, 40 trials each over the default 0-10 dB.
  const auto play = [](auto answer) {
    PsiStaircase psi = PsiStaircase::create(PsiConfig{}).value();
    while (!psi.finished())
      psi.record(answer(psi.current_level_db()));
    return psi.estimate();
  };
  const PsiEstimate yes = play([](double) { return Answer::yes; });
  QCOMPARE(yes.censoring, Censoring::above);
  QVERIFY(yes.bound_db > 5.0 && yes.bound_db <= 10.0);
  QCOMPARE(yes.jnd().jnd_db, yes.bound_db);
  QVERIFY(std::isnan(yes.jnd().se_db));
  QCOMPARE(yes.jnd().censoring, Censoring::above);
  const PsiEstimate no = play([](double) { return Answer::no; });
  QCOMPARE(no.censoring, Censoring::below);
  QVERIFY(no.bound_db >= 0.0 && no.bound_db < 2.0);
  SimulatedObserver far({15.0, 1.0, 0.02, 0.02}, 0.0, 3);
  const PsiEstimate beyond = play([&](double level) { return far.respond(level); });
  QCOMPARE(beyond.censoring, Censoring::above);
  QVERIFY(beyond.bound_db < 15.0);
  SimulatedObserver inside({3.0, 1.0, 0.02, 0.02}, 0.0, 4);
  const PsiEstimate middle = play([&](double level) { return inside.respond(level); });
  QCOMPARE(middle.censoring, Censoring::none);
  QCOMPARE(middle.jnd().jnd_db, middle.jnd_db);
  // The bound is the one-sided 95 % credible limit: between the central interval's ends.
  QVERIFY(yes.bound_db >= yes.ci_low_db && yes.bound_db <= yes.ci_high_db);
  QVERIFY(no.bound_db >= no.ci_low_db && no.bound_db <= no.ci_high_db);
}

void TestEstimators::psi_beats_thesis_staircase_in_half_the_trials() {
  // SPEC section 9: the Bayesian method reaches the thesis staircase's precision in at most
  // half its trials. 150 patients (thresholds 0.5-6 dB): the 8 thesis staircases of a sign
  // use about 147 trials; psi with 60 trials (under half) must have a lower RMSE. The
  // measured gap (0.58 vs 0.22 dB over 2000 runs, docs/calibration.md) is wide enough for 150.
  EfficiencyStudyConfig config;
  config.runs = 150;
  config.staircase_sequences = {4};
  config.psi_trials = {60};
  const std::vector<EfficiencyRow> rows = run_efficiency_study(config).value();
  QCOMPARE(rows.size(), std::size_t{3});
  const EfficiencyRow& staircase = rows[0];
  const EfficiencyRow& psi = rows[2];
  QCOMPARE(staircase.method, std::string("staircase-reversals"));
  QCOMPARE(psi.method, std::string("psi"));
  QVERIFY(psi.mean_trials <= 0.5 * staircase.mean_trials);
  QVERIFY2(psi.rmse_db < staircase.rmse_db,
           qPrintable(QString("psi %1 staircase %2").arg(psi.rmse_db).arg(staircase.rmse_db)));
  QVERIFY(!run_efficiency_study(EfficiencyStudyConfig{.runs = 0}).ok());
}

QTEST_APPLESS_MAIN(TestEstimators)
#include "test_estimators.moc"
