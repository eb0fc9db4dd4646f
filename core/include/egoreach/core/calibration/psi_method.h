#pragma once
// The Bayesian adaptive psi-marginal method (Kontsevich & Tyler 1999; Prins 2013): a
// posterior over a grid of threshold x spread x lapse of the psychometric function
// (psychometric.h, threshold = the level where P(no) = 0.5), updated after each answer.
// The next level is the one whose answer minimises the expected entropy of the marginal
// posterior of the threshold (spread and lapse are nuisance parameters, marginalised), so
// trials go where they teach most about the JND. The JND is the posterior mean of the
// threshold, with its posterior standard deviation and a central credible interval.
// Deterministic: the same answers give the same levels.
// Censoring: when every answer is the same, or the marginal posterior of the threshold is
// highest on the first or last grid value (the answers put the JND at an end of the level
// range, or beyond it), the estimate reports the one-sided 95 % credible bound instead:
// the 95 % quantile, censored below, or the 5 % quantile, censored above.

#include <vector>

#include "egoreach/core/calibration/answer.h"
#include "egoreach/core/calibration/jnd_estimate.h"
#include "egoreach/core/result.h"

namespace egoreach::calibration {

struct PsiConfig {
  double min_db = 0.0;   // level range presented (|gamma| in dB) and prior range of the
  double max_db = 10.0;  // threshold (uniform prior on it)
  int level_count = 41;  // candidate levels, evenly spaced over [min_db, max_db]
  int threshold_count = 51;
  int spread_count = 9;  // log-spaced over [min_spread_db, max_spread_db] (log-uniform prior)
  double min_spread_db = 0.25;
  double max_spread_db = 4.0;
  std::vector<double> lapse_rates{0.0, 0.02, 0.05};  // equally likely a priori
  double guess_rate = 0.02;                          // P(no) at 0 dB, fixed
  int stop_trials = 40;                              // ends after this many trials (> 0)
  double stop_ci_width_db = 0.0;  // also ends when the credible interval is this narrow (0: off)
  double credible_mass = 0.95;    // mass of the credible interval
};

// Errors naming the field: an empty or inverted range, counts < 2, bad rates or mass.
Status validate(const PsiConfig& config);

struct PsiEstimate {
  double jnd_db = 0.0;     // posterior mean of the threshold (P(no) = 0.5), dB
  double se_db = 0.0;      // posterior standard deviation, dB
  double ci_low_db = 0.0;  // central credible interval of mass credible_mass, dB
  double ci_high_db = 0.0;
  int trials = 0;
  Censoring censoring = Censoring::none;
  double bound_db = 0.0;  // when censored: the one-sided 95 % credible bound, dB

  // The bound, with an NaN se, when censored.
  JndEstimate jnd() const;
};

class PsiStaircase {
 public:
  static Result<PsiStaircase> create(const PsiConfig& config);

  bool finished() const { return finished_; }
  // The level (|gamma| in dB) to present next.
  double current_level_db() const { return levels_db_[next_level_]; }
  // Records the answer to the trial at current_level_db(). Precondition: !finished().
  void record(Answer answer);
  PsiEstimate estimate() const;
  int trials() const { return trials_; }
  int no_answers() const { return no_answers_; }
  const PsiConfig& config() const { return config_; }

 private:
  explicit PsiStaircase(const PsiConfig& config);
  void choose_next_level();
  // Marginal of `weights` (over the parameter grid) on the threshold axis, normalised.
  void threshold_marginal(const std::vector<double>& weights, std::vector<double>& out) const;

  PsiConfig config_;
  std::vector<double> levels_db_;
  std::vector<double> thresholds_db_;
  std::vector<double> posterior_;  // over parameters, index (t * spreads + s) * lapses + l
  std::vector<double> p_no_;       // [level][parameter]: P(no | level, parameter)
  std::vector<double> scratch_no_, scratch_yes_, marginal_;
  std::size_t parameter_count_ = 0;
  std::size_t next_level_ = 0;
  int trials_ = 0;
  int no_answers_ = 0;
  bool finished_ = false;
};

}  // namespace egoreach::calibration
