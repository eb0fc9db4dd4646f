#pragma once
// The body surface in one pose: every element's world-space geometry and local frame,
// recomputed each frame from the skeleton's global transforms. Sized once for a body,
// then updated without allocating.

#include <span>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/body/triangle_batch.h"
#include "egoreach/core/skeleton/pose.h"

namespace egoreach {

struct BodyState {
  std::vector<glm::vec3> point_pos_world_m;
  // Per triangle: its local frame (columns: first edge, in-plane normal to it, outward
  // normal); the displacement vectors v_i are stored in this frame so they turn with the body.
  std::vector<glm::mat3> triangle_frames;
  TriangleBatch triangle_batch;  // the triangles prepared for closest-point queries
  std::vector<glm::vec3> capsule_start_world_m;
  std::vector<glm::vec3> capsule_end_world_m;
  // Per capsule: a frame whose second axis is the capsule axis; the rest of it follows the
  // trunk (see body_state.cpp), so it means the same on bodies of other rigs.
  std::vector<glm::mat3> capsule_frames;
  std::array<glm::vec3, kEffectorCount> effector_base_world_m{};
  std::array<glm::vec3, kEffectorCount> effector_axis_world_m{};
  std::array<glm::vec3, kHumanoidJointCount> humanoid_pos_world_m{};

  // Sizes the state for `body`.
  explicit BodyState(const BodyModel& body);
  BodyState() = default;
  // Recomputes the geometry for a pose; `global` comes from compute_global_transforms.
  void update(const BodyModel& body, std::span<const RigidTransform> global);

  glm::vec3 effector_goal_world_m(const BodyModel& body, Effector e) const {
    const int i = static_cast<int>(e);
    return effector_base_world_m[i] + body.effectors[i].goal_fraction * effector_axis_world_m[i];
  }
};

}  // namespace egoreach
