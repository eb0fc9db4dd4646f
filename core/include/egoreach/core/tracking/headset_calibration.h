#pragma once
// The short calibration in the headset (SPEC section 3): the patient sits upright and holds
// three postures for a moment each, and the headset's samples give the patient's
// proportions, from which the skeleton, its seated calibration pose, the device mounts and
// the body model are built for the upper-body solver and the motion pipeline.
//
// The postures, as the game asks for them:
// 1. upright: sitting upright, looking straight ahead, arms hanging at the sides;
// 2. arms out: both arms straight out to the sides at shoulder height, palms down;
// 3. touch each shoulder: the palm of the opposite hand, holding its controller, laid on
//    top of the shoulder (the right hand on the left shoulder, then the left hand on the
//    right shoulder), the touched arm hanging.
// What each gives:
// - eye position and facing (upright): the head joint sits behind the eyes by the head
//   mount of headset_model.h; the trunk's direction and the seat below;
// - shoulders (touches): the shoulder joint's centre lies kShoulderBelowPalmM below the
//   touching grip's origin (the palm on the skin over the acromion, the joint's centre in
//   the humeral head below it); the shoulder width is their distance;
// - arm lengths (arms out): from each shoulder to the wrist joint behind its grip; an arm
//   that cannot be held straight (a contracture, a paresis) measures short, and the bones
//   are the same length on both sides, so both arms take the longer one; split between
//   upper arm and forearm in Drillis & Contini's ratio (0.186 : 0.146);
// - stature: the span between the wrists is 0.784 of it (the arm span equals the stature
//   and each hand is 0.108 of it), which scales what the headset cannot see (the spine
//   below the shoulders, the legs) from the default humanoid.
// The grips' and the eyes' offsets are those of HeadsetGeometry: OpenXR defines where the
// grip sits in the hand, and the postures cannot see the wrist inside it.
// A posture's samples are summarised by their median positions and mean orientations, so a
// few frames of jitter or a glance aside do not count.
// Units: metres; frame: the OpenXR STAGE space (y = 0 on the floor), Y up.

#include <array>
#include <vector>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/result.h"
#include "egoreach/core/skeleton/pose.h"
#include "egoreach/core/skeleton/skeleton.h"
#include "egoreach/core/tracking/headset_model.h"
#include "egoreach/core/tracking/tracked_devices.h"

namespace egoreach::tracking {

inline constexpr float kShoulderBelowPalmM = 0.05f;

struct CalibrationSamples {
  std::vector<TrackedDevices> upright;
  std::vector<TrackedDevices> arms_out;
  std::vector<TrackedDevices> touch_left_shoulder;   // the right hand on the left shoulder
  std::vector<TrackedDevices> touch_right_shoulder;  // the left hand on the right shoulder
};

struct BodyProportions {
  float eye_height_m = 0.0f;  // above the floor, seated
  float stature_m = 0.0f;     // standing height
  float shoulder_width_m = 0.0f;
  std::array<float, kHandCount> measured_arm_m{};  // shoulder to wrist, as each arm held out
  float upper_arm_m = 0.0f;
  float forearm_m = 0.0f;
};

struct HeadsetCalibration {
  BodyProportions proportions;
  Skeleton skeleton;      // canonical joint names (default_humanoid.h), the patient's lengths
  Pose calibration_pose;  // seated upright, arms hanging, where the patient sat
  HeadsetModel mounts;    // where the devices sit on that skeleton
  BodyModel body;         // the body surface from the proportions
};

// Fails, naming the posture, when a posture has no sample with the devices it needs, or
// when what it gives is not a seated adult's (eyes 0.8 to 2 m above the floor, shoulders
// 0.2 to 0.6 m apart, arms 0.35 to 1 m long, the arms-out wrists apart by more than the
// shoulders, a shoulder below the eyes).
Result<HeadsetCalibration> calibrate_in_headset(const CalibrationSamples& samples,
                                                const HeadsetOptions& options = {});

}  // namespace egoreach::tracking
