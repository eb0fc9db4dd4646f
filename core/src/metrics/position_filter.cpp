#include "egoreach/core/metrics/position_filter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <numbers>

namespace egoreach::metrics {
namespace {

// One second-order section, transposed direct form II (a0 = 1).
struct Biquad {
  double b0, b1, b2, a1, a2;

  // Butterworth low-pass by the bilinear transform, the cut-off prewarped.
  static Biquad butterworth_low_pass(double cutoff_hz, double sample_rate_hz) {
    const double k = std::tan(std::numbers::pi * cutoff_hz / sample_rate_hz);
    const double norm = 1.0 / (1.0 + std::numbers::sqrt2 * k + k * k);
    const double b0 = k * k * norm;
    return {b0, 2.0 * b0, b0, 2.0 * (k * k - 1.0) * norm,
            (1.0 - std::numbers::sqrt2 * k + k * k) * norm};
  }

  // Filters [first, last) in place (at least 2 elements), starting in the steady state of
  // the ramp through its first two elements, so that a line passes without a transient.
  template <typename It>
  void run(It first, It last) const {
    const glm::dvec3 x0 = *first;
    const glm::dvec3 slope = *std::next(first) - x0;
    // A ramp x0 + slope n comes out as x0 + slope (n - delay): the DC gain is 1 and
    // `delay` the group delay at 0 Hz. The states that give y[0] and y[1] of that output:
    const double delay = (b1 + 2.0 * b2) / (b0 + b1 + b2) - (a1 + 2.0 * a2) / (1.0 + a1 + a2);
    const glm::dvec3 y0 = x0 - delay * slope;
    glm::dvec3 z1 = y0 - b0 * x0;
    glm::dvec3 z2 = y0 + slope - b0 * (x0 + slope) - b1 * x0 + a1 * y0;
    for (It it = first; it != last; ++it) {
      const glm::dvec3 x = *it;
      const glm::dvec3 y = b0 * x + z1;
      z1 = b1 * x - a1 * y + z2;
      z2 = b2 * x - a2 * y;
      *it = y;
    }
  }
};

}  // namespace

std::string describe(const PositionFilter& filter) {
  if (filter.cutoff_hz == 0.0)
    return "no filter: positions as tracked";
  char text[128];
  std::snprintf(text, sizeof text,
                "zero-phase 2nd-order Butterworth low-pass at %g Hz (forwards and backwards)",
                filter.cutoff_hz);
  return text;
}

Result<std::vector<glm::dvec3>> low_pass_positions(const UniformTrajectory& trajectory,
                                                   const PositionFilter& filter) {
  if (!(filter.cutoff_hz >= 0.0) || !std::isfinite(filter.cutoff_hz))
    return make_error("position filter: the cut-off must be a finite frequency >= 0 Hz");
  const std::vector<glm::dvec3>& p = trajectory.position_m;
  if (filter.cutoff_hz == 0.0 || p.size() < 3)
    return p;
  const double rate_hz = 1.0 / trajectory.interval_s;
  if (filter.cutoff_hz >= 0.45 * rate_hz) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "position filter: the cut-off %g Hz is too close to the sample rate %g Hz "
                  "(at most 0.45 x the rate)",
                  filter.cutoff_hz, rate_hz);
    return make_error(text);
  }
  const std::size_t n = p.size();
  const auto pad = std::min(n - 1, static_cast<std::size_t>(std::ceil(rate_hz / filter.cutoff_hz)));
  std::vector<glm::dvec3> extended(n + 2 * pad);
  for (std::size_t k = 0; k < pad; ++k) {
    extended[k] = 2.0 * p.front() - p[pad - k];
    extended[pad + n + k] = 2.0 * p.back() - p[n - 2 - k];
  }
  std::copy(p.begin(), p.end(), extended.begin() + static_cast<long>(pad));
  const Biquad section = Biquad::butterworth_low_pass(filter.cutoff_hz, rate_hz);
  section.run(extended.begin(), extended.end());
  section.run(extended.rbegin(), extended.rend());
  return std::vector<glm::dvec3>(extended.begin() + static_cast<long>(pad),
                                 extended.begin() + static_cast<long>(pad + n));
}

}  // namespace egoreach::metrics
