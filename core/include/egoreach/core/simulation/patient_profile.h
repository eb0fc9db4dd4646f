#pragma once
// How a simulated patient moves and perceives: the synthetic reaching model's parameters
// (minimum-jerk submovements, noise, the affected side's reduced range and speed, trunk
// compensation) and the detection thresholds it answers the question with.
// Units: seconds, metres, radians, dB.

#include <cstdint>

#include "egoreach/core/calibration/psychometric.h"
#include "egoreach/core/result.h"
#include "egoreach/core/task/thesis_targets.h"

namespace egoreach::simulation {

enum class AffectedSide { kNone, kLeft, kRight };

struct PatientProfile {
  task::Handedness handedness = task::Handedness::kRight;  // the reaching hand
  AffectedSide affected = AffectedSide::kNone;
  // The affected arm's reach (shoulder to palm), as a fraction of its straight arm length:
  // a target beyond it makes the trunk lean forward.
  double affected_range_fraction = 0.75;
  double affected_speed_factor = 0.6;  // movement-time divisor: < 1 is slower
  // Primary submovement duration for a reach of distance D: base + per_m * D (a Fitts-like
  // linear law), before the speed factor.
  double movement_time_base_s = 0.35;
  double movement_time_per_m_s = 1.0;
  double reaction_time_s = 0.3;  // mean; uniform jitter +- reaction_jitter_s
  double reaction_jitter_s = 0.05;
  double affected_reaction_factor = 1.3;  // reaction time multiplier on the affected side
  // The primary submovement covers a uniform fraction in [min, max] of the distance; a
  // corrective submovement, starting at 60-80 % of the primary, covers the rest.
  double primary_fraction_min = 0.85;
  double primary_fraction_max = 0.95;
  double endpoint_noise_m = 0.004;  // std per axis of each reach's end point (x2 affected)
  double tracking_noise_m = 0.0;    // std per axis of per-frame jitter of the tracked hand
  double max_trunk_lean_rad = 0.5;
  // Detection of the distortion, by sign of the gain (|gamma| in dB).
  calibration::PsychometricFunction amplification_detection{};
  calibration::PsychometricFunction hindrance_detection{};
  double criterion_bias_db = 0.0;
  std::uint64_t seed = 1;
};

// Errors naming the field: fractions outside (0, 1], non-positive times, negative noise,
// invalid psychometric functions.
Status validate(const PatientProfile& profile);

}  // namespace egoreach::simulation
