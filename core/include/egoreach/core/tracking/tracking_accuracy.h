#pragma once
// How far a reconstructed motion is from the motion it was reconstructed from, joint by
// joint: the distance between each joint's world positions frame by frame, summarised as
// mean, median, 95th percentile and maximum, after aligning the two in time (a solver that
// filters lags behind its input; the lag that minimises the mean error of the alignment
// joints is found and reported).
// Percentiles interpolate linearly between order statistics (numpy's default).
// Units: metres, frames; frame: world.

#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace egoreach::tracking {

struct ErrorStats {
  double mean_m = 0.0;
  double median_m = 0.0;
  double p95_m = 0.0;
  double max_m = 0.0;
  int samples = 0;
};

// The statistics of a set of errors (reordered in place). Empty: all zero.
ErrorStats summarise_errors(std::span<double> errors_m);
// The q-quantile (0 <= q <= 1) of sorted values, interpolating between neighbours.
double quantile_of_sorted(std::span<const double> sorted, double q);

// World positions of every joint, frame by frame.
struct JointTracks {
  int joint_count = 0;
  std::vector<glm::vec3> positions_m;  // frame-major: frame * joint_count + joint

  int frame_count() const {
    return joint_count > 0 ? static_cast<int>(positions_m.size()) / joint_count : 0;
  }
  glm::vec3 at(int frame, int joint) const { return positions_m[frame * joint_count + joint]; }
};

struct AccuracyReport {
  // Reconstructed frame f + lag_frames is compared with reference frame f.
  int lag_frames = 0;
  std::vector<ErrorStats> joints;  // per joint of the tracks
};

// Preconditions: both tracks have the same joints; alignment_joints index them; some
// overlap remains at every lag up to max_lag_frames.
AccuracyReport compare_tracks(const JointTracks& reference, const JointTracks& reconstructed,
                              std::span<const int> alignment_joints, int max_lag_frames);

// The errors of several joints pooled (e.g. both wrists), reconstructed frame f + lag_frames
// against reference frame f.
ErrorStats pooled_errors(const JointTracks& reference, const JointTracks& reconstructed,
                         int lag_frames, std::span<const int> joints);

}  // namespace egoreach::tracking
