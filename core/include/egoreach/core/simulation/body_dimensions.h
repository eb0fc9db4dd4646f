#pragma once
// A patient's body as a therapist measures it with a tape, or as read from a recording of
// the patient in the calibration pose: what the humanoid body builder needs to give the
// simulated (and displayed) body the patient's reach. Metres.
//  - stature_m: standing height;
//  - shoulder_width_m: between the two shoulder joints (acromion to acromion);
//  - upper_arm_m: shoulder joint to elbow; forearm_m: elbow to wrist.
// Bounds are exclusive and generous (adults and children, SPEC section 4): a value outside
// them is a typing error, not a patient.

#include <string>

#include "egoreach/core/result.h"
#include "egoreach/core/skeleton/pose.h"
#include "egoreach/core/skeleton/skeleton.h"

namespace egoreach::simulation {

inline constexpr double kMinStatureM = 0.5;
inline constexpr double kMaxStatureM = 2.5;
inline constexpr double kMinShoulderWidthM = 0.15;
inline constexpr double kMaxShoulderWidthM = 0.70;
inline constexpr double kMinUpperArmM = 0.10;
inline constexpr double kMaxUpperArmM = 0.55;
inline constexpr double kMinForearmM = 0.08;
inline constexpr double kMaxForearmM = 0.45;

struct BodyDimensions {
  double stature_m = 1.70;
  double shoulder_width_m = 0.26 * 1.70;
  double upper_arm_m = 0.186 * 1.70;
  double forearm_m = 0.146 * 1.70;
};

// Drillis & Contini's proportions of a standing height (the default humanoid's; its
// shoulder width, between the upper-arm joints, is 0.26 of it).
BodyDimensions proportional_body_dimensions(double stature_m);

// Errors name the field ("shoulder_width_m 0.9 m is outside 0.15..0.7 m").
Status check_body_dimensions(const BodyDimensions& body);

// Measured on a humanoid skeleton in `pose` (standing, as in a calibration pose): segment
// lengths from the skeleton's offsets, shoulder width between the upper-arm joints, and
// the stature from the head joint's height above the lowest foot joint (0.861 of the
// stature in the humanoid make_humanoid builds: the estimate a real recording gets is good
// to a few centimetres, the arm lengths are exact). Errors name the missing joint or the
// implausible value.
Result<BodyDimensions> measure_body_dimensions(const Skeleton& skeleton, const Pose& pose);

// A BVH recording of the patient in the calibration pose (its first frame). Errors name
// the file, and the line for a file the BVH reader refuses.
Result<BodyDimensions> read_body_dimensions_bvh(const std::string& path);

}  // namespace egoreach::simulation
