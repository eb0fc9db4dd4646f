#include "egoreach/core/simulation/default_humanoid.h"

#include <cassert>

#include <glm/gtc/constants.hpp>

namespace egoreach::simulation {

Skeleton make_default_humanoid(float height_m) {
  assert(height_m > 0.0f);
  return make_humanoid(proportional_body_dimensions(height_m));
}

Skeleton make_humanoid(const BodyDimensions& body) {
  assert(check_body_dimensions(body).ok());
  const auto h = static_cast<float>(body.stature_m);
  const auto upper_arm = static_cast<float>(body.upper_arm_m);
  const auto forearm = static_cast<float>(body.forearm_m);
  // The shoulder joint (clavicle) stays at 0.03 H from the midline; the upper-arm joint
  // sits at half the shoulder width.
  const float clavicle = 0.5f * static_cast<float>(body.shoulder_width_m) - 0.03f * h;
  Skeleton s;
  // Heights as fractions of H (Drillis & Contini): hip joint 0.53, shoulder 0.818, chin
  // 0.87; upper arm 0.186, forearm 0.146, thigh 0.245, shin 0.246, ankle height 0.039;
  // shoulder width 0.259, hip joint spacing 0.11.
  const JointIndex hips = s.add_joint("Hips", kNoJoint, {0.0f, 0.53f * h, 0.0f});
  const JointIndex spine = s.add_joint("Spine", hips, {0.0f, 0.06f * h, 0.0f});
  const JointIndex chest = s.add_joint("Chest", spine, {0.0f, 0.12f * h, 0.0f});
  const JointIndex neck = s.add_joint("Neck", chest, {0.0f, 0.11f * h, 0.0f});
  s.add_joint("Head", neck, {0.0f, 0.05f * h, 0.0f});
  for (const float side : {1.0f, -1.0f}) {  // +X is the patient's left
    const char* prefix = side > 0.0f ? "Left" : "Right";
    const auto name = [&](const char* part) { return std::string(prefix) + part; };
    const JointIndex shoulder =
        s.add_joint(name("Shoulder"), chest, {side * 0.03f * h, 0.10f * h, 0.0f});
    const JointIndex upper =
        s.add_joint(name("UpperArm"), shoulder, {side * clavicle, 0.008f * h, 0.0f});
    const JointIndex lower = s.add_joint(name("LowerArm"), upper, {0.0f, -upper_arm, 0.0f});
    const JointIndex hand = s.add_joint(name("Hand"), lower, {0.0f, -forearm, 0.0f});
    s.set_end_site(hand, {0.0f, -0.108f * h, 0.0f});
  }
  for (const float side : {1.0f, -1.0f}) {
    const char* prefix = side > 0.0f ? "Left" : "Right";
    const auto name = [&](const char* part) { return std::string(prefix) + part; };
    const JointIndex thigh =
        s.add_joint(name("UpperLeg"), hips, {side * 0.055f * h, -0.03f * h, 0.0f});
    const JointIndex shin = s.add_joint(name("LowerLeg"), thigh, {0.0f, -0.245f * h, 0.0f});
    const JointIndex foot = s.add_joint(name("Foot"), shin, {0.0f, -0.246f * h, 0.0f});
    s.set_end_site(foot, {0.0f, -0.039f * h, 0.15f * h});
  }
  return s;
}

Pose make_seated_pose(const Skeleton& skeleton) {
  Pose pose = make_rest_pose(skeleton);
  const JointIndex hips = skeleton.find("Hips");
  const JointIndex left_foot = skeleton.find("LeftFoot");
  assert(hips != kNoJoint && left_foot != kNoJoint);
  // -90 degrees about X takes a thigh from pointing down (-Y) to forward (+Z); +90 degrees
  // at the knee brings the shin back down.
  const glm::quat hip_flexion = glm::angleAxis(-glm::half_pi<float>(), glm::vec3(1, 0, 0));
  const glm::quat knee_flexion = glm::angleAxis(glm::half_pi<float>(), glm::vec3(1, 0, 0));
  for (const char* side : {"Left", "Right"}) {
    pose.local_rotations[skeleton.find(std::string(side) + "UpperLeg")] = hip_flexion;
    pose.local_rotations[skeleton.find(std::string(side) + "LowerLeg")] = knee_flexion;
  }
  // Pelvis at the seat: the hip joint offset below it plus shin and ankle height above the
  // floor, so the feet rest on y = 0.
  const float hip_joint_drop = -skeleton.rest_offset_m(skeleton.find("LeftUpperLeg")).y;
  const float shin = -skeleton.rest_offset_m(left_foot).y;
  const float ankle = skeleton.end_site_m(left_foot) ? -skeleton.end_site_m(left_foot)->y : 0.0f;
  pose.local_translations_m[hips] = {0.0f, hip_joint_drop + shin + ankle, 0.0f};
  return pose;
}

}  // namespace egoreach::simulation
