#include "xr/seated_arms_solver.h"

#include <glm/geometric.hpp>

#include "egoreach/core/skeleton/humanoid.h"

namespace egoreach::xr {

Result<SeatedArmsSolver> SeatedArmsSolver::create(const Skeleton& skeleton,
                                                  const Pose& calibration_pose,
                                                  const tracking::HeadsetModel& mounts) {
  auto humanoid = map_humanoid(skeleton);
  if (!humanoid)
    return Error{humanoid.error()};
  const HumanoidMap& map = humanoid.value();
  SeatedArmsSolver solver;
  solver.skeleton_ = &skeleton;
  solver.previous_ = calibration_pose;
  solver.mounts_ = mounts;
  solver.chains_[tracking::kLeft] = {map[HumanoidJoint::kLeftUpperArm],
                                     map[HumanoidJoint::kLeftLowerArm],
                                     map[HumanoidJoint::kLeftHand]};
  solver.chains_[tracking::kRight] = {map[HumanoidJoint::kRightUpperArm],
                                      map[HumanoidJoint::kRightLowerArm],
                                      map[HumanoidJoint::kRightHand]};
  for (int h = 0; h < tracking::kHandCount; ++h) {
    const auto side = static_cast<std::size_t>(h);
    if (mounts.grip[side].joint != solver.chains_[side].end)
      return make_error("headset: the grip mount is not on the hand of " +
                        std::string(h == tracking::kLeft ? "left" : "right") + " arm");
  }
  solver.global_.resize(static_cast<std::size_t>(skeleton.joint_count()));
  return solver;
}

void SeatedArmsSolver::solve(const tracking::TrackedDevices& devices, Pose& pose) {
  pose = previous_;
  compute_global_transforms(*skeleton_, pose, global_);
  for (std::size_t h = 0; h < tracking::kHandCount; ++h) {
    const tracking::DevicePose& grip = devices.grip[h];
    if (!grip.valid)
      continue;
    // The grip is the wrist's frame carried by the mount: wrist = grip * mount^-1.
    const RigidTransform& mount = mounts_.grip[h].in_joint;
    const glm::quat wrist_rotation =
        glm::normalize(grip.orientation * glm::conjugate(mount.rotation));
    const glm::vec3 wrist_m = grip.position_m - wrist_rotation * mount.translation_m;
    (void)meet_limb_goal(*skeleton_, chains_[h], ik_[h], wrist_m, wrist_rotation, pose, global_);
  }
  previous_ = pose;
}

}  // namespace egoreach::xr
