#pragma once
// Where a ray first meets the body's surface: its trunk and head triangles and its limb
// capsules (only the elements an effector is encoded against, so a hand never lands on its
// own arm), with the outward normal there. For the desktop's mouse: the hand is laid on the
// skin where the cursor points.
// Units: metres; frame: world.

#include <optional>
#include <span>

#include <glm/vec3.hpp>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/body/body_state.h"
#include "render/camera.h"

namespace egoreach::desktop {

struct SurfaceHit {
  glm::vec3 point_world_m{0.0f};
  glm::vec3 normal_world{0.0f, 0.0f, 1.0f};  // unit, outward
  float distance_m = 0.0f;                   // along the ray
  int element = -1;                          // body element index (triangles first)
};

// The nearest hit at a distance >= 0 among `elements`; empty when the ray misses them all.
// Precondition: ray.direction_world is unit.
std::optional<SurfaceHit> ray_hit_body(const BodyModel& body, const BodyState& state,
                                       std::span<const int> elements, const render::Ray& ray);

// The nearest distance t >= 0 at which origin + t dir meets the capsule (segment a-b, radius
// r), when it does. For a ray starting inside, 0. Precondition: dir unit, r > 0.
std::optional<float> ray_capsule(glm::vec3 origin, glm::vec3 dir, glm::vec3 a, glm::vec3 b,
                                 float r);

}  // namespace egoreach::desktop
