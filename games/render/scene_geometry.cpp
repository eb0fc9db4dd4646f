#include "render/scene_geometry.h"

#include <algorithm>

#include "render/palette.h"

namespace egoreach::render {

float drawn_target_radius_m(const games::SceneTarget& target) {
  return target.on_body ? std::min(0.02f, 0.5f * target.radius_m) : 0.6f * target.radius_m;
}

glm::vec4 target_colour(const games::SceneTarget& target, bool active) {
  switch (target.state) {
    case games::TargetState::kHeld:
      return palette::kTargetHeld;
    case games::TargetState::kActivated:
      return palette::kTargetDone;
    case games::TargetState::kShown:
    case games::TargetState::kHidden:
      break;
  }
  return active ? palette::kTargetActive : palette::kTargetWaiting;
}

void append_targets(const games::Scene& scene, DrawList& out) {
  for (std::size_t i = 0; i < scene.targets.size(); ++i) {
    const games::SceneTarget& t = scene.targets[i];
    if (t.state == games::TargetState::kHidden)
      continue;
    out.add_sphere(t.position_world_m, drawn_target_radius_m(t),
                   target_colour(t, static_cast<int>(i) == scene.active), 1.0f);
  }
}

void append_pointer(const PointerRay& ray, DrawList& out) {
  const glm::vec3 end = ray.origin_world_m + ray.direction_world * ray.length_m;
  out.add_cylinder(ray.origin_world_m, end, 0.002f, palette::kPointer, 1.0f);
  if (ray.on_target)
    out.add_sphere(end, 0.008f, palette::kPointer, 1.0f);
}

}  // namespace egoreach::render
