#include "egoreach/core/metrics/reach_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>

namespace egoreach::metrics {
namespace {

// Central differences inside, one-sided at the ends.
std::vector<glm::dvec3> differentiate(const std::vector<glm::dvec3>& p, double dt) {
  const std::size_t n = p.size();
  std::vector<glm::dvec3> velocity(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1;
    const std::size_t b = i + 1 == n ? n - 1 : i + 1;
    velocity[i] = (p[b] - p[a]) / (static_cast<double>(b - a) * dt);
  }
  return velocity;
}

bool finite(const glm::dvec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// Largest distance of the trunk from where it was at onset, over [onset, offset]; empty when
// no valid trunk sample falls in the reach.
std::optional<double> trunk_displacement(std::span<const TrajectorySample> trunk, double onset_s,
                                         double offset_s) {
  const TrajectorySample* reference = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (const TrajectorySample& s : trunk) {
    if (!std::isfinite(s.time_s) || !finite(s.position_m))
      continue;
    if (std::abs(s.time_s - onset_s) < best) {
      best = std::abs(s.time_s - onset_s);
      reference = &s;
    }
  }
  if (reference == nullptr)
    return std::nullopt;
  std::optional<double> largest;
  for (const TrajectorySample& s : trunk) {
    if (!std::isfinite(s.time_s) || !finite(s.position_m) || s.time_s < onset_s ||
        s.time_s > offset_s)
      continue;
    largest = std::max(largest.value_or(0.0), glm::distance(s.position_m, reference->position_m));
  }
  return largest;
}

}  // namespace

Result<ReachMetrics> compute_reach_metrics(std::span<const TrajectorySample> hand,
                                           const ReachContext& context,
                                           const MetricsOptions& options) {
  auto resampled = resample_uniform(hand, options.dropouts);
  if (!resampled)
    return Error{resampled.error()};
  const UniformTrajectory& u = resampled.value();
  auto filtered = low_pass_positions(u, options.filter);
  if (!filtered)
    return Error{filtered.error()};
  const std::vector<glm::dvec3>& position = filtered.value();
  const std::vector<glm::dvec3> velocity = differentiate(position, u.interval_s);
  std::vector<double> speed(velocity.size());
  std::transform(velocity.begin(), velocity.end(), speed.begin(),
                 [](const glm::dvec3& v) { return glm::length(v); });
  auto window_result = find_movement(speed, u.interval_s, options.movement);
  if (!window_result)
    return Error{window_result.error()};
  const MovementWindow w = window_result.value();
  if (w.offset < w.onset + 2)
    return make_error("the movement lasts fewer than 3 samples");

  ReachMetrics m;
  m.options = options;
  m.dropped_samples = u.dropped_samples;
  m.longest_gap_s = u.longest_gap_s;
  m.onset_time_s = u.time_at(w.onset);
  m.offset_time_s = u.time_at(w.offset);
  m.movement_time_s = m.offset_time_s - m.onset_time_s;
  m.peak_speed_m_per_s = speed[w.peak];
  if (context.go_time_s)
    m.reaction_time_s = m.onset_time_s - *context.go_time_s;

  const glm::dvec3 start = position[w.onset];
  const glm::dvec3 end = position[w.offset];
  for (std::size_t i = w.onset + 1; i <= w.offset; ++i)
    m.path_length_m += glm::distance(position[i], position[i - 1]);
  // Within a millimetre (tracking precision) the reach ended where it started.
  constexpr double kSamePlace_m = 1e-3;
  const double straight_m = glm::distance(start, end);
  if (!(straight_m > kSamePlace_m))
    return make_error(
        "the reach ends within 1 mm of where it started: path length ratio undefined");
  m.path_length_ratio = m.path_length_m / straight_m;

  const std::vector<std::size_t> peaks = find_speed_peaks(speed, w.onset, w.offset, options.peaks);
  m.speed_peaks = static_cast<int>(peaks.size());

  if (context.target_pos_m) {
    m.end_point_error_m = glm::distance(end, *context.target_pos_m);
    const glm::dvec3 initial = position[peaks.empty() ? w.peak : peaks.front()] - start;
    const glm::dvec3 wanted = *context.target_pos_m - start;
    if (glm::length(initial) > 0.0 && glm::length(wanted) > 0.0) {
      const double c = glm::dot(initial, wanted) / (glm::length(initial) * glm::length(wanted));
      m.initial_direction_error_rad = std::acos(std::clamp(c, -1.0, 1.0));
    }
  }
  if (!context.trunk.empty())
    m.trunk_displacement_m = trunk_displacement(context.trunk, m.onset_time_s, m.offset_time_s);

  const std::span<const double> reach_speed(speed.data() + w.onset, w.offset - w.onset + 1);
  auto sparc_value = sparc(reach_speed, 1.0 / u.interval_s, options.sparc);
  if (!sparc_value)
    return Error{sparc_value.error()};
  m.sparc = sparc_value.value();
  auto ldlj_value = log_dimensionless_jerk(velocity, u.interval_s, w.onset, w.offset);
  if (!ldlj_value)
    return Error{ldlj_value.error()};
  m.ldlj = ldlj_value.value();
  return m;
}

}  // namespace egoreach::metrics
