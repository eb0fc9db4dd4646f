#include "reaching/reach_target.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "egoreach/core/task/body_target.h"

namespace egoreach::games {

glm::vec3 reach_target_world_m(const BodyModel& body, const BodyState& state, task::Handedness hand,
                               double fraction, ReachDirection direction) {
  const bool right_hand = hand == task::Handedness::kRight;
  const auto pos = [&](HumanoidJoint j) { return state.humanoid_pos_world_m[static_cast<int>(j)]; };
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  glm::vec3 right = pos(HumanoidJoint::kRightUpperArm) - pos(HumanoidJoint::kLeftUpperArm);
  right -= glm::dot(right, up) * up;
  right = glm::normalize(right);
  const glm::vec3 forward = glm::cross(up, right);
  const glm::vec3 side = right_hand ? right : -right;
  const glm::vec3 shoulder =
      pos(right_hand ? HumanoidJoint::kRightUpperArm : HumanoidJoint::kLeftUpperArm);
  const float reach_m =
      static_cast<float>(fraction) * task::arm_length_m(body, state, task::reaching_hand(hand));
  const float ca = static_cast<float>(std::cos(direction.azimuth_rad));
  const float sa = static_cast<float>(std::sin(direction.azimuth_rad));
  const float ce = static_cast<float>(std::cos(direction.elevation_rad));
  const float se = static_cast<float>(std::sin(direction.elevation_rad));
  return shoulder + reach_m * (ce * (ca * forward + sa * side) + se * up);
}

}  // namespace egoreach::games
