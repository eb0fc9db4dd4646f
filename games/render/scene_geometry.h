#pragma once
// The game's scene as solid shapes: every target shown, coloured by its state (the active
// one yellow until the hand holds it, green while the dwell runs), skin targets as a dot on
// the skin and air targets as a ball; and the pointing rays of the controllers, ending where
// they meet the panel. Everything here glows (drawn unlit) so a state never hides in shade.
// Units: metres; frame: world.

#include <span>

#include <glm/vec3.hpp>

#include "framework/scene.h"
#include "render/draw_list.h"

namespace egoreach::render {

// The drawn radius of a target: 60 % of an air target's reach radius, a 2 cm dot (at most
// half the radius) for a skin target.
float drawn_target_radius_m(const games::SceneTarget& target);
glm::vec4 target_colour(const games::SceneTarget& target, bool active);

void append_targets(const games::Scene& scene, DrawList& out);

struct PointerRay {
  glm::vec3 origin_world_m{0.0f};
  glm::vec3 direction_world{0.0f, 0.0f, -1.0f};  // unit
  float length_m = 1.0f;                         // to what it points at, or a default reach
  bool on_target = false;                        // it points at a button: a dot where it lands
};

void append_pointer(const PointerRay& ray, DrawList& out);

}  // namespace egoreach::render
