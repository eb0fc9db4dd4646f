#pragma once
// Maximum-likelihood fit of the psychometric function (psychometric.h) to every trial of a
// run: threshold and spread free, guess and lapse rates fixed by the caller (20 to 200
// yes/no answers cannot pin them down; fixing them small is the usual choice). The
// threshold is parametrised as the level where P(no) = 0.5, so its standard error, from the
// inverse of the observed Fisher information (the Hessian of the negative log-likelihood at
// the optimum), is the standard error of the JND itself.
//
// Censoring: when every answer is the same, or the likelihood is highest on an edge of the
// threshold's search box (the levels presented +- max(their range, 1 dB)), the answers do
// not locate the threshold but still bound it. The fit then reports the one-sided 95 %
// profile-likelihood bound: the threshold, moving from that edge towards the data, at which
// the negative log-likelihood minimised over the spread rises by chi2(1; 0.90) / 2 = 1.353
// above its minimum (Venzon & Moolgavkar 1988), flagged Censoring::below (the lower edge:
// "the JND is below this bound") or Censoring::above, with an NaN standard error.

#include <span>

#include "egoreach/core/calibration/answer.h"
#include "egoreach/core/calibration/jnd_estimate.h"
#include "egoreach/core/calibration/psychometric.h"
#include "egoreach/core/result.h"

namespace egoreach::calibration {

struct LevelAnswer {
  double level_db = 0.0;  // |gamma| presented, dB
  Answer answer = Answer::yes;
};

struct FitOptions {
  double guess_rate = 0.02;     // P(no) at 0 dB, fixed
  double lapse_rate = 0.02;     // P(yes) at a huge distortion, fixed
  double min_spread_db = 0.1;   // bounds of the spread: perfectly separated answers would
  double max_spread_db = 10.0;  // otherwise drive it to 0 (a step) or to infinity
};

struct PsychometricFit {
  // threshold_db is the JND; when censored, the bound, with the spread that fits best there.
  PsychometricFunction function;
  double threshold_se_db = 0.0;  // from the observed Fisher information; inf if flat; NaN
                                 // when censored
  bool spread_at_bound = false;  // the spread hit a bound: se then holds the spread fixed
  Censoring censoring = Censoring::none;
  double negative_log_likelihood = 0.0;  // at the optimum (the box edge when censored)
  int trials = 0;

  JndEstimate jnd() const { return {function.threshold_db, threshold_se_db, trials, censoring}; }
};

// Errors: no trials, invalid options or a non-finite level. Answers that do not locate the
// threshold give a censored fit, not an error.
Result<PsychometricFit> fit_psychometric(std::span<const LevelAnswer> trials,
                                         const FitOptions& options);

}  // namespace egoreach::calibration
