#pragma once
// What a game shows this frame, as data (no rendering in this build): its targets, which
// one the patient must reach now, and the question being asked. A renderer, a desktop
// preview or a simulated patient reads the same description.
// Units: metres; frame: world.

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "framework/form_page.h"

namespace egoreach::games {

enum class TargetState {
  kHidden,    // not shown this frame
  kShown,     // shown, waiting for the hand
  kHeld,      // the hand is on it and its dwell runs
  kActivated  // done
};
const char* to_string(TargetState state);

struct SceneTarget {
  std::string name;                  // e.g. "chestLeft", "air", "head"
  glm::vec3 position_world_m{0.0f};  // where it is this frame (skin targets follow the body)
  float radius_m = 0.05f;
  bool on_body = false;  // a spot on the skin (reached by a touch) rather than in the air
  TargetState state = TargetState::kHidden;
};

struct Scene {
  std::vector<SceneTarget> targets;
  int active = -1;  // index of the target to reach now; -1: none
  // Incremented each time a new target becomes active, so that an observer (a simulated
  // patient) sees a new go signal even when the same spot is shown twice in a row.
  int activation_serial = 0;
  std::string question;          // non-empty while the detection question is asked
  std::optional<FormPage> form;  // a questionnaire's page, after the session's trials

  const SceneTarget* active_target() const {
    return active >= 0 && active < static_cast<int>(targets.size())
               ? &targets[static_cast<std::size_t>(active)]
               : nullptr;
  }
};

}  // namespace egoreach::games
