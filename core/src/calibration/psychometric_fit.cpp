#include "egoreach/core/calibration/psychometric_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace egoreach::calibration {

namespace {

// Answers pooled per distinct level: staircases revisit a few levels many times, so the
// likelihood is evaluated once per level.
struct LevelCounts {
  double level_db = 0.0;
  double no = 0.0;
  double yes = 0.0;
};

class NegativeLogLikelihood {
 public:
  NegativeLogLikelihood(std::vector<LevelCounts> counts, const FitOptions& options)
      : counts_(std::move(counts)),
        guess_(options.guess_rate),
        scale_(1.0 - options.guess_rate - options.lapse_rate),
        z0_(half_point_offset(options.guess_rate, options.lapse_rate)) {}

  // theta = (threshold_db, ln spread_db).
  double operator()(const Eigen::Vector2d& theta) const {
    const double spread = std::exp(theta[1]);
    double total = 0.0;
    for (const LevelCounts& c : counts_) {
      double p = guess_ + scale_ * normal_cdf((c.level_db - theta[0]) / spread + z0_);
      // Guards log(0) when guess or lapse is 0 and a level is far from the threshold.
      p = std::clamp(p, 1e-300, 1.0 - 1e-16);
      total -= c.no * std::log(p) + c.yes * std::log1p(-p);
    }
    return total;
  }

 private:
  std::vector<LevelCounts> counts_;
  double guess_;
  double scale_;
  double z0_;
};

constexpr double kDerivativeStep = 1e-4;

Eigen::Vector2d gradient(const NegativeLogLikelihood& f, const Eigen::Vector2d& x) {
  Eigen::Vector2d g;
  for (int i = 0; i < 2; ++i) {
    Eigen::Vector2d e = Eigen::Vector2d::Zero();
    e[i] = kDerivativeStep;
    g[i] = (f(x + e) - f(x - e)) / (2.0 * kDerivativeStep);
  }
  return g;
}

Eigen::Matrix2d hessian(const NegativeLogLikelihood& f, const Eigen::Vector2d& x) {
  const double h = kDerivativeStep;
  const Eigen::Vector2d e0(h, 0.0);
  const Eigen::Vector2d e1(0.0, h);
  const double fx = f(x);
  Eigen::Matrix2d m;
  m(0, 0) = (f(x + e0) - 2.0 * fx + f(x - e0)) / (h * h);
  m(1, 1) = (f(x + e1) - 2.0 * fx + f(x - e1)) / (h * h);
  m(0, 1) = (f(x + e0 + e1) - f(x + e0 - e1) - f(x - e0 + e1) + f(x - e0 - e1)) / (4.0 * h * h);
  m(1, 0) = m(0, 1);
  return m;
}

// min over ln(spread) in [lo, hi] of f(threshold, ln spread): a grid, then golden-section
// search around its best point. Returns (value, ln spread).
std::pair<double, double> profile(const NegativeLogLikelihood& f, double threshold, double lo,
                                  double hi) {
  constexpr int kGrid = 24;
  double best_x = lo;
  double best_value = std::numeric_limits<double>::infinity();
  for (int j = 0; j <= kGrid; ++j) {
    const double x = lo + (hi - lo) * j / kGrid;
    const double value = f(Eigen::Vector2d(threshold, x));
    if (value < best_value) {
      best_value = value;
      best_x = x;
    }
  }
  const double cell = (hi - lo) / kGrid;
  double a = std::max(lo, best_x - cell), b = std::min(hi, best_x + cell);
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int i = 0; i < 40; ++i) {
    const double c = b - ratio * (b - a), d = a + ratio * (b - a);
    if (f(Eigen::Vector2d(threshold, c)) < f(Eigen::Vector2d(threshold, d)))
      b = d;
    else
      a = c;
  }
  const double x = 0.5 * (a + b);
  const double value = f(Eigen::Vector2d(threshold, x));
  return value < best_value ? std::pair{value, x} : std::pair{best_value, best_x};
}

// The one-sided 95 % profile-likelihood bound, searched from the box edge `from` towards
// `to`: the first threshold whose profile exceeds `minimum` + chi2(1; 0.90) / 2, by a scan
// in 0.1 dB steps and bisection; `to` itself when the profile never rises that far.
// Returns (threshold, ln spread there).
std::pair<double, double> profile_bound(const NegativeLogLikelihood& f, double minimum, double from,
                                        double to, double lo, double hi) {
  constexpr double kRise = 2.7055434540954142 / 2.0;  // chi2(1) 90 % quantile / 2
  constexpr double kScanStep = 0.1;
  const double target = minimum + kRise;
  const double direction = to > from ? 1.0 : -1.0;
  const int steps = static_cast<int>(std::ceil(std::abs(to - from) / kScanStep));
  double inside = from;  // profile <= target here
  for (int k = 1; k <= steps; ++k) {
    const double t = k == steps ? to : from + direction * kScanStep * k;
    if (profile(f, t, lo, hi).first > target) {
      double outside = t;
      for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (inside + outside);
        (profile(f, mid, lo, hi).first > target ? outside : inside) = mid;
      }
      const double bound = 0.5 * (inside + outside);
      return {bound, profile(f, bound, lo, hi).second};
    }
    inside = t;
  }
  return {to, profile(f, to, lo, hi).second};
}

Status validate(const FitOptions& options) {
  if (!(options.guess_rate >= 0.0 && options.guess_rate < 0.5)) {
    return make_error("fit: guess rate must be in [0, 0.5)");
  }
  if (!(options.lapse_rate >= 0.0 && options.lapse_rate < 0.5)) {
    return make_error("fit: lapse rate must be in [0, 0.5)");
  }
  if (!(options.min_spread_db > 0.0) || !(options.max_spread_db > options.min_spread_db) ||
      !std::isfinite(options.max_spread_db)) {
    return make_error("fit: the spread bounds must satisfy 0 < min < max");
  }
  return {};
}

}  // namespace

Result<PsychometricFit> fit_psychometric(std::span<const LevelAnswer> trials,
                                         const FitOptions& options) {
  if (Status status = validate(options); !status)
    return make_error(status.error());
  if (trials.empty())
    return make_error("fit: no trials");

  std::map<double, LevelCounts> by_level;
  int no_count = 0;
  for (const LevelAnswer& trial : trials) {
    if (!std::isfinite(trial.level_db))
      return make_error("fit: a trial level is not finite");
    LevelCounts& c = by_level[trial.level_db];
    c.level_db = trial.level_db;
    if (trial.answer == Answer::no) {
      c.no += 1.0;
      ++no_count;
    } else {
      c.yes += 1.0;
    }
  }
  const int count = static_cast<int>(trials.size());
  std::vector<LevelCounts> counts;
  for (const auto& entry : by_level)
    counts.push_back(entry.second);
  const double lo_level = counts.front().level_db;
  const double hi_level = counts.back().level_db;
  // The threshold may lie a little outside the levels presented, not arbitrarily far: a
  // maximum on this box's edge means the data do not locate it (all answers "yes" or all
  // "no" put it there too).
  const double margin = std::max(hi_level - lo_level, 1.0);
  const Eigen::Vector2d lower(lo_level - margin, std::log(options.min_spread_db));
  const Eigen::Vector2d upper(hi_level + margin, std::log(options.max_spread_db));
  const NegativeLogLikelihood nll(std::move(counts), options);

  // A coarse grid first: the likelihood can have flat regions where Newton alone stalls.
  Eigen::Vector2d best = lower;
  double best_value = std::numeric_limits<double>::infinity();
  constexpr int kThresholdSteps = 60;
  constexpr int kSpreadSteps = 12;
  for (int i = 0; i <= kThresholdSteps; ++i) {
    for (int j = 0; j <= kSpreadSteps; ++j) {
      const Eigen::Vector2d theta(
          lower[0] + (upper[0] - lower[0]) * i / static_cast<double>(kThresholdSteps),
          lower[1] + (upper[1] - lower[1]) * j / static_cast<double>(kSpreadSteps));
      const double value = nll(theta);
      if (value < best_value) {
        best_value = value;
        best = theta;
      }
    }
  }

  // Levenberg-damped Newton, projected onto the box.
  double damping = 1e-3;
  for (int iteration = 0; iteration < 200 && damping < 1e10; ++iteration) {
    const Eigen::Vector2d g = gradient(nll, best);
    const Eigen::Matrix2d h = hessian(nll, best);
    const Eigen::Matrix2d damped = h + damping * Eigen::Matrix2d::Identity();
    const Eigen::Vector2d step = damped.ldlt().solve(-g);
    const Eigen::Vector2d candidate = step.cwiseMax(lower - best).cwiseMin(upper - best) + best;
    const double value = nll(candidate);
    if (value < best_value) {
      const double moved = (candidate - best).norm();
      best = candidate;
      best_value = value;
      damping = std::max(damping * 0.1, 1e-9);
      if (moved < 1e-10)
        break;
    } else {
      damping *= 10.0;
    }
  }

  // On an edge, or level with it: far from every level presented the likelihood is flat,
  // so the search may stop anywhere on that plateau.
  constexpr double kOnBound = 1e-6;
  constexpr double kLevel = 1e-9;
  PsychometricFit fit;
  fit.negative_log_likelihood = best_value;
  fit.trials = count;
  const double at_lower_edge = profile(nll, lower[0], lower[1], upper[1]).first;
  const double at_upper_edge = profile(nll, upper[0], lower[1], upper[1]).first;
  const bool all_same = no_count == 0 || no_count == count;
  const bool at_lower = all_same ? no_count == count
                                 : best[0] - lower[0] < kOnBound ||
                                       at_lower_edge <= best_value + kLevel * (1.0 + best_value);
  const bool at_upper = all_same ? no_count == 0
                                 : upper[0] - best[0] < kOnBound ||
                                       at_upper_edge <= best_value + kLevel * (1.0 + best_value);
  if (at_lower || at_upper) {
    const double from = at_lower ? lower[0] : upper[0];
    const double to = at_lower ? upper[0] : lower[0];
    const double minimum = std::min(best_value, at_lower ? at_lower_edge : at_upper_edge);
    const auto [bound, log_spread] = profile_bound(nll, minimum, from, to, lower[1], upper[1]);
    fit.function = {bound, std::exp(log_spread), options.guess_rate, options.lapse_rate};
    fit.threshold_se_db = std::numeric_limits<double>::quiet_NaN();
    fit.censoring = at_lower ? Censoring::below : Censoring::above;
    return fit;
  }

  fit.function = {best[0], std::exp(best[1]), options.guess_rate, options.lapse_rate};
  fit.spread_at_bound = best[1] - lower[1] < kOnBound || upper[1] - best[1] < kOnBound;
  const Eigen::Matrix2d information = hessian(nll, best);
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  if (fit.spread_at_bound) {
    fit.threshold_se_db = information(0, 0) > 0.0 ? 1.0 / std::sqrt(information(0, 0)) : kInfinity;
  } else {
    const Eigen::LDLT<Eigen::Matrix2d> ldlt(information);
    const bool positive = ldlt.isPositive() && information.determinant() > 0.0;
    const double variance = positive ? information.inverse()(0, 0) : -1.0;
    fit.threshold_se_db = variance > 0.0 ? std::sqrt(variance) : kInfinity;
  }
  return fit;
}

}  // namespace egoreach::calibration
