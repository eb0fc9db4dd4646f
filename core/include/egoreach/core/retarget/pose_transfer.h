#pragma once
// Transfers a pose between two humanoid rigs of different joint names, rest poses and
// proportions, before the egocentric goals are decoded on the target (retarget.h).
// Rig-independent by construction: no joint-local axes are compared. The trunk and the
// head follow body frames (hips: up to the chest, across the thighs; chest: up to the
// neck, across the shoulders; head: the face landmarks), every other canonical bone is
// aimed along the source bone's world direction by the minimal rotation (so the target
// keeps its own twist about the bone), and hands and feet are aimed along the source
// effector's axis. The hips are placed at the source's hips position scaled by the ratio
// of leg lengths. Units: metres; frames: world.

#include <vector>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/body/body_state.h"
#include "egoreach/core/skeleton/pose.h"

namespace egoreach {

class PoseTransfer {
 public:
  // The bodies carry their rigs' humanoid maps. `target_rest` is the target's reference
  // pose (its first frame): joints outside the canonical set keep its local rotations.
  // All references must outlive the transfer.
  PoseTransfer(const Skeleton& source, const BodyModel& source_body, const Skeleton& target,
               const BodyModel& target_body, const Pose& target_rest);

  // `source_state` is the source body in the source pose (BodyState::update). Writes the
  // target's local pose; returns its global transforms and body state, valid until the
  // next call.
  std::span<const RigidTransform> transfer(const BodyState& source_state, Pose& target_pose);
  const BodyState& target_state() const { return target_state_; }

  float scale() const { return scale_; }  // target / source leg length

 private:
  void aim(JointIndex joint, glm::vec3 target_dir_now, glm::vec3 wanted_dir, Pose& pose);
  void refresh(const Pose& pose);

  const Skeleton& target_;
  const BodyModel& source_body_;
  const BodyModel& target_body_;
  Pose target_rest_;
  std::vector<RigidTransform> target_global_;
  BodyState target_state_;
  float scale_ = 1.0f;
};

}  // namespace egoreach
