#include "egoreach/core/task/body_target.h"

#include <glm/geometric.hpp>

#include "egoreach/core/body/closest_point.h"

namespace egoreach::task {

Result<Target> landmark_target(const BodyModel& body, std::string_view landmark_name,
                               float radius_m) {
  for (std::size_t i = 0; i < body.points.size(); ++i) {
    if (body.points[i].name == landmark_name) {
      Target target;
      target.name = std::string(landmark_name);
      target.placement = TargetPlacement::kLandmark;
      target.point = static_cast<int>(i);
      target.radius_m = radius_m;
      return target;
    }
  }
  return make_error("the body has no surface landmark '" + std::string(landmark_name) + "'");
}

Result<Target> capsule_target(const BodyModel& body, std::string_view capsule_name,
                              float axial_fraction, glm::vec3 direction_capsule, float radius_m) {
  for (std::size_t i = 0; i < body.capsules.size(); ++i) {
    if (body.capsules[i].name == capsule_name) {
      Target target;
      target.name = std::string(capsule_name);
      target.placement = TargetPlacement::kCapsuleSurface;
      target.capsule = static_cast<int>(i);
      target.axial_fraction = axial_fraction;
      target.direction_capsule = glm::normalize(direction_capsule);
      target.radius_m = radius_m;
      return target;
    }
  }
  return make_error("the body has no limb capsule '" + std::string(capsule_name) + "'");
}

Target air_target(std::string name, glm::vec3 pos_world_m, float radius_m) {
  Target target;
  target.name = std::move(name);
  target.placement = TargetPlacement::kAir;
  target.air_pos_world_m = pos_world_m;
  target.radius_m = radius_m;
  return target;
}

glm::vec3 target_position_world_m(const BodyModel& body, const BodyState& state,
                                  const Target& target) {
  switch (target.placement) {
    case TargetPlacement::kLandmark:
      return state.point_pos_world_m[target.point];
    case TargetPlacement::kCapsuleSurface: {
      const auto c = static_cast<std::size_t>(target.capsule);
      const glm::vec3 a = state.capsule_start_world_m[c];
      const glm::vec3 b = state.capsule_end_world_m[c];
      const glm::vec3 outward =
          glm::normalize(state.capsule_frame(target.capsule) * target.direction_capsule);
      return a + target.axial_fraction * (b - a) + body.capsules[c].radius_m * outward;
    }
    case TargetPlacement::kAir:
      break;
  }
  return target.air_pos_world_m;
}

HandSample hand_sample(const BodyModel& body, const BodyState& state, Effector effector,
                       float body_gap_m) {
  const int e = static_cast<int>(effector);
  HandSample hand;
  hand.palm_world_m = state.effector_goal_world_m(body, effector);
  hand.capsule_start_world_m = state.effector_base_world_m[e];
  hand.capsule_end_world_m = state.effector_base_world_m[e] + state.effector_axis_world_m[e];
  hand.radius_m = body.effectors[e].radius_m;
  hand.body_gap_m = body_gap_m;
  return hand;
}

bool hand_on_target(const HandSample& hand, const Target& target, glm::vec3 target_pos_world_m,
                    float contact_gap_m) {
  if (target.placement == TargetPlacement::kAir)
    return glm::distance(hand.palm_world_m, target_pos_world_m) <= target.radius_m;
  if (!(hand.body_gap_m < contact_gap_m))
    return false;
  const float t = closest_parameter_on_segment(target_pos_world_m, hand.capsule_start_world_m,
                                               hand.capsule_end_world_m);
  const glm::vec3 nearest =
      hand.capsule_start_world_m + t * (hand.capsule_end_world_m - hand.capsule_start_world_m);
  return glm::distance(nearest, target_pos_world_m) - hand.radius_m <= target.radius_m;
}

float arm_length_m(const BodyModel& body, const BodyState& state, Effector hand) {
  const EffectorShape& shape = body.effector(hand);
  const bool left = hand == Effector::kLeftHand;
  const auto pos = [&](HumanoidJoint j) { return state.humanoid_pos_world_m[static_cast<int>(j)]; };
  const glm::vec3 shoulder =
      pos(left ? HumanoidJoint::kLeftUpperArm : HumanoidJoint::kRightUpperArm);
  const glm::vec3 elbow = pos(left ? HumanoidJoint::kLeftLowerArm : HumanoidJoint::kRightLowerArm);
  const glm::vec3 wrist = pos(left ? HumanoidJoint::kLeftHand : HumanoidJoint::kRightHand);
  return glm::distance(shoulder, elbow) + glm::distance(elbow, wrist) +
         shape.goal_fraction * glm::length(shape.axis_joint_m);
}

}  // namespace egoreach::task
