#include "egoreach/core/tracking/calibration_postures.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtx/quaternion.hpp>

#include "body_axes.h"
#include "egoreach/core/ik/limb_pose.h"

namespace egoreach::tracking {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;

HumanoidJoint upper_arm(int side) {
  return side == kLeft ? HumanoidJoint::kLeftUpperArm : HumanoidJoint::kRightUpperArm;
}
HumanoidJoint lower_arm(int side) {
  return side == kLeft ? HumanoidJoint::kLeftLowerArm : HumanoidJoint::kRightLowerArm;
}
HumanoidJoint hand_joint(int side) {
  return side == kLeft ? HumanoidJoint::kLeftHand : HumanoidJoint::kRightHand;
}

}  // namespace

const char* calibration_posture_name(CalibrationPosture posture) {
  switch (posture) {
    case CalibrationPosture::kUpright:
      return "upright";
    case CalibrationPosture::kArmsOut:
      return "arms out";
    case CalibrationPosture::kTouchLeftShoulder:
      return "touch the left shoulder";
    case CalibrationPosture::kTouchRightShoulder:
      return "touch the right shoulder";
    case CalibrationPosture::kTurnWrists:
      return "turn the wrists";
    case CalibrationPosture::kBendElbows:
      return "bend the elbows";
  }
  return "?";
}

std::vector<TrackedDevices>& posture_samples(CalibrationSamples& samples,
                                             CalibrationPosture posture) {
  switch (posture) {
    case CalibrationPosture::kUpright:
      return samples.upright;
    case CalibrationPosture::kArmsOut:
      return samples.arms_out;
    case CalibrationPosture::kTouchLeftShoulder:
      return samples.touch_left_shoulder;
    case CalibrationPosture::kTouchRightShoulder:
      return samples.touch_right_shoulder;
    case CalibrationPosture::kTurnWrists:
      return samples.turn_wrists;
    case CalibrationPosture::kBendElbows:
      break;
  }
  return samples.bend_elbows;
}

PosturePerformer::PosturePerformer(const Skeleton& skeleton, HumanoidMap humanoid,
                                   const HeadsetModel& held, const PostureMotion& motion)
    : skeleton_(&skeleton),
      humanoid_(std::move(humanoid)),
      held_(held),
      motion_(motion),
      global_(static_cast<std::size_t>(skeleton.joint_count())) {}

Result<PosturePerformer> PosturePerformer::create(const Skeleton& skeleton, const Pose& reference,
                                                  const HeadsetModel& held,
                                                  const PostureMotion& motion) {
  auto humanoid = map_humanoid(skeleton);
  if (!humanoid)
    return Error{humanoid.error()};
  PosturePerformer p(skeleton, std::move(humanoid).value(), held, motion);
  compute_global_transforms(skeleton, reference, p.global_);
  const std::optional<detail::BodyAxes> body = detail::body_axes(p.humanoid_, p.global_);
  if (!body)
    return make_error("the reference pose gives no body directions");
  p.up_ = body->up;
  p.left_ = body->left;
  p.forward_ = body->forward;
  p.reference_ = reference;
  p.hanging_ = reference;
  for (const int side : {kLeft, kRight})
    p.turn_arm(side, -p.up_, p.hanging_);
  // The movements start from the reference's arms, whose hand axes the mounts are read in.
  compute_global_transforms(skeleton, reference, p.global_);
  for (const int side : {kLeft, kRight}) {
    const std::optional<detail::HandAxes> hand =
        detail::hand_axes(p.humanoid_, p.global_, *body, side);
    if (!hand) {
      return make_error(std::string("the reference pose's ") + (side == kLeft ? "left" : "right") +
                        " forearm has no length or points forward");
    }
    HangingArm& arm = p.arms_[side];
    arm.distal = hand->distal;
    arm.radial = hand->radial;
    arm.palmar = hand->palmar;
    arm.forearm_rotation = p.global_[p.humanoid_[lower_arm(side)]].rotation;
    arm.hand_rotation = p.global_[p.humanoid_[hand_joint(side)]].rotation;
  }
  return p;
}

void PosturePerformer::turn_arm(int side, glm::vec3 direction, Pose& pose) {
  compute_global_transforms(*skeleton_, pose, global_);
  const JointIndex upper = humanoid_[upper_arm(side)];
  const glm::vec3 now = glm::normalize(global_[humanoid_[hand_joint(side)]].translation_m -
                                       global_[upper].translation_m);
  set_global_rotation(*skeleton_, global_, upper,
                      glm::normalize(glm::rotation(now, direction) * global_[upper].rotation),
                      pose);
}

Status PosturePerformer::pose_at(CalibrationPosture posture, double t_s, Pose& pose) {
  pose = hanging_;
  switch (posture) {
    case CalibrationPosture::kUpright:
      return {};
    case CalibrationPosture::kArmsOut:
      turn_arm(kLeft, left_, pose);
      turn_arm(kRight, -left_, pose);
      return {};
    case CalibrationPosture::kTouchLeftShoulder:
    case CalibrationPosture::kTouchRightShoulder: {
      const int touched = posture == CalibrationPosture::kTouchLeftShoulder ? kLeft : kRight;
      const int side = 1 - touched;
      compute_global_transforms(*skeleton_, pose, global_);
      const glm::vec3 grip_m = global_[humanoid_[upper_arm(touched)]].translation_m +
                               motion_.palm_above_shoulder_m[side] * up_;
      // Palm down, the fingers out over the shoulder; the grip's axes (tracked_devices.h).
      const glm::vec3 distal = touched == kLeft ? left_ : -left_;
      const glm::vec3 palmar = -up_;
      const glm::vec3 radial =
          side == kLeft ? glm::cross(palmar, distal) : glm::cross(distal, palmar);
      const glm::vec3 x = side == kLeft ? palmar : -palmar;
      const glm::quat grip_rotation = glm::quat_cast(glm::mat3(x, -distal, -radial));
      const DeviceMount& mount = held_.grip[side];
      const glm::quat hand_rotation = grip_rotation * glm::conjugate(mount.in_joint.rotation);
      const glm::vec3 wrist_m = grip_m - hand_rotation * mount.in_joint.translation_m;
      const LimbChain chain{humanoid_[upper_arm(side)], humanoid_[lower_arm(side)],
                            humanoid_[hand_joint(side)]};
      LimbIkSolver ik(-up_);
      if (!meet_limb_goal(*skeleton_, chain, ik, wrist_m, hand_rotation, pose, global_).reached) {
        return make_error(std::string("the ") + (side == kLeft ? "left" : "right") +
                          " hand cannot reach the other shoulder");
      }
      return {};
    }
    case CalibrationPosture::kTurnWrists: {
      pose = reference_;
      compute_global_transforms(*skeleton_, pose, global_);
      const double phase = kTwoPi * t_s / kWristCirclePeriodS;
      for (const int side : {kLeft, kRight}) {
        const HangingArm& arm = arms_[side];
        const glm::quat turn =
            glm::angleAxis(motion_.wrist_flexion_rad * static_cast<float>(std::sin(phase)),
                           arm.radial) *
            glm::angleAxis(motion_.wrist_deviation_rad * static_cast<float>(std::cos(phase)),
                           arm.palmar);
        set_global_rotation(*skeleton_, global_, humanoid_[hand_joint(side)],
                            glm::normalize(turn * arm.hand_rotation), pose);
      }
      return {};
    }
    case CalibrationPosture::kBendElbows: {
      pose = reference_;
      compute_global_transforms(*skeleton_, pose, global_);
      const double phase = kTwoPi * t_s / kElbowBendPeriodS;
      const float bend = motion_.elbow_bend_rad * 0.5f * static_cast<float>(1.0 - std::cos(phase));
      for (const int side : {kLeft, kRight}) {
        const HangingArm& arm = arms_[side];
        // About distal x radial the forearm turns towards the thumb: forward and up.
        const glm::quat turn = glm::angleAxis(bend, glm::cross(arm.distal, arm.radial));
        set_global_rotation(*skeleton_, global_, humanoid_[lower_arm(side)],
                            glm::normalize(turn * arm.forearm_rotation), pose);
      }
      return {};
    }
  }
  return {};
}

TrackedDevices PosturePerformer::devices_of(const Pose& pose) {
  compute_global_transforms(*skeleton_, pose, global_);
  return derive_tracked_devices(*skeleton_, global_, held_);
}

Result<std::vector<TrackedDevices>> PosturePerformer::perform(CalibrationPosture posture,
                                                              int frames, double rate_hz) {
  std::vector<TrackedDevices> out;
  out.reserve(static_cast<std::size_t>(std::max(frames, 0)));
  Pose pose = hanging_;
  for (int i = 0; i < frames; ++i) {
    if (Status posed = pose_at(posture, i / rate_hz, pose); !posed)
      return make_error(std::string(calibration_posture_name(posture)) + ": " + posed.error());
    out.push_back(devices_of(pose));
  }
  return out;
}

Result<CalibrationSamples> PosturePerformer::perform_all(int frames, double rate_hz) {
  CalibrationSamples samples;
  for (int p = 0; p < kCalibrationPostureCount; ++p) {
    const auto posture = static_cast<CalibrationPosture>(p);
    auto performed = perform(posture, frames, rate_hz);
    if (!performed)
      return Error{performed.error()};
    posture_samples(samples, posture) = std::move(performed).value();
  }
  return samples;
}

}  // namespace egoreach::tracking
