#pragma once
// The documented treatment of tracking dropouts before any metric is computed:
//  1. a sample with a non-finite time or position is a dropout and is removed;
//  2. a sample whose time is not later than the previous valid sample's is removed too
//     (duplicated or out-of-order tracker frames);
//  3. the valid samples are resampled on a uniform grid whose interval is the median interval
//     of the valid samples, by linear interpolation, so gaps up to max_gap_s are bridged by
//     straight segments at constant speed;
//  4. a gap longer than max_gap_s is not bridged: the trajectory is refused with an error
//     naming the gap, since speed peaks, SPARC and jerk across it would be invented.
//  5. a grid of more than kMaxGridSamplesPerValidSample samples per valid sample (a median
//     interval far below the others) is refused too: most of it would be invented.
// Units: seconds, metres.

#include <span>

#include "egoreach/core/metrics/trajectory.h"
#include "egoreach/core/result.h"

namespace egoreach::metrics {

inline constexpr double kMaxGridSamplesPerValidSample = 8.0;

struct DropoutRule {
  double max_gap_s = 0.1;  // longest interval between valid samples that is interpolated
  int min_valid_samples = 8;
};

// Errors: fewer than min_valid_samples valid samples, a gap longer than max_gap_s (giving
// its start and end times), a non-positive max_gap_s.
Result<UniformTrajectory> resample_uniform(std::span<const TrajectorySample> trajectory,
                                           const DropoutRule& rule);

}  // namespace egoreach::metrics
