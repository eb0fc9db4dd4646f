#include "egoreach/core/calibration/calibration_run.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace egoreach::calibration {

const char* to_string(TargetSequence sequence) {
  switch (sequence) {
    case TargetSequence::chest_air_chest:
      return "chest-air-chest";
    case TargetSequence::leg_air_leg:
      return "leg-air-leg";
    case TargetSequence::chest_leg_chest:
      return "chest-leg-chest";
    case TargetSequence::leg_chest_leg:
      return "leg-chest-leg";
  }
  return "unknown";
}

Status validate(const CalibrationRunConfig& config) {
  if (config.signs.empty())
    return make_error("calibration run: no distortion sign");
  if (config.start_levels_db.empty())
    return make_error("calibration run: no start level");
  if (config.sequences.empty())
    return make_error("calibration run: no target sequence");
  for (const double start : config.start_levels_db) {
    StaircaseConfig staircase = config.staircase;
    staircase.start_db = start;
    if (Status status = validate(staircase); !status) {
      return make_error("calibration run: staircase starting at " + std::to_string(start) +
                        " dB: " + status.error());
    }
  }
  if (config.familiarisation_trials < 0) {
    return make_error("calibration run: familiarisation trials must not be negative");
  }
  if (!std::isfinite(config.familiarisation_large_gain_db)) {
    return make_error("calibration run: the familiarisation gain is not finite");
  }
  return {};
}

Result<CalibrationRun> CalibrationRun::create(const CalibrationRunConfig& config) {
  if (Status status = validate(config); !status)
    return make_error(status.error());
  return CalibrationRun(config);
}

CalibrationRun::CalibrationRun(const CalibrationRunConfig& config)
    : config_(config), rng_(config.seed) {
  for (const DistortionSign sign : config.signs) {
    for (const double start : config.start_levels_db) {
      for (const TargetSequence sequence : config.sequences) {
        conditions_.push_back({sign, start, sequence});
        StaircaseConfig staircase = config.staircase;
        staircase.start_db = start;
        staircases_.push_back(UpDownStaircase::create(staircase).value());
      }
    }
  }
  schedule_next();
}

void CalibrationRun::schedule_next() {
  const int familiarisation_total = 2 * config_.familiarisation_trials;
  if (familiarisation_done_ < familiarisation_total) {
    const bool large = familiarisation_done_ >= config_.familiarisation_trials;
    CalibrationTrial trial;
    trial.staircase = large ? kFamiliarisationLargeGain : kFamiliarisationNoGain;
    trial.familiarisation = true;
    trial.gain_db = large ? config_.familiarisation_large_gain_db : 0.0;
    trial.sign = trial.gain_db < 0.0 ? DistortionSign::hinder : DistortionSign::amplify;
    trial.level_db = std::abs(trial.gain_db);
    const std::size_t within =
        static_cast<std::size_t>(familiarisation_done_ % config_.familiarisation_trials);
    trial.sequence = config_.sequences[within % config_.sequences.size()];
    current_ = trial;
    return;
  }
  std::vector<int> candidates;
  int running = 0;
  for (std::size_t i = 0; i < staircases_.size(); ++i) {
    if (!staircases_[i].finished())
      ++running;
  }
  for (std::size_t i = 0; i < staircases_.size(); ++i) {
    if (staircases_[i].finished())
      continue;
    // No immediate repeat while another staircase is running.
    if (running > 1 && static_cast<int>(i) == last_staircase_)
      continue;
    candidates.push_back(static_cast<int>(i));
  }
  if (candidates.empty()) {
    current_.reset();
    return;
  }
  const int chosen = candidates[rng_.index(candidates.size())];
  const StaircaseCondition& condition = conditions_[static_cast<std::size_t>(chosen)];
  CalibrationTrial trial;
  trial.staircase = chosen;
  trial.sign = condition.sign;
  trial.sequence = condition.sequence;
  trial.level_db = staircases_[static_cast<std::size_t>(chosen)].current_level_db();
  trial.gain_db = sign_factor(condition.sign) * trial.level_db;
  current_ = trial;
}

void CalibrationRun::record(Answer answer) {
  CalibrationTrial trial = *current_;
  trial.answer = answer;
  if (trial.familiarisation) {
    ++familiarisation_done_;
  } else {
    staircases_[static_cast<std::size_t>(trial.staircase)].record(answer);
    last_staircase_ = trial.staircase;
  }
  trials_.push_back(trial);
  schedule_next();
}

std::vector<LevelAnswer> CalibrationRun::answers(DistortionSign sign) const {
  std::vector<LevelAnswer> out;
  for (const CalibrationTrial& trial : trials_) {
    if (trial.familiarisation || trial.sign != sign)
      continue;
    out.push_back({trial.level_db, *trial.answer});
  }
  return out;
}

Result<JndEstimate> CalibrationRun::reversal_estimate(DistortionSign sign, int last_k) const {
  std::vector<double> values;
  int trials = 0;
  int below = 0, above = 0;
  double weakest_below = -std::numeric_limits<double>::infinity();
  double weakest_above = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < conditions_.size(); ++i) {
    if (conditions_[i].sign != sign || staircases_[i].trials().empty())
      continue;
    Result<JndEstimate> one = estimate_from_reversals(staircases_[i], last_k);
    if (!one)
      return make_error(one.error());
    values.push_back(one.value().jnd_db);
    trials += one.value().trials;
    if (one.value().censoring == Censoring::below) {
      ++below;
      weakest_below = std::max(weakest_below, one.value().jnd_db);
    } else if (one.value().censoring == Censoring::above) {
      ++above;
      weakest_above = std::min(weakest_above, one.value().jnd_db);
    }
  }
  if (values.empty()) {
    return make_error(std::string("no answered staircase of sign ") + to_string(sign));
  }
  const double n = static_cast<double>(values.size());
  JndEstimate estimate;
  estimate.trials = trials;
  // Every staircase censored on the same side: the sign's JND is too, with the weakest of
  // their bounds (the one every staircase supports).
  const int count = static_cast<int>(values.size());
  if (below == count || above == count) {
    estimate.censoring = below == count ? Censoring::below : Censoring::above;
    estimate.jnd_db = below == count ? weakest_below : weakest_above;
    estimate.se_db = std::numeric_limits<double>::quiet_NaN();
    return estimate;
  }
  for (const double v : values)
    estimate.jnd_db += v / n;
  if (values.size() < 2) {
    estimate.se_db = std::numeric_limits<double>::quiet_NaN();
  } else {
    double squares = 0.0;
    for (const double v : values)
      squares += (v - estimate.jnd_db) * (v - estimate.jnd_db);
    estimate.se_db = std::sqrt(squares / (n - 1.0)) / std::sqrt(n);
  }
  return estimate;
}

Result<PsychometricFit> CalibrationRun::fit(DistortionSign sign, const FitOptions& options) const {
  const std::vector<LevelAnswer> data = answers(sign);
  return fit_psychometric(data, options);
}

}  // namespace egoreach::calibration
