#include "egoreach/core/tracking/headset_model.h"

#include <cassert>

#include <glm/geometric.hpp>

#include "body_axes.h"

namespace egoreach::tracking {
namespace {

using detail::BodyAxes;
using detail::HandAxes;
using detail::rotation_from_axes;

// An open, flat adult hand in its anatomical frame (metres from the wrist joint: distal,
// radial, palmar), in XrHandJointEXT order, with each joint's radius. The thumb lies
// abducted in the palm's plane; metacarpal joints are at the bones' bases.
struct TemplateJoint {
  float distal_m, radial_m, palmar_m, radius_m;
};
constexpr std::array<TemplateJoint, kHandJointCount> kOpenHand = {{
    {0.050f, 0.000f, 0.000f, 0.020f},   // palm: the middle metacarpal's centre
    {0.000f, 0.000f, 0.000f, 0.020f},   // wrist
    {0.020f, 0.025f, 0.015f, 0.012f},   // thumb metacarpal
    {0.050f, 0.050f, 0.020f, 0.010f},   // thumb proximal
    {0.075f, 0.065f, 0.020f, 0.009f},   // thumb distal
    {0.095f, 0.075f, 0.015f, 0.008f},   // thumb tip
    {0.010f, 0.015f, 0.000f, 0.011f},   // index metacarpal
    {0.095f, 0.025f, 0.000f, 0.010f},   // index proximal
    {0.135f, 0.027f, 0.000f, 0.009f},   // index intermediate
    {0.160f, 0.028f, 0.000f, 0.008f},   // index distal
    {0.180f, 0.029f, 0.000f, 0.007f},   // index tip
    {0.010f, 0.000f, 0.000f, 0.011f},   // middle metacarpal
    {0.100f, 0.000f, 0.000f, 0.010f},   // middle proximal
    {0.145f, 0.000f, 0.000f, 0.009f},   // middle intermediate
    {0.172f, 0.000f, 0.000f, 0.008f},   // middle distal
    {0.192f, 0.000f, 0.000f, 0.007f},   // middle tip
    {0.010f, -0.015f, 0.000f, 0.011f},  // ring metacarpal
    {0.095f, -0.020f, 0.000f, 0.010f},  // ring proximal
    {0.137f, -0.022f, 0.000f, 0.009f},  // ring intermediate
    {0.163f, -0.023f, 0.000f, 0.008f},  // ring distal
    {0.182f, -0.024f, 0.000f, 0.007f},  // ring tip
    {0.010f, -0.025f, 0.000f, 0.010f},  // little metacarpal
    {0.085f, -0.040f, 0.000f, 0.009f},  // little proximal
    {0.118f, -0.045f, 0.000f, 0.008f},  // little intermediate
    {0.138f, -0.048f, 0.000f, 0.007f},  // little distal
    {0.155f, -0.050f, 0.000f, 0.006f},  // little tip
}};

// The joint each template joint's bone points to (its -Z): the next joint of its finger;
// a tip keeps its distal bone's direction; palm and wrist point along the hand.
int bone_end(int joint) {
  if (joint <= static_cast<int>(HandJoint::kWrist))
    return -1;
  const bool tip = (joint - static_cast<int>(HandJoint::kThumbTip)) % 5 == 0 &&
                   joint >= static_cast<int>(HandJoint::kThumbTip);
  return tip ? joint - 1 : joint + 1;
}

// The mount expressing a world pose (position, rotation) in `joint`'s frame.
DeviceMount mount_on(JointIndex joint, std::span<const RigidTransform> global, glm::vec3 position_m,
                     glm::quat rotation) {
  const RigidTransform& g = global[joint];
  DeviceMount mount;
  mount.joint = joint;
  mount.in_joint.rotation = glm::normalize(glm::conjugate(g.rotation) * rotation);
  mount.in_joint.translation_m = g.apply_inverse(position_m);
  return mount;
}

// The grip's axes from the hand's (tracked_devices.h): +X the palm's normal (out of the
// left palm, into the right one), -Z radial, +Y = Z x X, which is proximal.
glm::quat grip_rotation(const HandAxes& hand, int side) {
  const glm::vec3 x = side == kLeft ? hand.palmar : -hand.palmar;
  return rotation_from_axes(x, -hand.distal, -hand.radial);
}

glm::quat tracker_rotation(glm::vec3 towards_centre, glm::vec3 out_of_skin) {
  return rotation_from_axes(glm::cross(towards_centre, out_of_skin), towards_centre, out_of_skin);
}

void mount_hand_joints(JointIndex hand_joint, std::span<const RigidTransform> global,
                       const HandAxes& hand, float scale,
                       std::array<DeviceMount, kHandJointCount>& mounts,
                       std::array<float, kHandJointCount>& radii_m) {
  const glm::vec3 wrist_m = global[hand_joint].translation_m;
  const auto place = [&](int joint) {
    const TemplateJoint& t = kOpenHand[joint];
    return wrist_m +
           scale * (t.distal_m * hand.distal + t.radial_m * hand.radial + t.palmar_m * hand.palmar);
  };
  for (int joint = 0; joint < kHandJointCount; ++joint) {
    const int end = bone_end(joint);
    glm::vec3 along = hand.distal;  // -Z
    if (end >= 0) {
      const glm::vec3 bone = place(end) - place(joint);
      along = glm::normalize(end > joint ? bone : -bone);
    }
    const glm::vec3 z = -along;
    const glm::vec3 dorsal = -hand.palmar;
    const glm::vec3 y = glm::normalize(dorsal - glm::dot(dorsal, z) * z);
    mounts[joint] =
        mount_on(hand_joint, global, place(joint), rotation_from_axes(glm::cross(y, z), y, z));
    radii_m[joint] = scale * kOpenHand[joint].radius_m;
  }
}

}  // namespace

const char* tracker_role_name(TrackerRole role) {
  switch (role) {
    case TrackerRole::kLeftElbow:
      return "left_elbow";
    case TrackerRole::kRightElbow:
      return "right_elbow";
    case TrackerRole::kChest:
      return "chest";
    case TrackerRole::kWaist:
      return "waist";
  }
  return "?";
}

Result<HeadsetModel> make_headset_model(const Skeleton& skeleton, const Pose& reference_pose,
                                        const HeadsetOptions& options) {
  assert(reference_pose.joint_count() == skeleton.joint_count());
  auto mapped = map_humanoid(skeleton);
  if (!mapped)
    return Error{mapped.error()};
  const HumanoidMap& humanoid = mapped.value();
  std::vector<RigidTransform> global(skeleton.joint_count());
  compute_global_transforms(skeleton, reference_pose, global);
  const std::optional<BodyAxes> body = detail::body_axes(humanoid, global);
  if (!body) {
    return make_error(
        "the reference pose has no body directions: the shoulders coincide or the head is "
        "on the line between them");
  }
  const HeadsetGeometry& geometry = options.geometry;
  HeadsetModel model;

  const JointIndex head = humanoid[HumanoidJoint::kHead];
  const glm::vec3 eyes_m = global[head].translation_m + geometry.eye_forward_m * body->forward +
                           geometry.eye_up_m * body->up;
  model.head =
      mount_on(head, global, eyes_m, rotation_from_axes(-body->left, body->up, -body->forward));

  for (const int side : {kLeft, kRight}) {
    const std::optional<HandAxes> hand = detail::hand_axes(humanoid, global, *body, side);
    if (!hand) {
      return make_error(std::string("the reference pose's ") + (side == kLeft ? "left" : "right") +
                        " forearm has no length or points forward: hold the arms out or at "
                        "the sides");
    }
    const bool left = side == kLeft;
    const JointIndex wrist = humanoid[left ? HumanoidJoint::kLeftHand : HumanoidJoint::kRightHand];
    const glm::vec3 grip_m = global[wrist].translation_m + geometry.grip_distal_m * hand->distal +
                             geometry.grip_palmar_m * hand->palmar;
    model.grip[side] = mount_on(wrist, global, grip_m, grip_rotation(*hand, side));
    // The grip's -Z is radial: the top of the handle is along -Z.
    model.aim_in_grip[side].translation_m = {0.0f, 0.0f, -geometry.aim_radial_m};
    model.aim_in_grip[side].rotation = glm::angleAxis(-geometry.aim_tilt_rad, glm::vec3(1, 0, 0));

    const JointIndex upper =
        humanoid[left ? HumanoidJoint::kLeftUpperArm : HumanoidJoint::kRightUpperArm];
    const JointIndex elbow =
        humanoid[left ? HumanoidJoint::kLeftLowerArm : HumanoidJoint::kRightLowerArm];
    const TrackerRole elbow_role = left ? TrackerRole::kLeftElbow : TrackerRole::kRightElbow;
    if (options.trackers[static_cast<int>(elbow_role)]) {
      const glm::vec3 shoulder_m = global[upper].translation_m;
      const glm::vec3 bone = global[elbow].translation_m - shoulder_m;
      const glm::vec3 bone_dir = glm::normalize(bone);
      const glm::vec3 back =
          glm::normalize(-body->forward + glm::dot(body->forward, bone_dir) * bone_dir);
      const glm::vec3 at_m =
          shoulder_m + geometry.elbow_tracker_fraction * bone + geometry.elbow_tracker_out_m * back;
      model.trackers[static_cast<int>(elbow_role)] =
          mount_on(upper, global, at_m, tracker_rotation(-bone_dir, back));
    }
    if (options.hand_tracking) {
      const float forearm_m =
          glm::distance(global[elbow].translation_m, global[wrist].translation_m);
      mount_hand_joints(wrist, global, *hand, forearm_m / geometry.reference_forearm_m,
                        model.hand_joints[side], model.hand_joint_radii_m[side]);
    }
  }

  for (const auto& [role, anatomical] : {std::pair{TrackerRole::kChest, HumanoidJoint::kChest},
                                         std::pair{TrackerRole::kWaist, HumanoidJoint::kHips}}) {
    if (!options.trackers[static_cast<int>(role)])
      continue;
    const JointIndex joint = humanoid[anatomical];
    if (joint == kNoJoint)
      return make_error("the rig has no chest joint for a chest tracker");
    const glm::vec3 at_m = global[joint].translation_m +
                           geometry.trunk_tracker_forward_m * body->forward +
                           geometry.trunk_tracker_up_m * body->up;
    model.trackers[static_cast<int>(role)] =
        mount_on(joint, global, at_m, tracker_rotation(body->up, body->forward));
  }
  return model;
}

glm::vec3 wrist_in_grip_m(const HeadsetGeometry& geometry, int side) {
  // The grip is at distal * a + palmar * n from the wrist, with +Y = -a and +X = n on the
  // left, -n on the right (grip_rotation).
  const float palm_side = side == kLeft ? -1.0f : 1.0f;
  return {palm_side * geometry.grip_palmar_m, geometry.grip_distal_m, 0.0f};
}

DevicePose mounted_pose(const DeviceMount& mount, std::span<const RigidTransform> global) {
  if (mount.joint == kNoJoint)
    return {};
  const RigidTransform& g = global[mount.joint];
  return {g.apply(mount.in_joint.translation_m),
          glm::normalize(g.rotation * mount.in_joint.rotation), true};
}

TrackedDevices derive_tracked_devices(const Skeleton& skeleton,
                                      std::span<const RigidTransform> global,
                                      const HeadsetModel& model) {
  assert(static_cast<int>(global.size()) >= skeleton.joint_count());
  (void)skeleton;
  TrackedDevices devices;
  devices.head = mounted_pose(model.head, global);
  for (int side = 0; side < kHandCount; ++side) {
    const DevicePose grip = mounted_pose(model.grip[side], global);
    devices.grip[side] = grip;
    if (grip.valid) {
      const RigidTransform& aim = model.aim_in_grip[side];
      devices.aim[side] = {grip.position_m + grip.orientation * aim.translation_m,
                           glm::normalize(grip.orientation * aim.rotation), true};
    }
    HandJoints& hand = devices.hands[side];
    hand.valid = model.hand_joints[side][0].joint != kNoJoint;
    if (hand.valid) {
      for (int joint = 0; joint < kHandJointCount; ++joint) {
        hand.joints[joint] = mounted_pose(model.hand_joints[side][joint], global);
      }
      hand.radii_m = model.hand_joint_radii_m[side];
    }
  }
  for (int role = 0; role < kTrackerRoleCount; ++role) {
    devices.trackers[role] = mounted_pose(model.trackers[role], global);
  }
  return devices;
}

}  // namespace egoreach::tracking
