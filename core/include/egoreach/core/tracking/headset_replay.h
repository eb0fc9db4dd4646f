#pragma once
// A recorded motion replayed as a headset would see it, and reconstructed: each frame's
// devices derived from the recorded pose (headset_model.h), the pose rebuilt from those alone
// by the upper-body solver the games use, and the two compared joint by joint
// (tracking_accuracy.h) and by self-contact (task/self_contact.h). The recording's first
// frame is the calibration: the devices' mounts are read in it and the solver keeps it as the
// seated calibration pose, as if the patient had been calibrated there with the recording's
// own proportions. The recorded patient may hold the controllers off the default
// (ReplayOptions::held); the calibration then either assumes the default hold or measures
// each hand's offset (grip_offset.h) from the two grip movements performed from the first
// frame (calibration_postures.h, kGripPostureS each at the recording's rate).
// For `egoreach-cli track` and the accuracy tests.
// Units: metres, frames.

#include <array>
#include <functional>
#include <optional>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/motion/bvh.h"
#include "egoreach/core/result.h"
#include "egoreach/core/tracking/grip_offset.h"
#include "egoreach/core/tracking/headset_model.h"
#include "egoreach/core/tracking/tracking_accuracy.h"
#include "egoreach/core/tracking/upper_body_solver.h"

namespace egoreach::tracking {

// The joints the accuracy targets speak of (SPEC section 9), both sides together.
enum class ArmJoint : int { kShoulder, kElbow, kWrist };
inline constexpr int kArmJointCount = 3;
const char* arm_joint_name(ArmJoint joint);  // "shoulder", "elbow", "wrist"

struct ContactAgreement {
  int recorded_frames = 0;       // frames the recorded hand touches the recorded body
  int reconstructed_frames = 0;  // frames the reconstructed hand touches the reconstructed body
  int kept_frames = 0;           // frames touching in both
};

struct ReplayOptions {
  HeadsetOptions headset;
  UpperBodySettings solver;
  int max_lag_frames = 12;  // 0.1 s at 120 Hz
  // How the recorded patient holds the controllers: the devices are derived with the grips
  // moved so.
  GripHold held;
  // Whether the calibration measures the grips' offsets (otherwise it assumes the default).
  bool measure_grips = false;
  // The body for self-contacts (built for the motion's skeleton in its first frame); none:
  // contacts are not compared.
  const BodyModel* body = nullptr;
};

struct ReplayResult {
  AccuracyReport accuracy;                              // per joint of the motion's skeleton
  std::array<ErrorStats, kArmJointCount> arm_joints{};  // both sides pooled, at the same lag
  std::array<ContactAgreement, kHandCount> contacts{};
  std::array<int, kHandCount> unreached_frames{};  // frames the wrist stopped short
  // With measure_grips: each hand's measured offset, and the held one it should find.
  std::optional<std::array<GripOffset, kHandCount>> measured_grips;
  std::array<GripOffset, kHandCount> held_grips{};
};

inline constexpr double kGripPostureS = 2.5;  // each grip movement, replayed

// Calls on_frame(frame, reconstructed pose) for every frame, in order. Fails when the first
// frame is not a calibration pose (headset_model.h, upper_body_solver.h), naming the frame.
Result<ReplayResult> replay_through_headset(
    const BvhMotion& motion, const ReplayOptions& options,
    const std::function<void(int frame, const Pose& reconstructed)>& on_frame = {});

}  // namespace egoreach::tracking
