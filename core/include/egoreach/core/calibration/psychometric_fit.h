#pragma once
// Maximum-likelihood fit of the psychometric function (psychometric.h) to every trial of a
// run: threshold and spread free, guess and lapse rates fixed by the caller (20 to 200
// yes/no answers cannot pin them down; fixing them small is the usual choice). The
// threshold is parametrised as the level where P(no) = 0.5, so its standard error, from the
// inverse of the observed Fisher information (the Hessian of the negative log-likelihood at
// the optimum), is the standard error of the JND itself.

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
  PsychometricFunction function;  // threshold_db is the JND
  double threshold_se_db = 0.0;   // from the observed Fisher information; inf if flat
  bool spread_at_bound = false;   // the spread hit a bound: se then holds the spread fixed
  double negative_log_likelihood = 0.0;
  int trials = 0;

  JndEstimate jnd() const { return {function.threshold_db, threshold_se_db, trials}; }
};

// Errors: no trials, invalid options, or answers all "yes" / all "no" (the threshold then
// lies outside the levels presented and no likelihood maximum exists).
Result<PsychometricFit> fit_psychometric(std::span<const LevelAnswer> trials,
                                         const FitOptions& options);

}  // namespace egoreach::calibration
