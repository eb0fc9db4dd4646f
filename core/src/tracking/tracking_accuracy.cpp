#include "egoreach/core/tracking/tracking_accuracy.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace egoreach::tracking {
namespace {

// The frames of the reference compared at a lag: f with f + lag inside both tracks.
struct Overlap {
  int first = 0;
  int end = 0;
};

Overlap overlap_at(int lag, int reference_frames, int reconstructed_frames) {
  return {std::max(0, -lag), std::min(reference_frames, reconstructed_frames - lag)};
}

}  // namespace

double quantile_of_sorted(std::span<const double> sorted, double q) {
  assert(!sorted.empty() && q >= 0.0 && q <= 1.0);
  const double position = q * static_cast<double>(sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

ErrorStats summarise_errors(std::span<double> errors_m) {
  ErrorStats stats;
  stats.samples = static_cast<int>(errors_m.size());
  if (errors_m.empty())
    return stats;
  std::sort(errors_m.begin(), errors_m.end());
  double sum = 0.0;
  for (const double e : errors_m)
    sum += e;
  stats.mean_m = sum / static_cast<double>(errors_m.size());
  stats.median_m = quantile_of_sorted(errors_m, 0.5);
  stats.p95_m = quantile_of_sorted(errors_m, 0.95);
  stats.max_m = errors_m.back();
  return stats;
}

AccuracyReport compare_tracks(const JointTracks& reference, const JointTracks& reconstructed,
                              std::span<const int> alignment_joints, int max_lag_frames) {
  assert(reference.joint_count == reconstructed.joint_count);
  const int frames = reference.frame_count();
  const int other_frames = reconstructed.frame_count();
  AccuracyReport report;
  double best = std::numeric_limits<double>::infinity();
  for (int lag = -max_lag_frames; lag <= max_lag_frames; ++lag) {
    const Overlap overlap = overlap_at(lag, frames, other_frames);
    assert(overlap.end > overlap.first);
    double sum = 0.0;
    for (int f = overlap.first; f < overlap.end; ++f) {
      for (const int joint : alignment_joints)
        sum += glm::distance(reference.at(f, joint), reconstructed.at(f + lag, joint));
    }
    const double mean = sum / static_cast<double>(overlap.end - overlap.first);
    // Ties go to the smallest lag in magnitude.
    if (mean < best - 1e-12 ||
        (std::abs(mean - best) <= 1e-12 && std::abs(lag) < std::abs(report.lag_frames))) {
      best = mean;
      report.lag_frames = lag;
    }
  }
  report.joints.resize(reference.joint_count);
  for (int joint = 0; joint < reference.joint_count; ++joint) {
    const int one[] = {joint};
    report.joints[joint] = pooled_errors(reference, reconstructed, report.lag_frames, one);
  }
  return report;
}

ErrorStats pooled_errors(const JointTracks& reference, const JointTracks& reconstructed,
                         int lag_frames, std::span<const int> joints) {
  assert(reference.joint_count == reconstructed.joint_count);
  const Overlap overlap =
      overlap_at(lag_frames, reference.frame_count(), reconstructed.frame_count());
  std::vector<double> errors;
  errors.reserve(static_cast<std::size_t>(std::max(0, overlap.end - overlap.first)) *
                 joints.size());
  for (const int joint : joints) {
    for (int f = overlap.first; f < overlap.end; ++f)
      errors.push_back(
          glm::distance(reference.at(f, joint), reconstructed.at(f + lag_frames, joint)));
  }
  return summarise_errors(errors);
}

}  // namespace egoreach::tracking
