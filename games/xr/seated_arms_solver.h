#pragma once
// The seated patient's pose from the headset's controllers, simply: the trunk, head and legs
// stay as the patient was seated (the calibration pose), and each arm whose grip is tracked
// reaches the wrist that grip gives, through the grip's mount on the hand (the
// controller-to-wrist offset of headset_model.h) and the analytic limb IK, the hand turned
// as the controller is. An arm whose grip is lost keeps its previous frame's pose.
// Allocation-free after create().
// Units: metres; frame: world (tracked_devices.h).

#include <array>
#include <vector>

#include "egoreach/core/ik/limb_ik.h"
#include "egoreach/core/ik/limb_pose.h"
#include "egoreach/core/result.h"
#include "egoreach/core/skeleton/pose.h"
#include "egoreach/core/skeleton/skeleton.h"
#include "egoreach/core/tracking/headset_model.h"
#include "egoreach/core/tracking/tracked_devices.h"

namespace egoreach::xr {

class SeatedArmsSolver {
 public:
  // `skeleton` must outlive the solver; `mounts` were made for it (make_headset_model).
  // Fails when the rig lacks a humanoid role or a grip mount.
  static Result<SeatedArmsSolver> create(const Skeleton& skeleton, const Pose& calibration_pose,
                                         const tracking::HeadsetModel& mounts);

  // The pose for one frame of devices into `pose` (sized for the skeleton).
  void solve(const tracking::TrackedDevices& devices, Pose& pose);

 private:
  SeatedArmsSolver() = default;

  const Skeleton* skeleton_ = nullptr;
  Pose previous_;
  tracking::HeadsetModel mounts_;
  std::array<LimbChain, tracking::kHandCount> chains_{};
  // Elbows start down and back, as a seated patient's.
  std::array<LimbIkSolver, tracking::kHandCount> ik_{LimbIkSolver(glm::vec3(0.0f, -1.0f, -1.0f)),
                                                     LimbIkSolver(glm::vec3(0.0f, -1.0f, -1.0f))};
  std::vector<RigidTransform> global_;
};

}  // namespace egoreach::xr
