#include "egoreach/core/calibration/efficiency_study.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "egoreach/core/calibration/calibration_run.h"
#include "egoreach/core/calibration/psi_method.h"
#include "egoreach/core/calibration/simulated_observer.h"

namespace egoreach::calibration {

namespace {

// Running sums of one table row.
struct Accumulator {
  double trials = 0.0;
  double error = 0.0;
  double squared_error = 0.0;
  int count = 0;
  int censored = 0;
  int failures = 0;

  // A censored estimate counts with its bound.
  void add(const JndEstimate& estimate, double truth_db) {
    censored += estimate.censoring == Censoring::none ? 0 : 1;
    trials += estimate.trials;
    error += estimate.jnd_db - truth_db;
    squared_error += (estimate.jnd_db - truth_db) * (estimate.jnd_db - truth_db);
    ++count;
  }

  EfficiencyRow row(std::string method, int staircases) const {
    EfficiencyRow r;
    r.method = std::move(method);
    r.staircases = staircases;
    r.censored = censored;
    r.failures = failures;
    if (count > 0) {
      const double n = static_cast<double>(count);
      r.mean_trials = trials / n;
      r.bias_db = error / n;
      r.rmse_db = std::sqrt(squared_error / n);
    }
    return r;
  }
};

}  // namespace

Status validate(const EfficiencyStudyConfig& config) {
  if (config.runs < 1)
    return make_error("study: runs must be at least 1");
  if (!(config.min_threshold_db >= 0.0) || !(config.max_threshold_db >= config.min_threshold_db)) {
    return make_error("study: thresholds need 0 <= min <= max");
  }
  if (!(config.min_spread_db > 0.0) || !(config.max_spread_db >= config.min_spread_db)) {
    return make_error("study: spreads need 0 < min <= max");
  }
  const PsychometricFunction check{1.0, 1.0, config.guess_rate, config.lapse_rate};
  if (Status status = validate(check); !status)
    return make_error("study: " + status.error());
  for (const int n : config.staircase_sequences) {
    if (n < 1 || n > 4)
      return make_error("study: target sequences per start value are 1 to 4");
  }
  for (const int n : config.psi_trials) {
    if (n < 1)
      return make_error("study: psi trial counts must be at least 1");
  }
  if (config.last_k < 1)
    return make_error("study: last_k must be at least 1");
  return {};
}

Result<std::vector<EfficiencyRow>> run_efficiency_study(const EfficiencyStudyConfig& config) {
  if (Status status = validate(config); !status)
    return make_error(status.error());
  const std::vector<TargetSequence> all_sequences{
      TargetSequence::chest_air_chest, TargetSequence::leg_air_leg, TargetSequence::chest_leg_chest,
      TargetSequence::leg_chest_leg};
  std::vector<int> psi_checkpoints = config.psi_trials;
  std::sort(psi_checkpoints.begin(), psi_checkpoints.end());
  psi_checkpoints.erase(std::unique(psi_checkpoints.begin(), psi_checkpoints.end()),
                        psi_checkpoints.end());

  std::vector<Accumulator> reversal_rows(config.staircase_sequences.size());
  std::vector<Accumulator> fit_rows(config.staircase_sequences.size());
  std::vector<Accumulator> psi_rows(psi_checkpoints.size());
  FitOptions fit_options;
  fit_options.guess_rate = config.guess_rate;
  fit_options.lapse_rate = config.lapse_rate;
  PsiConfig psi_config;
  psi_config.guess_rate = config.guess_rate;
  psi_config.stop_trials = psi_checkpoints.empty() ? 1 : psi_checkpoints.back();

  SeededRng patients(config.seed);
  for (int run = 0; run < config.runs; ++run) {
    const PsychometricFunction truth{
        patients.uniform(config.min_threshold_db, config.max_threshold_db),
        std::exp(patients.uniform(std::log(config.min_spread_db), std::log(config.max_spread_db))),
        config.guess_rate, config.lapse_rate};
    const std::uint64_t run_seed = patients.next_seed();

    for (std::size_t row = 0; row < config.staircase_sequences.size(); ++row) {
      CalibrationRunConfig run_config;
      run_config.signs = {DistortionSign::amplify};
      run_config.sequences.assign(all_sequences.begin(),
                                  all_sequences.begin() + config.staircase_sequences[row]);
      run_config.familiarisation_trials = 0;
      run_config.seed = run_seed;
      CalibrationRun calibration = CalibrationRun::create(run_config).value();
      SimulatedObserver observer(truth, 0.0, run_seed ^ 0x9e3779b97f4a7c15ULL);
      while (!calibration.finished()) {
        calibration.record(observer.respond(calibration.current().level_db));
      }
      const Result<JndEstimate> reversals =
          calibration.reversal_estimate(DistortionSign::amplify, config.last_k);
      if (reversals) {
        reversal_rows[row].add(reversals.value(), truth.threshold_db);
      } else {
        ++reversal_rows[row].failures;
      }
      const Result<PsychometricFit> fit = calibration.fit(DistortionSign::amplify, fit_options);
      if (fit) {
        fit_rows[row].add(fit.value().jnd(), truth.threshold_db);
      } else {
        ++fit_rows[row].failures;
      }
    }

    if (!psi_checkpoints.empty()) {
      PsiStaircase psi = PsiStaircase::create(psi_config).value();
      SimulatedObserver observer(truth, 0.0, run_seed ^ 0xbf58476d1ce4e5b9ULL);
      std::size_t next_checkpoint = 0;
      while (!psi.finished()) {
        psi.record(observer.respond(psi.current_level_db()));
        if (psi.trials() == psi_checkpoints[next_checkpoint]) {
          psi_rows[next_checkpoint].add(psi.estimate().jnd(), truth.threshold_db);
          ++next_checkpoint;
        }
      }
    }
  }

  std::vector<EfficiencyRow> rows;
  for (std::size_t row = 0; row < config.staircase_sequences.size(); ++row) {
    const int staircases = 2 * config.staircase_sequences[row];
    rows.push_back(reversal_rows[row].row("staircase-reversals", staircases));
    rows.push_back(fit_rows[row].row("staircase-fit", staircases));
  }
  for (const Accumulator& psi : psi_rows)
    rows.push_back(psi.row("psi", 0));
  return rows;
}

}  // namespace egoreach::calibration
