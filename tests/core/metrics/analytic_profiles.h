#pragma once
// Analytic reaching profiles written independently of the code under test, so that the
// metrics tests compare against closed forms (Flash & Hogan 1985's minimum-jerk reach) and
// a quadrature SPARC.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "egoreach/core/metrics/trajectory.h"

namespace egoreach::test {

// One minimum-jerk submovement: distance D along `direction` in T seconds from start_s.
struct MinJerk {
  double start_s = 0.0;
  double duration_s = 1.0;
  double distance_m = 0.1;
  glm::dvec3 direction{1.0, 0.0, 0.0};

  double tau(double t) const { return std::clamp((t - start_s) / duration_s, 0.0, 1.0); }
  // x = D (10 tau^3 - 15 tau^4 + 6 tau^5)
  double position(double t) const {
    const double u = tau(t);
    return distance_m * u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
  }
  // v = D / T (30 tau^2 - 60 tau^3 + 30 tau^4), zero outside the movement
  double speed(double t) const {
    if (t <= start_s || t >= start_s + duration_s)
      return 0.0;
    const double u = tau(t);
    return distance_m / duration_s * 30.0 * u * u * (1.0 - u) * (1.0 - u);
  }
  // jerk = D / T^3 (60 - 360 tau + 360 tau^2) inside the movement
  double jerk(double t) const {
    if (t < start_s || t > start_s + duration_s)
      return 0.0;
    const double u = tau(t);
    return distance_m / (duration_s * duration_s * duration_s) * (60.0 - 360.0 * u + 360.0 * u * u);
  }
};

// A sum of submovements sampled every dt from t0 to t1 (inclusive), starting at origin.
inline metrics::Trajectory sample(const std::vector<MinJerk>& parts, double t0, double t1,
                                  double dt, glm::dvec3 origin = glm::dvec3(0.0)) {
  metrics::Trajectory out;
  const int n = static_cast<int>(std::llround((t1 - t0) / dt));
  for (int i = 0; i <= n; ++i) {
    const double t = t0 + i * dt;
    glm::dvec3 p = origin;
    for (const MinJerk& m : parts)
      p += m.position(t) * m.direction;
    out.push_back({t, p});
  }
  return out;
}

// Composite Simpson rule on [a, b] with n (even) intervals.
template <typename F>
double simpson(F f, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i)
    sum += f(a + i * h) * (i % 2 == 1 ? 4.0 : 2.0);
  return sum * h / 3.0;
}

// Where a minimum-jerk submovement's speed is `fraction` of its own peak, as tau in
// [0, 1/2]: 16 tau^2 (1 - tau)^2 = fraction (speed / peak = 16 tau^2 (1 - tau)^2).
inline double rise_to_fraction(double fraction) {
  return (1.0 - std::sqrt(1.0 - std::sqrt(fraction))) / 2.0;
}

// SPARC of a continuous speed profile v on [a, b], computed from its Fourier transform
// V(f) = integral v(t) exp(-2 pi i f t) dt (Simpson, 4000 intervals) on a 0.002 Hz grid up
// to fc, normalised by V(0) (the maximum for a non-negative v), trimmed to the first..last
// frequency with |V| >= threshold, arc length with frequency divided by the band width
// (Balasubramanian et al. 2015), without any FFT.
template <typename F>
double reference_sparc(F v, double a, double b, double fc = 10.0, double threshold = 0.05) {
  const double df = 0.002;
  std::vector<double> magnitude;
  for (double f = 0.0; f <= fc + 1e-12; f += df) {
    const double w = 2.0 * std::numbers::pi * f;
    const double re = simpson([&](double t) { return v(t) * std::cos(w * t); }, a, b, 4000);
    const double im = simpson([&](double t) { return v(t) * std::sin(w * t); }, a, b, 4000);
    magnitude.push_back(std::hypot(re, im));
  }
  const double m0 = magnitude[0];
  for (double& m : magnitude)
    m /= m0;
  std::size_t lo = magnitude.size(), hi = 0;
  for (std::size_t k = 0; k < magnitude.size(); ++k) {
    if (magnitude[k] >= threshold) {
      lo = std::min(lo, k);
      hi = k;
    }
  }
  const double band = static_cast<double>(hi - lo) * df;
  double length = 0.0;
  for (std::size_t k = lo + 1; k <= hi; ++k)
    length += std::hypot(df / band, magnitude[k] - magnitude[k - 1]);
  return -length;
}

}  // namespace egoreach::test
