#pragma once
// The kinematic metrics of one reach (SPEC section 4: Kinarm's visually guided reaching set
// plus smoothness), computed on one trajectory: the real hand or the displayed hand.
// Every result carries the rules it was computed with (dropouts, position filter,
// onset/offset, peaks, SPARC), so stored data says how it was obtained. The positions are
// resampled (dropout_rule.h) and low-pass filtered (position_filter.h) before any
// derivative; path length, end point and directions use the filtered positions too.
// Units: seconds, metres, m/s, radians. Frame: the trajectory's, shared by the target and
// the trunk trajectory.

#include <optional>
#include <span>

#include "egoreach/core/metrics/dropout_rule.h"
#include "egoreach/core/metrics/movement_rule.h"
#include "egoreach/core/metrics/position_filter.h"
#include "egoreach/core/metrics/smoothness.h"
#include "egoreach/core/metrics/speed_peaks.h"
#include "egoreach/core/metrics/trajectory.h"
#include "egoreach/core/result.h"

namespace egoreach::metrics {

struct MetricsOptions {
  DropoutRule dropouts;
  PositionFilter filter;
  MovementRule movement;
  SpeedPeakRule peaks;
  SparcParams sparc;
};

// What the reach was for; each absent field leaves its metric empty.
struct ReachContext {
  std::optional<double> go_time_s;          // when the target was shown: reaction time
  std::optional<glm::dvec3> target_pos_m;   // end-point error, initial direction error
  std::span<const TrajectorySample> trunk;  // chest/trunk trajectory: trunk displacement
};

struct ReachMetrics {
  double onset_time_s = 0.0;
  double offset_time_s = 0.0;
  std::optional<double> reaction_time_s;  // onset - go time
  double movement_time_s = 0.0;           // offset - onset
  double peak_speed_m_per_s = 0.0;
  double path_length_m = 0.0;      // travelled from onset to offset
  double path_length_ratio = 0.0;  // path length / |position(offset) - position(onset)|
  int speed_peaks = 0;
  // Angle between (position at the first speed peak - onset position) and (target - onset).
  std::optional<double> initial_direction_error_rad;
  std::optional<double> end_point_error_m;     // |position(offset) - target|
  std::optional<double> trunk_displacement_m;  // largest trunk excursion from its onset position
  double sparc = 0.0;
  double ldlj = 0.0;
  int dropped_samples = 0;
  double longest_gap_s = 0.0;
  MetricsOptions options;  // the rules used
};

// The analysed window is the whole trajectory given: pass one reach (e.g. from the target's
// appearance to the next target's activation). Errors name the problem: too few samples,
// an unbridgeable dropout gap, a sample rate too low for the filter, no sustained
// movement, a straight path under 1 mm (the reach ends where it started).
Result<ReachMetrics> compute_reach_metrics(std::span<const TrajectorySample> hand,
                                           const ReachContext& context,
                                           const MetricsOptions& options = {});

}  // namespace egoreach::metrics
