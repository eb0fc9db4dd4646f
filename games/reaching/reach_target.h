#pragma once
// Where the reaching game puts an air target: at `fraction` x the reaching arm's length
// (task::arm_length_m, shoulder to palm with the arm straight) from that arm's shoulder
// joint, in a direction given in the patient's body frame: azimuth from straight ahead
// toward the reaching hand's side, elevation above the horizontal. The body frame is taken
// from the tracked pose: up is world +Y (the patient is seated upright), "right" is the
// horizontal direction from the left to the right shoulder, forward = up x right.
// Units: metres, radians; frame: world (Y up).

#include <glm/vec3.hpp>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/body/body_state.h"
#include "egoreach/core/task/thesis_targets.h"

namespace egoreach::games {

struct ReachDirection {
  double azimuth_rad = 0.0;    // > 0 toward the reaching hand's side
  double elevation_rad = 0.0;  // > 0 up
};

glm::vec3 reach_target_world_m(const BodyModel& body, const BodyState& state, task::Handedness hand,
                               double fraction, ReachDirection direction);

}  // namespace egoreach::games
