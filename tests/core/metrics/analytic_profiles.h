#pragma once
// Analytic reaching profiles written independently of the code under test, so that the
// metrics tests compare against closed forms (Flash & Hogan 1985's minimum-jerk reach).

#include <algorithm>
#include <cmath>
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

}  // namespace egoreach::test
