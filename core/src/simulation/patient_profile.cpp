#include "egoreach/core/simulation/patient_profile.h"

#include <cmath>

namespace egoreach::simulation {
namespace {
bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}
bool non_negative(double v) {
  return std::isfinite(v) && v >= 0.0;
}
bool fraction(double v) {
  return std::isfinite(v) && v > 0.0 && v <= 1.0;
}
}  // namespace

Status validate(const PatientProfile& p) {
  if (!fraction(p.affected_range_fraction))
    return make_error("patient profile: affected_range_fraction must be in (0, 1]");
  if (!positive(p.affected_speed_factor))
    return make_error("patient profile: affected_speed_factor must be positive");
  if (!positive(p.movement_time_base_s) || !non_negative(p.movement_time_per_m_s))
    return make_error(
        "patient profile: movement_time_base_s must be positive and "
        "movement_time_per_m_s non-negative");
  if (!non_negative(p.reaction_time_s) || !non_negative(p.reaction_jitter_s) ||
      p.reaction_jitter_s > p.reaction_time_s || !positive(p.affected_reaction_factor))
    return make_error(
        "patient profile: reaction_time_s and reaction_jitter_s must be >= 0 with "
        "jitter <= time, affected_reaction_factor positive");
  if (!fraction(p.primary_fraction_min) || !fraction(p.primary_fraction_max) ||
      p.primary_fraction_min > p.primary_fraction_max)
    return make_error(
        "patient profile: primary_fraction_min <= primary_fraction_max, both in "
        "(0, 1]");
  if (!non_negative(p.endpoint_noise_m) || !non_negative(p.tracking_noise_m))
    return make_error("patient profile: endpoint_noise_m and tracking_noise_m must be >= 0");
  if (!non_negative(p.max_trunk_lean_rad) || p.max_trunk_lean_rad > 1.2)
    return make_error("patient profile: max_trunk_lean_rad must be in [0, 1.2]");
  if (Status s = calibration::validate(p.amplification_detection); !s)
    return make_error("patient profile: amplification_detection: " + s.error());
  if (Status s = calibration::validate(p.hindrance_detection); !s)
    return make_error("patient profile: hindrance_detection: " + s.error());
  if (!std::isfinite(p.criterion_bias_db))
    return make_error("patient profile: criterion_bias_db must be finite");
  return {};
}

}  // namespace egoreach::simulation
