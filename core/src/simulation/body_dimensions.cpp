#include "egoreach/core/simulation/body_dimensions.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <glm/geometric.hpp>

#include "egoreach/core/motion/bvh.h"
#include "egoreach/core/skeleton/humanoid.h"

namespace egoreach::simulation {

namespace {

// The head joint's height above the ankle joint, as a fraction of the stature, in the
// humanoid the body builder makes (default_humanoid.cpp: head joint 0.87, ankle joint
// 0.53 - 0.03 - 0.245 - 0.246 = 0.009), so that a recording of it gives its stature back.
constexpr double kHeadAboveAnkleFraction = 0.87 - 0.009;

std::string metres(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

Status check_field(const char* name, double value, double low, double high) {
  if (std::isfinite(value) && value > low && value < high)
    return {};
  return make_error(std::string("field ") + name + " " + metres(value) + " m is outside " +
                    metres(low) + ".." + metres(high) + " m");
}

}  // namespace

BodyDimensions proportional_body_dimensions(double stature_m) {
  return {stature_m, 0.26 * stature_m, 0.186 * stature_m, 0.146 * stature_m};
}

Status check_body_dimensions(const BodyDimensions& b) {
  if (Status s = check_field("stature_m", b.stature_m, kMinStatureM, kMaxStatureM); !s)
    return s;
  if (Status s = check_field("shoulder_width_m", b.shoulder_width_m, kMinShoulderWidthM,
                             kMaxShoulderWidthM);
      !s)
    return s;
  if (Status s = check_field("upper_arm_m", b.upper_arm_m, kMinUpperArmM, kMaxUpperArmM); !s)
    return s;
  return check_field("forearm_m", b.forearm_m, kMinForearmM, kMaxForearmM);
}

Result<BodyDimensions> measure_body_dimensions(const Skeleton& skeleton, const Pose& pose) {
  auto map = map_humanoid(skeleton);
  if (!map)
    return Error{map.error()};
  const HumanoidMap& h = map.value();
  std::vector<RigidTransform> global(static_cast<std::size_t>(skeleton.joint_count()));
  compute_global_transforms(skeleton, pose, global);
  const auto at = [&](HumanoidJoint j) { return global[h[j]].translation_m; };
  const auto segment = [&](HumanoidJoint j) {
    return static_cast<double>(glm::length(skeleton.rest_offset_m(h[j])));
  };
  BodyDimensions b;
  b.shoulder_width_m =
      glm::length(at(HumanoidJoint::kLeftUpperArm) - at(HumanoidJoint::kRightUpperArm));
  // The mean of both sides: a calibration measures the patient, not a hemiparesis.
  b.upper_arm_m =
      0.5 * (segment(HumanoidJoint::kLeftLowerArm) + segment(HumanoidJoint::kRightLowerArm));
  b.forearm_m = 0.5 * (segment(HumanoidJoint::kLeftHand) + segment(HumanoidJoint::kRightHand));
  const float ankle_y = std::min(at(HumanoidJoint::kLeftFoot).y, at(HumanoidJoint::kRightFoot).y);
  b.stature_m = (at(HumanoidJoint::kHead).y - ankle_y) / kHeadAboveAnkleFraction;
  if (Status s = check_body_dimensions(b); !s)
    return make_error("calibration pose: " + s.error());
  return b;
}

Result<BodyDimensions> read_body_dimensions_bvh(const std::string& path) {
  auto motion = read_bvh_file(path);
  if (!motion)
    return Error{motion.error()};
  if (motion.value().frame_count < 1)
    return make_error(path + ": the recording has no frames");
  auto body = measure_body_dimensions(motion.value().skeleton, motion.value().pose_at(0));
  if (!body)
    return make_error(path + ": " + body.error());
  return body;
}

}  // namespace egoreach::simulation
