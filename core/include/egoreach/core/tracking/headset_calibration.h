#pragma once
// The short calibration in the headset (SPEC section 3): the patient sits upright, holds
// four postures for a moment each and makes two short movements, and the headset's samples
// give the patient's proportions and how each hand holds its controller, from which the
// skeleton, its seated calibration pose, the device mounts and the body model are built for
// the upper-body solver and the motion pipeline.
//
// The postures, as the game asks for them:
// 1. upright: sitting upright, looking straight ahead, arms hanging at the sides;
// 2. arms out: both arms straight out to the sides at shoulder height, palms down;
// 3. touch each shoulder: the palm of the opposite hand, holding its controller, laid on
//    top of the shoulder (the right hand on the left shoulder, then the left hand on the
//    right shoulder), the touched arm hanging;
// 4. turn the wrists: the forearms still, each hand bends at the wrist forward and back and
//    side to side (or turns palm up and down), a few slow circles;
// 5. bend the elbows: the upper arms hanging still, thumbs forward, each elbow bends (the
//    hand up towards the shoulder) and straightens, a few times.
// The affected arm may do less: a few degrees of wrist turn (kMinWristTurnRad) and a
// partial elbow bend (kMinElbowBendRad) are enough (grip_offset.h).
// What each gives:
// - eye position and facing (upright): the head joint sits behind the eyes by the head
//   mount of headset_model.h; the trunk's direction and the seat below;
// - each hand's controller-to-wrist offset (the two movements, grip_offset.h): the wrist's
//   centre in the grip's frame, and the forearm's direction and the palm's normal, which
//   the grip's mount on the calibrated skeleton then carries;
// - shoulders (touches): the shoulder joint's centre lies kShoulderBelowPalmM below the
//   touching grip's origin (the palm on the skin over the acromion, the joint's centre in
//   the humeral head below it); the shoulder width is their distance;
// - arm lengths (arms out): from each shoulder to the wrist joint, placed in the grip by the
//   measured offset; an arm that cannot be held straight (a contracture, a paresis)
//   measures short, and the bones are the same length on both sides, so both arms take the
//   longer one; split between upper arm and forearm in Drillis & Contini's ratio
//   (0.186 : 0.146);
// - stature: the longer arm, shoulder to wrist, is 0.332 of it (Drillis & Contini's upper
//   arm and forearm, as the default humanoid has them), which scales what the headset cannot
//   see (the spine below the shoulders, the hands' length, the legs). Not the span between
//   the wrists: it adds the shoulder width, a share of the stature that varies more (the
//   default humanoid's 0.259 between its upper-arm joints, against the 0.12 that an arm span
//   equal to the stature would leave, read it 18 % tall).
// The eyes' offset is HeadsetGeometry's.
// A held posture's samples are summarised by their median positions and mean orientations,
// so a few frames of jitter or a glance aside do not count.
// Units: metres; frame: the OpenXR STAGE space (y = 0 on the floor), Y up.

#include <array>
#include <vector>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/result.h"
#include "egoreach/core/skeleton/pose.h"
#include "egoreach/core/skeleton/skeleton.h"
#include "egoreach/core/tracking/grip_offset.h"
#include "egoreach/core/tracking/headset_model.h"
#include "egoreach/core/tracking/tracked_devices.h"

namespace egoreach::tracking {

inline constexpr float kShoulderBelowPalmM = 0.05f;

struct CalibrationSamples {
  std::vector<TrackedDevices> upright;
  std::vector<TrackedDevices> arms_out;
  std::vector<TrackedDevices> touch_left_shoulder;   // the right hand on the left shoulder
  std::vector<TrackedDevices> touch_right_shoulder;  // the left hand on the right shoulder
  std::vector<TrackedDevices> turn_wrists;
  std::vector<TrackedDevices> bend_elbows;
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
  HeadsetModel mounts;    // where the devices sit on that skeleton, the grips as measured
  std::array<GripOffset, kHandCount> grips{};  // each hand's measured offset
  BodyModel body;                              // the body surface from the proportions
};

// Fails, naming the posture, when a posture has no sample with the devices it needs, when a
// movement cannot determine a hand's offset (measure_grip_offset), or when what it gives is not a
// seated adult's (eyes 0.8 to 2 m above the floor, shoulders 0.2 to 0.6 m apart, arms 0.35 to 1 m
// long, the arms-out wrists apart by more than the shoulders, a shoulder below the eyes).
Result<HeadsetCalibration> calibrate_in_headset(const CalibrationSamples& samples,
                                                const HeadsetOptions& options = {});

}  // namespace egoreach::tracking
