#include "xr/target_reached.h"

namespace egoreach::xr {

bool TargetReachedDetector::update(const games::Scene& scene) {
  bool reached = false;
  if (held_index_ >= 0) {
    const auto index = static_cast<std::size_t>(held_index_);
    // The held target is still in the scene when the scene keeps the same target at that
    // index (a sequence keeps all of its targets, with their states).
    const games::SceneTarget* before =
        index < scene.targets.size() && scene.targets[index].name == held_name_
            ? &scene.targets[index]
            : nullptr;
    reached = before == nullptr || before->state == games::TargetState::kActivated;
  }
  const games::SceneTarget* active = scene.active_target();
  if (active != nullptr && active->state == games::TargetState::kHeld) {
    held_index_ = scene.active;
    held_name_ = active->name;
  } else {
    held_index_ = -1;
  }
  return reached;
}

}  // namespace egoreach::xr
