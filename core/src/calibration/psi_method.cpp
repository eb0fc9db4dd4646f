#include "egoreach/core/calibration/psi_method.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "egoreach/core/calibration/psychometric.h"

namespace egoreach::calibration {

namespace {

double entropy(const std::vector<double>& distribution) {
  double h = 0.0;
  for (const double p : distribution) {
    if (p > 0.0)
      h -= p * std::log(p);
  }
  return h;
}

std::vector<double> evenly_spaced(double lo, double hi, int count) {
  std::vector<double> values(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    values[static_cast<std::size_t>(i)] = lo + (hi - lo) * i / static_cast<double>(count - 1);
  }
  return values;
}

}  // namespace

Status validate(const PsiConfig& config) {
  if (!std::isfinite(config.min_db) || !std::isfinite(config.max_db) ||
      !(config.max_db > config.min_db)) {
    return make_error("psi: the level range needs finite min < max");
  }
  if (config.min_db < 0.0)
    return make_error("psi: levels are |gamma| in dB: min must be >= 0");
  if (config.level_count < 2)
    return make_error("psi: level_count must be at least 2");
  if (config.threshold_count < 2)
    return make_error("psi: threshold_count must be at least 2");
  if (config.spread_count < 2)
    return make_error("psi: spread_count must be at least 2");
  if (!(config.min_spread_db > 0.0) || !(config.max_spread_db > config.min_spread_db) ||
      !std::isfinite(config.max_spread_db)) {
    return make_error("psi: the spread range needs 0 < min < max");
  }
  if (config.lapse_rates.empty())
    return make_error("psi: no lapse rate");
  for (const double lapse : config.lapse_rates) {
    if (!(lapse >= 0.0 && lapse < 0.5))
      return make_error("psi: lapse rates must be in [0, 0.5)");
  }
  if (!(config.guess_rate >= 0.0 && config.guess_rate < 0.5)) {
    return make_error("psi: the guess rate must be in [0, 0.5)");
  }
  if (config.stop_trials < 1)
    return make_error("psi: stop-trials must be at least 1");
  if (!(config.stop_ci_width_db >= 0.0)) {
    return make_error("psi: the credible-interval width must not be negative");
  }
  if (!(config.credible_mass > 0.0 && config.credible_mass < 1.0)) {
    return make_error("psi: the credible mass must be in (0, 1)");
  }
  return {};
}

Result<PsiStaircase> PsiStaircase::create(const PsiConfig& config) {
  if (Status status = validate(config); !status)
    return make_error(status.error());
  return PsiStaircase(config);
}

PsiStaircase::PsiStaircase(const PsiConfig& config) : config_(config) {
  levels_db_ = evenly_spaced(config.min_db, config.max_db, config.level_count);
  thresholds_db_ = evenly_spaced(config.min_db, config.max_db, config.threshold_count);
  std::vector<double> spreads_db = evenly_spaced(
      std::log(config.min_spread_db), std::log(config.max_spread_db), config.spread_count);
  for (double& s : spreads_db)
    s = std::exp(s);

  const std::size_t lapses = config.lapse_rates.size();
  parameter_count_ = thresholds_db_.size() * spreads_db.size() * lapses;
  posterior_.assign(parameter_count_, 1.0 / static_cast<double>(parameter_count_));
  p_no_.resize(levels_db_.size() * parameter_count_);
  for (std::size_t x = 0; x < levels_db_.size(); ++x) {
    std::size_t j = 0;
    for (const double threshold : thresholds_db_) {
      for (const double spread : spreads_db) {
        for (const double lapse : config.lapse_rates) {
          const PsychometricFunction f{threshold, spread, config.guess_rate, lapse};
          p_no_[x * parameter_count_ + j] = f.probability_no(levels_db_[x]);
          ++j;
        }
      }
    }
  }
  scratch_no_.resize(parameter_count_);
  scratch_yes_.resize(parameter_count_);
  marginal_.resize(thresholds_db_.size());
  choose_next_level();
}

void PsiStaircase::threshold_marginal(const std::vector<double>& weights,
                                      std::vector<double>& out) const {
  const std::size_t per_threshold = parameter_count_ / thresholds_db_.size();
  double total = 0.0;
  for (std::size_t t = 0; t < thresholds_db_.size(); ++t) {
    double sum = 0.0;
    for (std::size_t k = 0; k < per_threshold; ++k)
      sum += weights[t * per_threshold + k];
    out[t] = sum;
    total += sum;
  }
  for (double& p : out)
    p /= total;
}

void PsiStaircase::choose_next_level() {
  double best_entropy = std::numeric_limits<double>::infinity();
  for (std::size_t x = 0; x < levels_db_.size(); ++x) {
    const double* p_no = &p_no_[x * parameter_count_];
    double prob_no = 0.0;
    for (std::size_t j = 0; j < parameter_count_; ++j) {
      scratch_no_[j] = posterior_[j] * p_no[j];
      scratch_yes_[j] = posterior_[j] - scratch_no_[j];
      prob_no += scratch_no_[j];
    }
    const double prob_yes = 1.0 - prob_no;
    double expected = 0.0;
    if (prob_no > 0.0) {
      threshold_marginal(scratch_no_, marginal_);
      expected += prob_no * entropy(marginal_);
    }
    if (prob_yes > 0.0) {
      threshold_marginal(scratch_yes_, marginal_);
      expected += prob_yes * entropy(marginal_);
    }
    // Strictly smaller: ties keep the lowest level, the gentler distortion.
    if (expected < best_entropy) {
      best_entropy = expected;
      next_level_ = x;
    }
  }
}

void PsiStaircase::record(Answer answer) {
  const double* p_no = &p_no_[next_level_ * parameter_count_];
  double total = 0.0;
  for (std::size_t j = 0; j < parameter_count_; ++j) {
    posterior_[j] *= answer == Answer::no ? p_no[j] : 1.0 - p_no[j];
    total += posterior_[j];
  }
  for (double& p : posterior_)
    p /= total;
  ++trials_;
  no_answers_ += answer == Answer::no ? 1 : 0;
  if (trials_ >= config_.stop_trials) {
    finished_ = true;
  } else if (config_.stop_ci_width_db > 0.0) {
    const PsiEstimate e = estimate();
    finished_ = e.ci_high_db - e.ci_low_db <= config_.stop_ci_width_db;
  }
  if (!finished_)
    choose_next_level();
}

PsiEstimate PsiStaircase::estimate() const {
  std::vector<double> marginal(thresholds_db_.size());
  threshold_marginal(posterior_, marginal);
  PsiEstimate e;
  e.trials = trials_;
  for (std::size_t t = 0; t < marginal.size(); ++t)
    e.jnd_db += marginal[t] * thresholds_db_[t];
  double variance = 0.0;
  for (std::size_t t = 0; t < marginal.size(); ++t) {
    variance += marginal[t] * (thresholds_db_[t] - e.jnd_db) * (thresholds_db_[t] - e.jnd_db);
  }
  e.se_db = std::sqrt(variance);
  // Quantiles of the grid distribution, with the cumulative mass interpolated linearly
  // between grid points so that the interval shrinks smoothly.
  const double tail = 0.5 * (1.0 - config_.credible_mass);
  auto quantile = [&](double q) {
    double cumulative = 0.0;
    for (std::size_t t = 0; t < marginal.size(); ++t) {
      const double next = cumulative + marginal[t];
      if (next >= q) {
        if (t == 0)
          return thresholds_db_[0];
        const double fraction = marginal[t] > 0.0 ? (q - cumulative) / marginal[t] : 0.0;
        return thresholds_db_[t - 1] + fraction * (thresholds_db_[t] - thresholds_db_[t - 1]);
      }
      cumulative = next;
    }
    return thresholds_db_.back();
  };
  e.ci_low_db = quantile(tail);
  e.ci_high_db = quantile(1.0 - tail);
  if (trials_ > 0) {
    const std::size_t mode = static_cast<std::size_t>(
        std::max_element(marginal.begin(), marginal.end()) - marginal.begin());
    const bool all_no = no_answers_ == trials_, all_yes = no_answers_ == 0;
    if (all_no || (!all_yes && mode == 0)) {
      e.censoring = Censoring::below;
      e.bound_db = quantile(0.95);
    } else if (all_yes || mode + 1 == marginal.size()) {
      e.censoring = Censoring::above;
      e.bound_db = quantile(0.05);
    }
  }
  return e;
}

JndEstimate PsiEstimate::jnd() const {
  if (censoring == Censoring::none)
    return {jnd_db, se_db, trials, censoring};
  return {bound_db, std::numeric_limits<double>::quiet_NaN(), trials, censoring};
}

}  // namespace egoreach::calibration
