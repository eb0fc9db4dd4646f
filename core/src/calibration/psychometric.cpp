#include "egoreach/core/calibration/psychometric.h"

#include <cmath>
#include <numbers>
#include <string>

namespace egoreach::calibration {

double normal_cdf(double z) {
  return 0.5 * std::erfc(-z / std::numbers::sqrt2);
}

double inverse_normal_cdf(double p) {
  // Acklam's rational approximation (relative error 1.2e-9), then one Halley step on
  // Phi(z) - p, which brings it to about 1e-15.
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double kLow = 0.02425;
  double z = 0.0;
  if (p < kLow || p > 1.0 - kLow) {
    const double q = std::sqrt(-2.0 * std::log(p < kLow ? p : 1.0 - p));
    z = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
    if (p > 1.0 - kLow)
      z = -z;
  } else {
    const double q = p - 0.5;
    const double r = q * q;
    z = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  }
  const double e = normal_cdf(z) - p;
  const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * z * z);
  return z - u / (1.0 + 0.5 * z * u);
}

double half_point_offset(double guess_rate, double lapse_rate) {
  return inverse_normal_cdf((0.5 - guess_rate) / (1.0 - guess_rate - lapse_rate));
}

double PsychometricFunction::probability_no(double level_db) const {
  const double z0 = half_point_offset(guess_rate, lapse_rate);
  return guess_rate +
         (1.0 - guess_rate - lapse_rate) * normal_cdf((level_db - threshold_db) / spread_db + z0);
}

Status validate(const PsychometricFunction& function) {
  if (!std::isfinite(function.threshold_db))
    return make_error("threshold_db is not finite");
  if (!(function.spread_db > 0.0) || !std::isfinite(function.spread_db)) {
    return make_error("spread_db must be positive, got " + std::to_string(function.spread_db));
  }
  if (!(function.guess_rate >= 0.0 && function.guess_rate < 0.5)) {
    return make_error("guess_rate must be in [0, 0.5), got " + std::to_string(function.guess_rate));
  }
  if (!(function.lapse_rate >= 0.0 && function.lapse_rate < 0.5)) {
    return make_error("lapse_rate must be in [0, 0.5), got " + std::to_string(function.lapse_rate));
  }
  return {};
}

}  // namespace egoreach::calibration
