#include "egoreach/core/tracking/headset_replay.h"

#include <algorithm>
#include <optional>
#include <vector>

#include "egoreach/core/body/body_state.h"
#include "egoreach/core/task/self_contact.h"
#include "egoreach/core/tracking/calibration_postures.h"

namespace egoreach::tracking {
namespace {

// Each hand's offset from the grip movements performed from `calibration` with `worn`.
Result<std::array<GripOffset, kHandCount>> measure_grips(const BvhMotion& motion,
                                                         const Pose& calibration,
                                                         const HeadsetModel& worn) {
  auto performer = PosturePerformer::create(motion.skeleton, calibration, worn);
  if (!performer)
    return Error{performer.error()};
  const double rate_hz = 1.0 / motion.frame_time_s;
  const int frames = static_cast<int>(kGripPostureS * rate_hz);
  auto turn = performer.value().perform(CalibrationPosture::kTurnWrists, frames, rate_hz);
  auto bend = performer.value().perform(CalibrationPosture::kBendElbows, frames, rate_hz);
  if (!turn || !bend)
    return Error{!turn ? turn.error() : bend.error()};
  std::array<GripOffset, kHandCount> offsets{};
  for (const int side : {kLeft, kRight}) {
    auto offset = measure_grip_offset(grip_samples(turn.value(), side),
                                      grip_samples(bend.value(), side), side);
    if (!offset)
      return Error{offset.error()};
    offsets[side] = offset.value();
  }
  return offsets;
}

}  // namespace

const char* arm_joint_name(ArmJoint joint) {
  switch (joint) {
    case ArmJoint::kShoulder:
      return "shoulder";
    case ArmJoint::kElbow:
      return "elbow";
    case ArmJoint::kWrist:
      return "wrist";
  }
  return "?";
}

Result<ReplayResult> replay_through_headset(
    const BvhMotion& motion, const ReplayOptions& options,
    const std::function<void(int frame, const Pose& reconstructed)>& on_frame) {
  const Skeleton& skeleton = motion.skeleton;
  if (motion.frame_count < 1)
    return make_error("the motion has no frame to calibrate in");
  const Pose calibration = motion.pose_at(0);
  auto model = make_headset_model(skeleton, calibration, options.headset);
  if (!model)
    return make_error("frame 0: " + model.error());
  HeadsetModel worn = model.value();
  hold_grips(options.held, worn);
  ReplayResult result;
  for (const int side : {kLeft, kRight}) {
    result.held_grips[side] =
        held_grip_offset(nominal_grip_offset(options.headset.geometry, side), options.held);
  }
  if (options.measure_grips) {
    auto measured = measure_grips(motion, calibration, worn);
    if (!measured)
      return make_error("frame 0: " + measured.error());
    result.measured_grips = measured.value();
    if (Status mounted = mount_grips(skeleton, calibration, measured.value(), model.value());
        !mounted)
      return make_error("frame 0: " + mounted.error());
  }
  auto solver = UpperBodySolver::create(skeleton, calibration, model.value(), options.solver);
  if (!solver)
    return make_error("frame 0: " + solver.error());
  const HumanoidMap& humanoid = solver.value().humanoid();

  const int joints = skeleton.joint_count();
  JointTracks recorded{joints, {}};
  JointTracks reconstructed{joints, {}};
  recorded.positions_m.reserve(static_cast<std::size_t>(motion.frame_count) * joints);
  reconstructed.positions_m.reserve(recorded.positions_m.capacity());
  std::vector<RigidTransform> global(joints);
  Pose pose = calibration;
  Pose rebuilt = calibration;

  std::optional<BodyState> recorded_body, rebuilt_body;
  EgocentricCoordinates scratch;
  if (options.body) {
    recorded_body.emplace(*options.body, BodyState::Detail::kSurface);
    rebuilt_body.emplace(*options.body, BodyState::Detail::kSurface);
    reserve_coordinates(*options.body, scratch);
  }
  for (int frame = 0; frame < motion.frame_count; ++frame) {
    motion.pose_at(frame, pose);
    compute_global_transforms(skeleton, pose, global);
    const TrackedDevices devices = derive_tracked_devices(skeleton, global, worn);
    const UpperBodyReport& report = solver.value().solve(devices, rebuilt);
    const std::span<const RigidTransform> solved = solver.value().global();
    for (int j = 0; j < joints; ++j) {
      recorded.positions_m.push_back(global[j].translation_m);
      reconstructed.positions_m.push_back(solved[j].translation_m);
    }
    for (const int side : {kLeft, kRight})
      result.unreached_frames[side] += report.wrist_reached[side] ? 0 : 1;
    if (options.body) {
      recorded_body->update(*options.body, global);
      rebuilt_body->update(*options.body, solved);
      for (const int side : {kLeft, kRight}) {
        const Effector hand = side == kLeft ? Effector::kLeftHand : Effector::kRightHand;
        const bool before =
            task::detect_self_contact(*options.body, *recorded_body, hand, scratch).touching;
        const bool after =
            task::detect_self_contact(*options.body, *rebuilt_body, hand, scratch).touching;
        ContactAgreement& c = result.contacts[side];
        c.recorded_frames += before ? 1 : 0;
        c.reconstructed_frames += after ? 1 : 0;
        c.kept_frames += before && after ? 1 : 0;
      }
    }
    if (on_frame)
      on_frame(frame, rebuilt);
  }

  const auto pair = [&](HumanoidJoint left, HumanoidJoint right) {
    return std::array<int, 2>{humanoid[left], humanoid[right]};
  };
  const std::array<std::array<int, 2>, kArmJointCount> arm = {
      pair(HumanoidJoint::kLeftUpperArm, HumanoidJoint::kRightUpperArm),
      pair(HumanoidJoint::kLeftLowerArm, HumanoidJoint::kRightLowerArm),
      pair(HumanoidJoint::kLeftHand, HumanoidJoint::kRightHand)};
  std::vector<int> alignment;
  for (const auto& sides : arm)
    alignment.insert(alignment.end(), sides.begin(), sides.end());
  const int max_lag = std::min(options.max_lag_frames, motion.frame_count - 1);
  result.accuracy = compare_tracks(recorded, reconstructed, alignment, max_lag);
  for (int a = 0; a < kArmJointCount; ++a) {
    result.arm_joints[a] =
        pooled_errors(recorded, reconstructed, result.accuracy.lag_frames, arm[a]);
  }
  return result;
}

}  // namespace egoreach::tracking
