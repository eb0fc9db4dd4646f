#pragma once
// A tracked point's trajectory (a hand's palm centre, the trunk) as the metrics read it:
// timed positions, possibly irregular and with tracking dropouts (non-finite samples).
// Units: seconds, metres; frame: any fixed frame (world for the games), the same for the
// trajectory and every position compared with it. Double precision because the metrics
// differentiate it three times.

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

namespace egoreach::metrics {

struct TrajectorySample {
  double time_s = 0.0;
  glm::dvec3 position_m{0.0};
};

using Trajectory = std::vector<TrajectorySample>;

// The same trajectory on a uniform time grid: sample i is at start_time_s + i * interval_s.
struct UniformTrajectory {
  double start_time_s = 0.0;
  double interval_s = 0.0;
  std::vector<glm::dvec3> position_m;
  int dropped_samples = 0;     // input samples removed by the dropout rule
  double longest_gap_s = 0.0;  // longest interval between two valid input samples

  double time_at(std::size_t i) const { return start_time_s + static_cast<double>(i) * interval_s; }
  std::size_t size() const { return position_m.size(); }
};

}  // namespace egoreach::metrics
