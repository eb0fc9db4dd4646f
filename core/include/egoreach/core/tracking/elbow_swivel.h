#pragma once
// Where the elbow sits on its swivel circle when nothing tracks it (SPEC section 3, in the
// spirit of Parger et al., VRST 2018): the controller gives the hand's full orientation, and
// a wrist bends little, mostly in flexion and extension, hardly sideways, so the forearm
// points nearly along the hand. Of the elbow positions the bone lengths allow (the circle
// around the shoulder-wrist axis) the rule takes the one whose forearm keeps the wrist most
// comfortable, with two joint limits and two weak preferences:
//   cost = (deviation / sigma_deviation)^2 + (flexion / sigma_flexion)^2
//        + ((1 - cos bend) / (1 - cos sigma_bend))^2           wrist
//        + medial_weight * max(0, s . medial - sin medial_limit)^2   limit: the elbow
//          does not point into the trunk
//        + (max(0, s . up - sin up_limit) / (1 - sin up_limit))^2 * up_weight   limit: nor
//          over the shoulder-wrist axis beyond up_limit
//        + gravity_weight * (1 - s . down)                           the arm hangs
//        + continuity_weight * (1 - s . previous)                    no jumps between frames
// where s is the unit swivel direction (elbow from the circle's centre), deviation and
// flexion the sines of the forearm's angle to the hand's distal axis towards the thumb and
// the palm, and bend its whole angle. The minimum is found on a 5-degree grid of the circle
// and refined by golden-section search within the best cell, to a thousandth of a degree.
// Units: metres, radians; frame: world.

#include <glm/vec3.hpp>

namespace egoreach::tracking {

struct SwivelParams {
  float sigma_deviation_rad = 0.2618f;  // 15 degrees: radial and ulnar deviation are small
  float sigma_flexion_rad = 0.5236f;    // 30 degrees: flexion and extension are easy
  float sigma_bend_rad = 1.0472f;       // 60 degrees of total bend cost as much again
  float medial_limit_rad = 0.3491f;     // 20 degrees towards the body's midline
  float medial_weight = 100.0f;
  float up_limit_rad = 0.5236f;  // 30 degrees above the horizontal through the axis
  float up_weight = 4.0f;
  float gravity_weight = 0.05f;
  float continuity_weight = 0.2f;
};

struct SwivelInput {
  glm::vec3 shoulder_m{0.0f};
  glm::vec3 wrist_m{0.0f};
  float upper_m = 0.0f;  // shoulder to elbow, > 0
  float lower_m = 0.0f;  // elbow to wrist, > 0
  // The hand's anatomical axes (unit): distal (wrist to knuckles), radial (to the thumb),
  // palmar (out of the palm).
  glm::vec3 hand_distal{0.0f};
  glm::vec3 hand_radial{0.0f};
  glm::vec3 hand_palmar{0.0f};
  glm::vec3 down{0.0f, -1.0f, 0.0f};   // the trunk's down (unit)
  glm::vec3 medial{1.0f, 0.0f, 0.0f};  // towards the body's midline from this arm (unit)
  // The previous frame's swivel direction (unit), or zero on the first frame.
  glm::vec3 previous_direction{0.0f};
};

struct SwivelChoice {
  glm::vec3 elbow_m{0.0f};
  glm::vec3 direction{0.0f};  // unit, perpendicular to the shoulder-wrist axis
  float cost = 0.0f;
};

// The elbow on the circle of the shoulder-wrist axis (the wrist clamped to the reach the
// bones allow, as LimbIkSolver does). Allocation-free.
SwivelChoice choose_elbow_swivel(const SwivelInput& input, const SwivelParams& params = {});

// The cost above for the swivel direction `direction` (unit, perpendicular to the axis), for
// tests and diagnostics.
float elbow_swivel_cost(const SwivelInput& input, const SwivelParams& params, glm::vec3 direction);

}  // namespace egoreach::tracking
