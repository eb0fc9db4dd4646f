#include "egoreach/core/skeleton/pose.h"

#include <cassert>

namespace egoreach {

Pose make_rest_pose(const Skeleton& skeleton) {
  Pose pose;
  pose.local_translations_m.resize(skeleton.joint_count());
  pose.local_rotations.assign(skeleton.joint_count(), glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  for (JointIndex i = 0; i < skeleton.joint_count(); ++i) {
    pose.local_translations_m[i] = skeleton.rest_offset_m(i);
  }
  return pose;
}

void compute_global_transforms(const Skeleton& skeleton, const Pose& pose,
                               std::span<RigidTransform> global) {
  assert(static_cast<int>(global.size()) >= skeleton.joint_count());
  assert(pose.joint_count() == skeleton.joint_count());
  for (JointIndex i = 0; i < skeleton.joint_count(); ++i) {
    const JointIndex parent = skeleton.parent(i);
    if (parent == kNoJoint) {
      global[i] = {pose.local_rotations[i], pose.local_translations_m[i]};
    } else {
      const RigidTransform& p = global[parent];
      global[i].rotation = p.rotation * pose.local_rotations[i];
      global[i].translation_m = p.apply(pose.local_translations_m[i]);
    }
  }
}

void set_global_rotation(const Skeleton& skeleton, std::span<const RigidTransform> global,
                         JointIndex joint, glm::quat global_rotation, Pose& pose) {
  const JointIndex parent = skeleton.parent(joint);
  const glm::quat parent_rotation =
      parent == kNoJoint ? glm::quat(1.0f, 0.0f, 0.0f, 0.0f) : global[parent].rotation;
  pose.local_rotations[joint] = glm::normalize(glm::conjugate(parent_rotation) * global_rotation);
}

}  // namespace egoreach
