#pragma once
// The body surface in one pose: every element's world-space geometry and local frame,
// recomputed each frame from the skeleton's global transforms. Sized once for a body,
// then updated without allocating.

#include <span>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/body/capsule_batch.h"
#include "egoreach/core/body/triangle_batch.h"
#include "egoreach/core/skeleton/pose.h"

namespace egoreach {

struct BodyState {
  // What update() computes: the surface (positions and triangle normals: enough to encode
  // an effector and displace its goal in the same pose, as the per-frame pipeline does),
  // or also every element's local frame, which decoding on another pose or body needs.
  enum class Detail { kSurface, kSurfaceAndFrames };

  Detail detail = Detail::kSurfaceAndFrames;
  std::vector<glm::vec3> point_pos_world_m;
  TriangleBatch triangle_batch;  // the triangles, with their normals, ready for queries
  std::vector<glm::vec3> capsule_start_world_m;
  std::vector<glm::vec3> capsule_end_world_m;
  CapsuleBatch capsule_batch;  // the capsules, ready for queries
  // Per triangle: its local frame (columns: first edge, in-plane normal to it, outward
  // normal); the displacement vectors v_i are stored in this frame so they turn with the body.
  // Empty with Detail::kSurface.
  std::vector<glm::mat3> triangle_frames;
  std::array<glm::vec3, kEffectorCount> effector_base_world_m{};
  std::array<glm::vec3, kEffectorCount> effector_axis_world_m{};
  std::array<glm::vec3, kHumanoidJointCount> humanoid_pos_world_m{};

  // Sizes the state for `body`.
  explicit BodyState(const BodyModel& body, Detail detail = Detail::kSurfaceAndFrames);
  BodyState() = default;
  // Recomputes the geometry for a pose; `global` comes from compute_global_transforms.
  void update(const BodyModel& body, std::span<const RigidTransform> global);

  // Capsule c's frame, whose second axis is the capsule axis; the rest of it follows the
  // trunk (see body_state.cpp), so it means the same on bodies of other rigs. Stored with
  // Detail::kSurfaceAndFrames, computed on demand with Detail::kSurface.
  glm::mat3 capsule_frame(int c) const;
  bool has_frames() const { return detail == Detail::kSurfaceAndFrames; }
  glm::vec3 effector_goal_world_m(const BodyModel& body, Effector e) const {
    const int i = static_cast<int>(e);
    return effector_base_world_m[i] + body.effectors[i].goal_fraction * effector_axis_world_m[i];
  }

 private:
  void update_frames(const BodyModel& body);
  glm::mat3 compute_capsule_frame(int c) const;

  // The trunk's up (hips to chest) and right (left to right shoulder) directions, unit.
  glm::vec3 trunk_up_world_{0.0f, 1.0f, 0.0f};
  glm::vec3 trunk_right_world_{-1.0f, 0.0f, 0.0f};
  std::vector<glm::mat3> capsule_frames_;  // with Detail::kSurfaceAndFrames
};

}  // namespace egoreach
