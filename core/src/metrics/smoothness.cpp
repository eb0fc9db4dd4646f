#include "egoreach/core/metrics/smoothness.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include <glm/geometric.hpp>
#include <unsupported/Eigen/FFT>

namespace egoreach::metrics {

Result<double> sparc(std::span<const double> speed_m_per_s, double sample_rate_hz,
                     const SparcParams& params) {
  if (speed_m_per_s.size() < 2)
    return make_error("SPARC needs at least 2 speed samples");
  if (!(sample_rate_hz > 0.0) || !(params.cutoff_hz > 0.0) || params.pad_level < 0 ||
      params.pad_level > 8 ||
      !(params.amplitude_threshold > 0.0 && params.amplitude_threshold < 1.0))
    return make_error(
        "SPARC: sample rate and cut-off must be positive, pad level in [0, 8], "
        "amplitude threshold in (0, 1)");
  const int log2_n =
      static_cast<int>(std::ceil(std::log2(static_cast<double>(speed_m_per_s.size()))));
  const std::size_t nfft = std::size_t{1} << (log2_n + params.pad_level);
  std::vector<double> padded(nfft, 0.0);
  std::copy(speed_m_per_s.begin(), speed_m_per_s.end(), padded.begin());
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, padded);

  const double df = sample_rate_hz / static_cast<double>(nfft);
  // Bins from 0 Hz up to the cut-off (inclusive), as Balasubramanian's f <= fc.
  const auto bins = std::min(
      nfft / 2 + 1, static_cast<std::size_t>(std::floor(params.cutoff_hz / df + 1e-9)) + 1);
  std::vector<double> magnitude(bins);
  double max_magnitude = 0.0;
  for (std::size_t k = 0; k < nfft; ++k) {
    const double m = std::abs(spectrum[k]);
    max_magnitude = std::max(max_magnitude, m);
    if (k < bins)
      magnitude[k] = m;
  }
  if (!(max_magnitude > 0.0))
    return make_error("SPARC of a zero speed profile is undefined");
  for (double& m : magnitude)
    m /= max_magnitude;
  // Trim to the band between the first and last bins at or above the threshold.
  std::size_t lo = 0, hi = 0;
  bool any = false;
  for (std::size_t k = 0; k < bins; ++k) {
    if (magnitude[k] >= params.amplitude_threshold) {
      if (!any)
        lo = k;
      hi = k;
      any = true;
    }
  }
  if (!any || hi == lo)
    return 0.0;  // a single bin: no arc at all
  const double band_hz = static_cast<double>(hi - lo) * df;
  double length = 0.0;
  for (std::size_t k = lo + 1; k <= hi; ++k) {
    const double dx = df / band_hz;
    const double dy = magnitude[k] - magnitude[k - 1];
    length += std::sqrt(dx * dx + dy * dy);
  }
  return -length;
}

Result<double> log_dimensionless_jerk(std::span<const glm::dvec3> velocity_m_per_s,
                                      double sample_interval_s, std::size_t first,
                                      std::size_t last) {
  const std::size_t n = velocity_m_per_s.size();
  if (n < 3 || last >= n || first + 2 > last)
    return make_error("log dimensionless jerk needs a reach of at least 3 samples");
  if (!(sample_interval_s > 0.0))
    return make_error("log dimensionless jerk: the sample interval must be positive");
  const auto& v = velocity_m_per_s;
  const double dt2 = sample_interval_s * sample_interval_s;
  // d^2 v / dt^2 by the central second difference; one-sided at the recording's ends.
  const auto jerk = [&](std::size_t i) {
    const std::size_t c = std::clamp<std::size_t>(i, 1, n - 2);
    return (v[c + 1] - 2.0 * v[c] + v[c - 1]) / dt2;
  };
  double integral = 0.0;
  double peak_speed = 0.0;
  double previous = 0.0;
  for (std::size_t i = first; i <= last; ++i) {
    const glm::dvec3 j = jerk(i);
    const double squared = glm::dot(j, j);
    if (i > first)
      integral += 0.5 * (squared + previous) * sample_interval_s;  // trapezoid
    previous = squared;
    peak_speed = std::max(peak_speed, glm::length(v[i]));
  }
  if (!(peak_speed > 0.0))
    return make_error("log dimensionless jerk of a reach without movement is undefined");
  const double duration_s = static_cast<double>(last - first) * sample_interval_s;
  const double dimensionless =
      duration_s * duration_s * duration_s / (peak_speed * peak_speed) * integral;
  if (!(dimensionless > 0.0))
    return make_error("log dimensionless jerk: the jerk is zero (a constant-velocity movement)");
  return -std::log(dimensionless);
}

}  // namespace egoreach::metrics
