#include "egoreach/core/metrics/dropout_rule.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace egoreach::metrics {
namespace {

bool finite(const TrajectorySample& s) {
  return std::isfinite(s.time_s) && std::isfinite(s.position_m.x) &&
         std::isfinite(s.position_m.y) && std::isfinite(s.position_m.z);
}

}  // namespace

Result<UniformTrajectory> resample_uniform(std::span<const TrajectorySample> trajectory,
                                           const DropoutRule& rule) {
  if (!(rule.max_gap_s > 0.0))
    return make_error("dropout rule: max_gap_s must be positive");
  std::vector<TrajectorySample> valid;
  valid.reserve(trajectory.size());
  for (const TrajectorySample& s : trajectory) {
    if (!finite(s))
      continue;
    if (!valid.empty() && s.time_s <= valid.back().time_s)
      continue;
    valid.push_back(s);
  }
  UniformTrajectory out;
  out.dropped_samples = static_cast<int>(trajectory.size() - valid.size());
  if (static_cast<int>(valid.size()) < std::max(rule.min_valid_samples, 2)) {
    return make_error("trajectory has " + std::to_string(valid.size()) +
                      " valid samples, at least " + std::to_string(rule.min_valid_samples) +
                      " are needed");
  }
  std::vector<double> intervals(valid.size() - 1);
  for (std::size_t i = 1; i < valid.size(); ++i) {
    intervals[i - 1] = valid[i].time_s - valid[i - 1].time_s;
    if (intervals[i - 1] > rule.max_gap_s) {
      return make_error("tracking gap of " + std::to_string(intervals[i - 1]) +
                        " s from t = " + std::to_string(valid[i - 1].time_s) +
                        " s to t = " + std::to_string(valid[i].time_s) + " s is longer than " +
                        std::to_string(rule.max_gap_s) + " s");
    }
  }
  out.longest_gap_s = *std::max_element(intervals.begin(), intervals.end());
  std::nth_element(intervals.begin(), intervals.begin() + static_cast<long>(intervals.size() / 2),
                   intervals.end());
  out.interval_s = intervals[intervals.size() / 2];
  out.start_time_s = valid.front().time_s;
  const double span_s = valid.back().time_s - valid.front().time_s;
  // The small tolerance keeps the last sample of an exactly uniform input.
  const double grid_samples = std::floor(span_s / out.interval_s + 1e-6) + 1.0;
  // A few dense samples set a tiny median interval for a long sparse trajectory: its grid
  // would be invented samples, and could exhaust memory.
  if (grid_samples > kMaxGridSamplesPerValidSample * static_cast<double>(valid.size())) {
    return make_error(
        "sampling too irregular to resample: a uniform grid at the median interval (" +
        std::to_string(out.interval_s) + " s) would hold more than " +
        std::to_string(static_cast<int>(kMaxGridSamplesPerValidSample)) +
        " samples per valid sample");
  }
  const auto count = static_cast<std::size_t>(grid_samples);
  out.position_m.resize(count);
  std::size_t j = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const double t = out.time_at(i);
    while (j + 2 < valid.size() && valid[j + 1].time_s < t)
      ++j;
    const TrajectorySample& a = valid[j];
    const TrajectorySample& b = valid[j + 1];
    const double u = std::clamp((t - a.time_s) / (b.time_s - a.time_s), 0.0, 1.0);
    out.position_m[i] = a.position_m + u * (b.position_m - a.position_m);
  }
  return out;
}

}  // namespace egoreach::metrics
