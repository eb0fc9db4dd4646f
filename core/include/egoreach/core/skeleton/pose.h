#pragma once
// A pose: every joint's local transform (relative to its parent), and the forward
// kinematics that turns it into global (world-frame) transforms.
// Units: metres. World frame: right-handed, Y up.

#include <span>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "egoreach/core/skeleton/skeleton.h"

namespace egoreach {

// A rotation followed by a translation: x_parent = rotation * x_local + translation_m.
struct RigidTransform {
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 translation_m{0.0f};

  glm::vec3 apply(glm::vec3 point) const { return rotation * point + translation_m; }
  glm::vec3 apply_inverse(glm::vec3 point) const {
    return glm::conjugate(rotation) * (point - translation_m);
  }
};

struct Pose {
  // Local translation of each joint in its parent's frame (the rest offset unless the
  // motion animates it) and local rotation.
  std::vector<glm::vec3> local_translations_m;
  std::vector<glm::quat> local_rotations;

  int joint_count() const { return static_cast<int>(local_rotations.size()); }
};

// The rest pose: rest offsets, identity rotations.
Pose make_rest_pose(const Skeleton& skeleton);

// Forward kinematics. `global` must hold skeleton.joint_count() transforms; nothing is
// allocated, so this can run every frame.
void compute_global_transforms(const Skeleton& skeleton, const Pose& pose,
                               std::span<RigidTransform> global);

// Sets joint's local rotation so that its global rotation becomes `global_rotation`,
// given the parent's global rotation.
void set_global_rotation(const Skeleton& skeleton, std::span<const RigidTransform> global,
                         JointIndex joint, glm::quat global_rotation, Pose& pose);

}  // namespace egoreach
