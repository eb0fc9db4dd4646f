#pragma once
// What a headset reports in one frame, as OpenXR defines it: the head (the VIEW space, the
// pose between the eyes), both controllers' grip and aim poses, optional Vive trackers
// (revision 1 of XR_HTCX_vive_tracker_interaction: elbows, chest, waist) and optional
// XR_EXT_hand_tracking joints (26 per hand, OpenXR's order).
//
// Frames: world is the OpenXR STAGE (or LOCAL) space: right-handed, Y up, metres. Device
// orientations follow OpenXR's conventions for each space:
// - head (VIEW): -Z forward, +Y up, +X right;
// - grip: origin at the palm's centroid when the hand holds the controller; +X the palm's
//   normal with the hand open (out of the left palm, into the right one), -Z along the
//   tube the closed fingers form, from the little finger to the thumb, +Y = Z x X;
// - aim: the pointing ray, -Z forward, +Y up, +X right;
// - hand joints: -Z from the joint towards the finger tip along the bone, +Y out of the
//   back of the hand (the nail side), +X = Y x Z;
// - trackers (their own frame, which the extension leaves to the device): +Y along the
//   segment towards the body's centre (the shoulder for an elbow tracker, the head for the
//   chest and waist), +Z out of the skin, +X = Y x Z.
// A pose with valid == false carries no information this frame (not tracked, not worn or
// not offered by the runtime).

#include <array>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace egoreach::tracking {

struct DevicePose {
  glm::vec3 position_m{0.0f};
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
  bool valid = false;
};

// Index of the hand in the per-hand arrays, as OpenXR's /user/hand/left and right.
inline constexpr int kLeft = 0;
inline constexpr int kRight = 1;
inline constexpr int kHandCount = 2;

// Vive tracker roles the upper-body solver uses.
enum class TrackerRole : int { kLeftElbow, kRightElbow, kChest, kWaist };
inline constexpr int kTrackerRoleCount = 4;
// "left_elbow", "right_elbow", "chest", "waist": the role's name in the extension's path
// /user/vive_tracker_htcx/role/<name>.
const char* tracker_role_name(TrackerRole role);

// XrHandJointEXT, in its order.
enum class HandJoint : int {
  kPalm,
  kWrist,
  kThumbMetacarpal,
  kThumbProximal,
  kThumbDistal,
  kThumbTip,
  kIndexMetacarpal,
  kIndexProximal,
  kIndexIntermediate,
  kIndexDistal,
  kIndexTip,
  kMiddleMetacarpal,
  kMiddleProximal,
  kMiddleIntermediate,
  kMiddleDistal,
  kMiddleTip,
  kRingMetacarpal,
  kRingProximal,
  kRingIntermediate,
  kRingDistal,
  kRingTip,
  kLittleMetacarpal,
  kLittleProximal,
  kLittleIntermediate,
  kLittleDistal,
  kLittleTip,
};
inline constexpr int kHandJointCount = 26;  // XR_HAND_JOINT_COUNT_EXT

// One hand's joints (XrHandJointLocationsEXT): valid when the runtime tracks the hand.
struct HandJoints {
  std::array<DevicePose, kHandJointCount> joints{};
  std::array<float, kHandJointCount> radii_m{};
  bool valid = false;
};

struct TrackedDevices {
  DevicePose head;
  std::array<DevicePose, kHandCount> grip{};
  std::array<DevicePose, kHandCount> aim{};
  std::array<DevicePose, kTrackerRoleCount> trackers{};  // indexed by TrackerRole
  std::array<HandJoints, kHandCount> hands{};

  const DevicePose& tracker(TrackerRole role) const { return trackers[static_cast<int>(role)]; }
  DevicePose& tracker(TrackerRole role) { return trackers[static_cast<int>(role)]; }
};

}  // namespace egoreach::tracking
