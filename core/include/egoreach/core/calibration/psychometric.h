#pragma once
// The observer model shared by the fit, the Bayesian method and the simulated patient:
// the probability of answering "no" (a distortion was noticed) at a level x = |gamma| in dB,
// a cumulative Gaussian with guess and lapse rates,
//   P(no | x) = guess + (1 - guess - lapse) * Phi((x - threshold) / spread + z0),
//   z0 = Phi^-1((0.5 - guess) / (1 - guess - lapse)).
// The offset z0 puts `threshold` exactly where P(no) = 0.5, not at the inflection of Phi
// (which sits at P(no) = guess + (1 - guess - lapse) / 2 and differs when guess != lapse),
// so a fitted or posterior threshold is the JND as SPEC section 5 defines it.
// guess = P(no) with no distortion (a false alarm); lapse = P(yes) at a huge distortion.

#include "egoreach/core/result.h"

namespace egoreach::calibration {

struct PsychometricFunction {
  double threshold_db = 2.0;  // |gamma| (dB) where P(no) = 0.5
  double spread_db = 1.0;     // sigma of the cumulative Gaussian (dB, > 0): smaller = steeper
  double guess_rate = 0.02;   // in [0, 0.5)
  double lapse_rate = 0.02;   // in [0, 0.5)

  // P(no | level_db); level_db is |gamma| in dB.
  double probability_no(double level_db) const;
};

// Errors when a rate is outside [0, 0.5) (P(no) = 0.5 would not be reachable), the spread is
// not positive or a value is not finite.
Status validate(const PsychometricFunction& function);

// Standard normal cumulative distribution Phi(z).
double normal_cdf(double z);
// Phi^-1(p) for p in (0, 1); accurate to about 1e-12.
double inverse_normal_cdf(double p);
// z0 above: the argument of Phi at which P(no) = 0.5 for these rates.
double half_point_offset(double guess_rate, double lapse_rate);

}  // namespace egoreach::calibration
