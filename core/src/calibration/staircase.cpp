#include "egoreach/core/calibration/staircase.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace egoreach::calibration {

StaircaseConfig thesis_staircase_config(double start_db) {
  StaircaseConfig config;
  config.start_db = start_db;
  config.step_sizes_db = {0.5, 0.25};
  config.n_up = 1;
  config.n_down = 1;
  config.min_db = 0.0;
  config.max_db = kDefaultMaxLevelDb;
  config.at_bound = BoundRule::hold;
  config.stop_reversals = 7;
  config.stop_trials = 20;
  config.stop = StopRule::any;
  config.max_trials = 200;
  config.stop_at_bound = 5;
  return config;
}

Status validate(const StaircaseConfig& config) {
  if (config.step_sizes_db.empty())
    return make_error("step sizes: the list is empty");
  for (const double step : config.step_sizes_db) {
    if (!(step > 0.0) || !std::isfinite(step)) {
      return make_error("step sizes: every step must be a positive number of dB, got " +
                        std::to_string(step));
    }
  }
  if (config.n_up < 1)
    return make_error("n-up must be at least 1");
  if (config.n_down < 1)
    return make_error("n-down must be at least 1");
  if (!std::isfinite(config.min_db) || !std::isfinite(config.max_db)) {
    return make_error("the level range needs a finite minimum and maximum");
  }
  if (config.min_db > config.max_db)
    return make_error("the minimum level is above the maximum");
  if (!std::isfinite(config.start_db) || config.start_db < config.min_db ||
      config.start_db > config.max_db) {
    return make_error("the start level " + std::to_string(config.start_db) +
                      " dB is outside [min, max]");
  }
  if (config.stop_reversals < 0)
    return make_error("stop-reversals must not be negative");
  if (config.stop_trials < 0)
    return make_error("stop-trials must not be negative");
  if (config.stop_reversals == 0 && config.stop_trials == 0) {
    return make_error("no stop criterion: set stop-reversals and/or stop-trials");
  }
  if (config.max_trials < 1)
    return make_error("max-trials must be at least 1");
  if (config.stop_trials > config.max_trials) {
    return make_error("stop-trials " + std::to_string(config.stop_trials) +
                      " is above the cap max-trials " + std::to_string(config.max_trials));
  }
  if (config.stop_at_bound < 0)
    return make_error("stop-at-bound must not be negative");
  return {};
}

Result<UpDownStaircase> UpDownStaircase::create(const StaircaseConfig& config) {
  if (Status status = validate(config); !status)
    return make_error(status.error());
  return UpDownStaircase(config);
}

UpDownStaircase::UpDownStaircase(const StaircaseConfig& config)
    : config_(config), level_db_(config.start_db), step_db_(config.step_sizes_db.front()) {}

void UpDownStaircase::record(Answer answer) {
  StaircaseTrial trial;
  trial.level_db = level_db_;
  trial.answer = answer;

  if (run_length_ > 0 && run_answer_ == answer) {
    ++run_length_;
  } else {
    run_answer_ = answer;
    run_length_ = 1;
  }

  // An answer asking to go past the bound presented: "no" at the minimum, "yes" at the
  // maximum (whether or not it completes an n-up/n-down count).
  const bool past_bound = (answer == Answer::no && level_db_ <= config_.min_db) ||
                          (answer == Answer::yes && level_db_ >= config_.max_db);
  bound_pushes_ = past_bound ? bound_pushes_ + 1 : 0;

  Direction wanted = Direction::none;
  if (reversals_db_.empty()) {
    wanted = answer == Answer::no ? Direction::down : Direction::up;  // initial 1-up/1-down
  } else if (answer == Answer::no && run_length_ >= config_.n_down) {
    wanted = Direction::down;
  } else if (answer == Answer::yes && run_length_ >= config_.n_up) {
    wanted = Direction::up;
  }

  if (wanted != Direction::none) {
    run_length_ = 0;
    const bool outward_from_bound = (wanted == Direction::down && level_db_ <= config_.min_db) ||
                                    (wanted == Direction::up && level_db_ >= config_.max_db);
    // "hold": stepping past the bound would flip the sign of the distortion (at 0 dB) or
    // leave the allowed range, so the answer changes nothing.
    if (!(outward_from_bound && config_.at_bound == BoundRule::hold)) {
      trial.moved = true;
      trial.reversal = direction_ != Direction::none && wanted != direction_;
      direction_ = wanted;
      if (trial.reversal) {
        reversals_db_.push_back(level_db_);
        const std::size_t index = std::min(reversals_db_.size(), config_.step_sizes_db.size() - 1);
        step_db_ = config_.step_sizes_db[index];
      }
      const double next = wanted == Direction::up ? level_db_ + step_db_ : level_db_ - step_db_;
      level_db_ = std::clamp(next, config_.min_db, config_.max_db);
    }
  }
  trial.next_level_db = level_db_;
  trials_.push_back(trial);
  if (stop_rule_met()) {
    end_ = StaircaseEnd::stop_rule;
  } else if (config_.stop_at_bound > 0 && bound_pushes_ >= config_.stop_at_bound) {
    end_ = answer == Answer::no ? StaircaseEnd::at_minimum : StaircaseEnd::at_maximum;
  } else if (static_cast<int>(trials_.size()) >= config_.max_trials) {
    end_ = StaircaseEnd::trial_cap;
  }
}

bool UpDownStaircase::stop_rule_met() const {
  const bool use_reversals = config_.stop_reversals > 0;
  const bool use_trials = config_.stop_trials > 0;
  const bool reversals_met =
      use_reversals && static_cast<int>(reversals_db_.size()) >= config_.stop_reversals;
  const bool trials_met = use_trials && static_cast<int>(trials_.size()) >= config_.stop_trials;
  if (config_.stop == StopRule::any)
    return reversals_met || trials_met;
  return (reversals_met || !use_reversals) && (trials_met || !use_trials);
}

std::string describe_end(const UpDownStaircase& staircase) {
  const StaircaseConfig& c = staircase.config();
  const int trials = static_cast<int>(staircase.trials().size());
  const int reversals = static_cast<int>(staircase.reversal_levels_db().size());
  const auto db = [](double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g dB", v);
    return std::string(text);
  };
  const std::string reached =
      std::to_string(reversals) + " reversals and " + std::to_string(trials) + " trials";
  switch (staircase.end()) {
    case StaircaseEnd::running:
      return {};
    case StaircaseEnd::stop_rule:
      return "stop rule met (" + reached + "; stop on " + std::to_string(c.stop_reversals) +
             " reversals " + (c.stop == StopRule::any ? "or " : "and ") +
             std::to_string(c.stop_trials) + " trials, 0 = unused)";
    case StaircaseEnd::trial_cap:
      return "the cap of " + std::to_string(c.max_trials) + " trials was reached before the stop " +
             "rule (" + reached + ")";
    case StaircaseEnd::at_minimum:
      return std::to_string(c.stop_at_bound) +
             " answers in a row asked for less than the minimum " + db(c.min_db) + " (" + reached +
             ")";
    case StaircaseEnd::at_maximum:
      return std::to_string(c.stop_at_bound) +
             " answers in a row asked for more than the maximum " + db(c.max_db) + " (" + reached +
             ")";
  }
  return {};
}

Result<JndEstimate> estimate_from_reversals(const UpDownStaircase& staircase, int last_k) {
  if (last_k < 1)
    return make_error("the number of reversals averaged must be at least 1");
  const auto& trials = staircase.trials();
  if (trials.empty())
    return make_error("the staircase has no trial yet");
  const auto& reversals = staircase.reversal_levels_db();
  JndEstimate estimate;
  estimate.trials = static_cast<int>(trials.size());
  const auto censor = [&](Censoring side, double bound_db) {
    estimate.jnd_db = bound_db;
    estimate.se_db = std::numeric_limits<double>::quiet_NaN();
    estimate.censoring = side;
    return estimate;
  };
  if (staircase.end() == StaircaseEnd::at_minimum)
    return censor(Censoring::below, staircase.config().min_db);
  if (staircase.end() == StaircaseEnd::at_maximum)
    return censor(Censoring::above, staircase.config().max_db);
  if (reversals.empty()) {
    // Without a reversal every move went the same way ("no" moves down); a run without any
    // move held at a bound, where its first answer says which.
    const auto first_move =
        std::find_if(trials.begin(), trials.end(), [](const StaircaseTrial& t) { return t.moved; });
    const bool down =
        (first_move != trials.end() ? *first_move : trials.front()).answer == Answer::no;
    double lowest = trials.front().level_db, highest = lowest;
    for (const StaircaseTrial& t : trials) {
      lowest = std::min(lowest, t.level_db);
      highest = std::max(highest, t.level_db);
    }
    return down ? censor(Censoring::below, lowest) : censor(Censoring::above, highest);
  }
  const std::size_t count = std::min(reversals.size(), static_cast<std::size_t>(last_k));
  const auto first = reversals.end() - static_cast<std::ptrdiff_t>(count);
  double sum = 0.0;
  for (auto it = first; it != reversals.end(); ++it)
    sum += *it;
  const double n = static_cast<double>(count);
  estimate.jnd_db = sum / n;
  if (count < 2) {
    estimate.se_db = std::numeric_limits<double>::quiet_NaN();
  } else {
    double squares = 0.0;
    for (auto it = first; it != reversals.end(); ++it) {
      squares += (*it - estimate.jnd_db) * (*it - estimate.jnd_db);
    }
    estimate.se_db = std::sqrt(squares / (n - 1.0)) / std::sqrt(n);
  }
  return estimate;
}

}  // namespace egoreach::calibration
