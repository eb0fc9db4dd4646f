#pragma once
// The low-pass filter applied to a reach's positions before they are differentiated, so
// that tracking noise (a fraction of a millimetre at 90 Hz is amplified by 90 per
// derivative) does not create speed peaks, move the offset or dominate the jerk.
// A second-order Butterworth low-pass run forwards and then backwards over the samples
// (zero phase: no time shift of onset, offset or peaks), the standard treatment of motion
// capture before differentiation (Winter, "Biomechanics and Motor Control of Human
// Movement", 4th ed. 2009, section 3.4.4). The double pass squares the magnitude response,
// |H(f)|^2 = 1 / (1 + (f / cutoff)^4): -6 dB at the cut-off, flat to 4th order below it,
// so polynomial motion up to degree 3 passes unchanged. The default cut-off is Winter's
// 6 Hz for human movement: reaches of stroke patients (submovements of 0.3 s and longer)
// keep their shape (SPARC within 0.003, LDLJ within 0.1, movement time within a sample, in
// the median over test_reach_metrics's random reaches at 90 Hz), while 1 mm of tracking
// noise leaves the speed peaks and the movement time as they were; at SPARC's own 10 Hz
// cut-off (Balasubramanian et al. 2015) that noise still lifts the resting speed above the
// onset threshold of a slow reach. The ends are
// extended by point reflection (the trajectory continues with its end velocity) over one
// period of the cut-off, and each pass starts in the steady state of the ramp through its
// first two samples, so motion at constant velocity at either end passes unchanged, with
// no start-up transient. Trajectories of fewer than 3 samples are returned as they are.
// Units: Hz, metres.

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "egoreach/core/metrics/trajectory.h"
#include "egoreach/core/result.h"

namespace egoreach::metrics {

struct PositionFilter {
  double cutoff_hz = 6.0;  // 0: no filter (positions used as tracked)
};

// "zero-phase 2nd-order Butterworth low-pass at 6 Hz (forwards and backwards)"
std::string describe(const PositionFilter& filter);

// The filtered positions, one per sample of `trajectory`. Errors: a negative or non-finite
// cut-off, or one at or above 0.45 x the sample rate (the design needs it well below the
// Nyquist frequency: resample or lower it).
Result<std::vector<glm::dvec3>> low_pass_positions(const UniformTrajectory& trajectory,
                                                   const PositionFilter& filter);

}  // namespace egoreach::metrics
