#pragma once
// Where a headset's devices sit on a body: the eyes on the head, each controller's grip on
// the wrist, the aim ray on the grip, trackers strapped on the limbs and trunk, hand-tracking
// joints on the wrist. derive_tracked_devices() turns a body pose into what a headset would
// report for it (for `egoreach-cli track`, the simulated runtime's replay of a BVH file and
// tests); the upper-body solver inverts the same mounts.
//
// Each mount is a rigid transform in the frame of the joint it hangs from, computed once for
// a skeleton from anatomical distances (HeadsetGeometry) read in a reference pose in which
// the body is upright and its thumbs point forward (a T-pose with the palms down, or the
// arms hanging at the sides, seated or standing), so that any rig's joint frames work.
// Units: metres, radians; frames: see tracked_devices.h.

#include <array>
#include <span>

#include "egoreach/core/result.h"
#include "egoreach/core/skeleton/humanoid.h"
#include "egoreach/core/skeleton/pose.h"
#include "egoreach/core/skeleton/skeleton.h"
#include "egoreach/core/tracking/tracked_devices.h"

namespace egoreach::tracking {

// Anatomical placement of the devices, for a typical adult. Directions are the body's in the
// reference pose: forward, up, and, for a hand, distal (wrist to middle knuckle), radial
// (towards the thumb) and palmar (out of the palm).
struct HeadsetGeometry {
  // The eyes' centre from the head joint, which rigs put at the base of the skull (the
  // atlanto-occipital joint): the pupils are about 8 cm in front of it and 5 cm above.
  float eye_forward_m = 0.08f;
  float eye_up_m = 0.05f;
  // The grip's origin from the wrist joint: the palm's centroid around the controller's
  // handle, 6 cm along the hand and 2.5 cm in front of the palm's bones.
  float grip_distal_m = 0.06f;
  float grip_palmar_m = 0.025f;
  // The aim ray: from the top of the handle (3 cm from the grip towards the thumb), tilted
  // from the handle's axis towards the fingers by 50 degrees, as a hand points a controller.
  float aim_radial_m = 0.03f;
  float aim_tilt_rad = 0.8726646f;
  // An elbow tracker on the back of the upper arm, 80 % of the way from shoulder to elbow,
  // 5 cm from the bone; the chest tracker on the sternum and the waist tracker on the belt
  // buckle, each 10 cm in front of and 5 cm above its joint (Chest, Hips).
  float elbow_tracker_fraction = 0.8f;
  float elbow_tracker_out_m = 0.05f;
  float trunk_tracker_forward_m = 0.10f;
  float trunk_tracker_up_m = 0.05f;
  // Forearm length of the adult hand the hand-tracking joints are laid out for: a rig's
  // hand is scaled by its own forearm length over this one.
  float reference_forearm_m = 0.26f;
};

// Which optional devices a headset model reports.
struct HeadsetOptions {
  HeadsetGeometry geometry;
  std::array<bool, kTrackerRoleCount> trackers{};  // indexed by TrackerRole
  bool hand_tracking = false;
};

// A device rigidly attached to a joint: its world pose is global[joint] * in_joint.
struct DeviceMount {
  JointIndex joint = kNoJoint;  // kNoJoint: the device is not worn
  RigidTransform in_joint;      // the device's frame in the joint's frame
};

struct HeadsetModel {
  DeviceMount head;                                       // on the Head joint
  std::array<DeviceMount, kHandCount> grip{};             // on the Hand joints
  std::array<RigidTransform, kHandCount> aim_in_grip{};   // the aim pose in the grip's frame
  std::array<DeviceMount, kTrackerRoleCount> trackers{};  // elbows on UpperArm, chest, waist
  // Hand-tracking joints on the Hand joint; joint == kNoJoint when hand tracking is off.
  std::array<std::array<DeviceMount, kHandJointCount>, kHandCount> hand_joints{};
  std::array<std::array<float, kHandJointCount>, kHandCount> hand_joint_radii_m{};
};

// Mounts for `skeleton` from `options`, read in `reference_pose` (see above). Fails when the
// rig lacks a humanoid role (map_humanoid), or when the reference pose gives no body
// directions (shoulders on top of each other, head on the hips, a hand along the forward
// direction).
Result<HeadsetModel> make_headset_model(const Skeleton& skeleton, const Pose& reference_pose,
                                        const HeadsetOptions& options = {});

// The wrist joint's position in the grip's frame that HeadsetGeometry implies: proximal
// (+Y) by grip_distal_m and behind the palm by grip_palmar_m (-X on the left, +X on the
// right). The same for every rig.
glm::vec3 wrist_in_grip_m(const HeadsetGeometry& geometry, int side);

// The device's world pose on a body posed as `global`.
DevicePose mounted_pose(const DeviceMount& mount, std::span<const RigidTransform> global);

// What a headset worn as `model` reports for the body pose `global` (forward kinematics of
// `skeleton`, compute_global_transforms): every worn device valid, the others not.
// Allocation-free.
TrackedDevices derive_tracked_devices(const Skeleton& skeleton,
                                      std::span<const RigidTransform> global,
                                      const HeadsetModel& model);

}  // namespace egoreach::tracking
