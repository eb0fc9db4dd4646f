#pragma once
// The controller-to-wrist offset of each hand (SPEC section 3): where the wrist joint and the
// hand's anatomical axes sit in the grip's frame, as this patient holds the controller.
// OpenXR puts the grip's origin at the palm's centroid, but a hand holds the handle deeper or
// shallower, slid along it or turned in the fist; HeadsetGeometry's default is a typical
// adult's hold. The held postures of the calibration cannot see it: an arm held still is one
// rigid body from the grip to the shoulder, so the wrist could sit anywhere along the forearm
// for the same samples (its depth trades with the forearm's length). Only a joint that moves
// between the grip and the shoulder shows where it is, hence two short moving postures:
//
// - turn the wrists (the wrist's position): the forearms still (hanging at the sides or
//   resting on the thighs), each hand bends at the wrist, forward and back and side to side,
//   or turns palm up and down. The wrist joint's centre is the point of the grip's frame
//   that stays put: the least-squares w of p_i + R_i w = c over the samples (p_i, R_i the
//   grip's pose, c the unknown fixed point), c eliminated: (R_i - R_mean) w = p_mean - p_i.
//   A turn about one axis leaves w free along that axis, so the hand must turn about two:
//   the smallest eigenvalue of sum (R_i - R_mean)^T (R_i - R_mean) / n, the variance of the
//   angle about the least-turned axis, must reach kMinWristTurnRad^2.
// - bend the elbows (the forearm's direction and the roll about it): the upper arms hanging
//   still, thumbs forward, each elbow bends (the hand up towards the shoulder) and
//   straightens. The grip turns about the elbow's flexion axis: the principal axis of the
//   samples' rotations from their mean, which a least-squares fixed point (as above, in the
//   plane across the axis) places in the grip's frame. The elbow is the foot of the
//   perpendicular from the wrist to that axis (the forearm is perpendicular to it), so the
//   forearm runs from it to the wrist: the hand's distal axis, which the upper-body solver's
//   swivel rule reads (the wrist is straight in the calibration pose). With the thumb
//   forward the palm faces the thigh, along the flexion axis: that gives the palm's normal,
//   the roll about the forearm; the radial axis completes the frame. The bend must span
//   kMinElbowBendRad.
// Either posture is refused when the fixed point moved (its RMS residual over
// kMaxPivotResidualM: the forearm or the upper arm did not stay still), when the wrist is
// further than kMaxWristFromGripM from the grip or the forearm's length (wrist to the
// flexion axis) is outside [0.12, 0.5] m.
// The estimate assumes the wrist turns about one centre and the elbow about one axis; real
// joints' centres wander by millimetres, which the residual bound tolerates.
// Frames: grip (tracked_devices.h), world; units: metres, radians.

#include <array>
#include <span>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "egoreach/core/result.h"
#include "egoreach/core/skeleton/pose.h"
#include "egoreach/core/skeleton/skeleton.h"
#include "egoreach/core/tracking/headset_model.h"
#include "egoreach/core/tracking/tracked_devices.h"

namespace egoreach::tracking {

inline constexpr float kMinWristTurnRad = 0.0698f;  // 4 degrees (standard deviation)
inline constexpr float kMinElbowBendRad = 0.349f;   // 20 degrees from least to most bent
inline constexpr float kMaxPivotResidualM = 0.01f;
inline constexpr float kMaxWristFromGripM = 0.15f;

// One hand's offset in its grip's frame: the wrist joint's centre and the hand's anatomical
// axes (unit; distal: wrist to knuckles, radial: to the thumb, palmar: out of the palm).
struct GripOffset {
  glm::vec3 wrist_in_grip_m{0.0f};
  glm::vec3 distal{0.0f};
  glm::vec3 radial{0.0f};
  glm::vec3 palmar{0.0f};
};

// HeadsetGeometry's default hold (wrist_in_grip_m; distal -Y, radial -Z, palmar +X on the
// left and -X on the right).
GripOffset nominal_grip_offset(const HeadsetGeometry& geometry, int side);

// The offset of `side`'s hand from the grip's samples of the two moving postures (invalid
// samples are skipped). Errors name the posture and the hand.
Result<GripOffset> measure_grip_offset(std::span<const DevicePose> wrist_turn,
                                       std::span<const DevicePose> elbow_bend, int side);

// The grip poses of `side` in a posture's samples, for measure_grip_offset.
std::vector<DevicePose> grip_samples(std::span<const TrackedDevices> samples, int side);

// Mounts both grips on the Hand joints of `skeleton` at `offsets`, the hand's axes read in
// `reference_pose` as make_headset_model reads them (upright, thumbs forward); the aim stays
// on the grip. Fails as make_headset_model does for a pose without body directions.
Status mount_grips(const Skeleton& skeleton, const Pose& reference_pose,
                   const std::array<GripOffset, kHandCount>& offsets, HeadsetModel& model);

// How a patient holds the controller off the default, in the default grip's frame: slid
// depth_m towards the fingers along the hand (the grip's -Y) and lateral_m along the handle
// towards the thumb (-Z), then turned by yaw about the hand's long axis (Y), pitch about the
// palm's normal (X) and roll about the handle (Z): R = Ry(yaw) Rx(pitch) Rz(roll). The same
// numbers for both hands, in each grip's own frame.
struct GripHold {
  float depth_m = 0.0f;
  float lateral_m = 0.0f;
  float roll_rad = 0.0f;
  float pitch_rad = 0.0f;
  float yaw_rad = 0.0f;
};

// The held grip's frame in the default grip's frame.
RigidTransform grip_hold_transform(const GripHold& hold);
// The offset of a grip held as `hold` on a hand whose default offset is `nominal`.
GripOffset held_grip_offset(const GripOffset& nominal, const GripHold& hold);
// Both grip mounts of `model` moved as held (the aim moves with its grip).
void hold_grips(const GripHold& hold, HeadsetModel& model);
// "depth_m,lateral_m,roll_deg,pitch_deg,yaw_deg", e.g. "0.01,0,0,10,0"; shifts within
// +-0.05 m, angles within +-45 degrees. Errors name the field.
Result<GripHold> parse_grip_hold(std::string_view text);

}  // namespace egoreach::tracking
