#pragma once
// Retargeting with egocentric goals (SPEC section 3, `egoreach-cli retarget`): the source
// pose is transferred onto the target rig (pose_transfer.h), then every distorted effector
// is encoded on the source body, decoded on the target body with the kinematic-path
// normalisation (so a hand on the source's face lands on the target's face whatever the
// proportions), limited to the target's reachable sphere and met by the limb IK.
// Sized once; run() allocates nothing. Units: metres, seconds.

#include <array>
#include <vector>

#include "egoreach/core/pipeline/motion_pipeline.h"
#include "egoreach/core/retarget/pose_transfer.h"

namespace egoreach {

class Retargeter {
 public:
  // All references must outlive the retargeter. `target_rest` is the target's reference
  // pose (its first frame). settings.egocentric.normalise_by_path is forced on.
  Retargeter(const Skeleton& source, const BodyModel& source_body, const Skeleton& target,
             const BodyModel& target_body, const Pose& target_rest,
             const PipelineSettings& settings);

  // `target_pose` must be sized for the target skeleton.
  const FrameReport& run(const Pose& source_pose, Pose& target_pose);

 private:
  const Skeleton& source_;
  const BodyModel& source_body_;
  const Skeleton& target_;
  const BodyModel& target_body_;
  PipelineSettings settings_;
  PoseTransfer transfer_;
  std::vector<RigidTransform> source_global_;
  std::vector<RigidTransform> target_global_;
  BodyState source_state_;
  std::array<EgocentricCoordinates, kEffectorCount> coordinates_;
  std::array<LimbIkSolver, kEffectorCount> solvers_;
  FrameReport report_;
};

}  // namespace egoreach
