#pragma once
// How deep beneath each trunk and head triangle a point still counts as inside the body
// (triangle_batch.h's inside rule), measured once when a body is built.

#include <span>

#include <glm/vec3.hpp>

#include "egoreach/core/body/body_model.h"

namespace egoreach {

// Never deeper than this: beyond the deepest penetration a crude body meets (about 5 cm).
inline constexpr float kMaxInsideDepthM = 0.08f;

// Sets every triangle's inside_depth_m from the mesh in one pose (the points' world
// positions, in the body's point order): the largest depths, linear over the face, that stay
// within 80 % of the body's thickness below every sampled point of the face (a ray straight
// inwards to the next triangle it meets) and within kMaxInsideDepthM. The margin allows for
// the trunk's bending in other poses. A thin part (the chin's wedge) gets depths that
// shrink to 0 towards its edge, so that a point past the far side is never inside.
void measure_inside_depths(std::span<const glm::vec3> point_pos_world_m, BodyModel& body);

}  // namespace egoreach
