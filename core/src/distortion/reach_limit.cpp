#include "egoreach/core/distortion/reach_limit.h"

#include <cassert>

#include <glm/geometric.hpp>

namespace egoreach {

float reach_fade_weight(const ReachLimit& limit, float real_reach_m, float arm_length_m) {
  assert(limit.fade_band_fraction > 0.0f && limit.fade_band_fraction <= 1.0f);
  if (!(arm_length_m > 0.0f) || real_reach_m >= arm_length_m) {
    return 0.0f;
  }
  const float band_m = limit.fade_band_fraction * arm_length_m;
  const float t = (arm_length_m - real_reach_m) / band_m;
  if (t >= 1.0f) {
    return 1.0f;
  }
  return t * t * (3.0f - 2.0f * t);
}

glm::vec3 limit_goal_to_reach(const ReachLimit& limit, const ReachGoal& goal) {
  const float real_reach_m = glm::distance(goal.patient_hand_world_m, goal.patient.centre_world_m);
  const float w = reach_fade_weight(limit, real_reach_m, goal.patient.radius_m);
  const glm::vec3 blended_m = goal.undistorted_goal_world_m +
                              w * (goal.distorted_goal_world_m - goal.undistorted_goal_world_m);
  const glm::vec3 from_centre_m = blended_m - goal.avatar.centre_world_m;
  const float distance_m = glm::length(from_centre_m);
  if (distance_m <= goal.avatar.radius_m) {
    return blended_m;
  }
  return goal.avatar.centre_world_m + from_centre_m * (goal.avatar.radius_m / distance_m);
}

glm::vec3 limit_goal_to_reach(const ReachLimit& limit, const ReachSphere& sphere,
                              glm::vec3 real_goal_world_m, glm::vec3 distorted_goal_world_m) {
  return limit_goal_to_reach(limit, ReachGoal{sphere, real_goal_world_m, sphere, real_goal_world_m,
                                              distorted_goal_world_m});
}

}  // namespace egoreach
