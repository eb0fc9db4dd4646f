#pragma once
// One frame as a game sees it: the tracked (real) body and the displayed (avatar) body in
// this frame's pose, the reaching hand as the patient sees it (with its self-contact gap on
// the displayed body), and the points the trial records. Built by the session runner from
// the motion pipeline's output. Units: seconds, metres; frame: world.

#include <glm/vec3.hpp>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/body/body_state.h"
#include "egoreach/core/task/body_target.h"

namespace egoreach::games {

struct GameFrame {
  double time_s = 0.0;
  const BodyState* tracked = nullptr;    // the patient's real body this frame
  const BodyState* displayed = nullptr;  // the avatar, as shown
  task::HandSample hand;                 // the displayed reaching hand
  glm::vec3 real_palm_world_m{0.0f};
  glm::vec3 displayed_palm_world_m{0.0f};
  glm::vec3 trunk_world_m{0.0f};  // the chest joint, for trunk compensation
  double gain_db = 0.0;           // the gain the pipeline applied this frame
};

}  // namespace egoreach::games
