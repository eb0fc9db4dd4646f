#include "egoreach/core/tracking/upper_body_solver.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <optional>

#include <glm/geometric.hpp>

#include "body_axes.h"
#include "ik/minimal_rotation.h"

namespace egoreach::tracking {
namespace {

// Lean iterations: each turns the trunk by the angle still missing at the head, which
// shrinks by the neck's share of the lean (under a tenth), so four reach float precision.
constexpr int kLeanIterations = 4;
// How far the shoulder may travel, per unit of the wrist's excess beyond the arm's reach,
// when the clavicle turns towards a far wrist.
constexpr double kMaxShoulderShiftPerExcess = 2.0;
// Below this change of the arm's elevation the clavicle is not placed again.
constexpr float kElevationToleranceRad = 0.01f;

// The pose of the joint a device is mounted on, from the device's pose.
RigidTransform joint_from_device(const DevicePose& device, const DeviceMount& mount) {
  RigidTransform joint;
  joint.rotation = glm::normalize(device.orientation * glm::conjugate(mount.in_joint.rotation));
  joint.translation_m = device.position_m - joint.rotation * mount.in_joint.translation_m;
  return joint;
}

bool usable(const DevicePose& device, const DeviceMount& mount) {
  return device.valid && mount.joint != kNoJoint;
}

// The angle of q's twist about the unit axis (swing-twist decomposition), in (-pi, pi].
float twist_angle(glm::quat q, glm::vec3 axis) {
  const float along = glm::dot(glm::vec3(q.x, q.y, q.z), axis);
  float angle = 2.0f * std::atan2(along, q.w);
  if (angle > glm::pi<float>())
    angle -= 2.0f * glm::pi<float>();
  if (angle < -glm::pi<float>())
    angle += 2.0f * glm::pi<float>();
  return angle;
}

// Sets a joint's local translation so that its world position becomes `position_m`.
void set_global_position(const Skeleton& skeleton, std::span<const RigidTransform> global,
                         JointIndex joint, glm::vec3 position_m, Pose& pose) {
  const JointIndex parent = skeleton.parent(joint);
  pose.local_translations_m[joint] =
      parent == kNoJoint ? position_m : global[parent].apply_inverse(position_m);
}

float angle_between(glm::vec3 a, glm::vec3 b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f));
}

}  // namespace

Result<UpperBodySolver> UpperBodySolver::create(const Skeleton& skeleton,
                                                const Pose& calibration_pose,
                                                const HeadsetModel& mounts,
                                                const UpperBodySettings& settings) {
  assert(calibration_pose.joint_count() == skeleton.joint_count());
  auto humanoid = map_humanoid(skeleton);
  if (!humanoid)
    return Error{humanoid.error()};
  if (humanoid.value()[HumanoidJoint::kChest] == kNoJoint)
    return make_error("the upper-body solver needs a chest joint between the hips and the head");
  std::vector<RigidTransform> global(skeleton.joint_count());
  compute_global_transforms(skeleton, calibration_pose, global);
  const std::optional<detail::BodyAxes> body = detail::body_axes(humanoid.value(), global);
  if (!body) {
    return make_error(
        "the calibration pose has no body directions: the shoulders coincide or the head is on "
        "the line between them");
  }
  for (const int side : {kLeft, kRight}) {
    if (!detail::hand_axes(humanoid.value(), global, *body, side)) {
      return make_error(std::string("the calibration pose's ") +
                        (side == kLeft ? "left" : "right") +
                        " forearm has no length or points forward: arms out or at the sides");
    }
  }
  return UpperBodySolver(skeleton, humanoid.value(), calibration_pose, mounts, settings);
}

UpperBodySolver::UpperBodySolver(const Skeleton& skeleton, const HumanoidMap& humanoid,
                                 const Pose& calibration, const HeadsetModel& mounts,
                                 const UpperBodySettings& settings)
    : skeleton_(&skeleton),
      humanoid_(humanoid),
      mounts_(mounts),
      settings_(settings),
      calibration_(calibration),
      calibration_global_(skeleton.joint_count()),
      global_(skeleton.joint_count()),
      previous_(calibration) {
  compute_global_transforms(skeleton, calibration, calibration_global_);
  global_ = calibration_global_;
  hips_ = humanoid[HumanoidJoint::kHips];
  chest_ = humanoid[HumanoidJoint::kChest];
  head_ = humanoid[HumanoidJoint::kHead];
  for (JointIndex j = skeleton.parent(head_); j != hips_ && j != kNoJoint; j = skeleton.parent(j)) {
    (skeleton.is_ancestor_or_self(j, chest_) ? spine_ : neck_).push_back(j);
  }
  std::reverse(spine_.begin(), spine_.end());
  std::reverse(neck_.begin(), neck_.end());

  const detail::BodyAxes body = *detail::body_axes(humanoid, calibration_global_);
  up_calibration_ = body.up;
  forward_calibration_ = body.forward;
  left_calibration_ = body.left;
  for (const int side : {kLeft, kRight}) {
    const bool left = side == kLeft;
    Arm& arm = arms_[side];
    arm.clavicle = humanoid[left ? HumanoidJoint::kLeftShoulder : HumanoidJoint::kRightShoulder];
    arm.chain = {humanoid[left ? HumanoidJoint::kLeftUpperArm : HumanoidJoint::kRightUpperArm],
                 humanoid[left ? HumanoidJoint::kLeftLowerArm : HumanoidJoint::kRightLowerArm],
                 humanoid[left ? HumanoidJoint::kLeftHand : HumanoidJoint::kRightHand]};
    const LimbLengths lengths = measure_limb(calibration_global_, arm.chain);
    arm.upper_m = lengths.upper_m;
    arm.lower_m = lengths.lower_m;
    const detail::HandAxes hand = *detail::hand_axes(humanoid, calibration_global_, body, side);
    const glm::quat to_hand = glm::conjugate(calibration_global_[arm.chain.end].rotation);
    arm.hand_distal_local = to_hand * hand.distal;
    arm.hand_radial_local = to_hand * hand.radial;
    arm.hand_palmar_local = to_hand * hand.palmar;
    const RigidTransform& upper = calibration_global_[arm.chain.root];
    const glm::vec3 elbow_m = calibration_global_[arm.chain.mid].translation_m;
    arm.elbow_in_upper_m = upper.apply_inverse(elbow_m);
    arm.calibration_elevation_rad = angle_between(elbow_m - upper.translation_m, -body.up);
  }
  reset();
}

void UpperBodySolver::reset() {
  previous_ = calibration_;
  global_ = calibration_global_;
  for (Arm& arm : arms_) {
    arm.elevation_rad = arm.calibration_elevation_rad;
    arm.swivel_direction = glm::vec3(0.0f);
    const glm::vec3 shoulder_m = calibration_global_[arm.chain.root].translation_m;
    arm.ik.reset(calibration_global_[arm.chain.mid].translation_m - shoulder_m);
  }
}

const UpperBodyReport& UpperBodySolver::solve(const TrackedDevices& devices, Pose& pose) {
  assert(pose.joint_count() == skeleton_->joint_count());
  pose.local_rotations = previous_.local_rotations;  // same size: no allocation
  pose.local_translations_m = previous_.local_translations_m;
  report_ = {};
  solve_trunk(devices, pose);
  compute_global_transforms(*skeleton_, pose, global_);
  for (const int side : {kLeft, kRight})
    solve_arm(side, devices, pose);
  compute_global_transforms(*skeleton_, pose, global_);
  previous_.local_rotations = pose.local_rotations;
  previous_.local_translations_m = pose.local_translations_m;
  return report_;
}

glm::quat UpperBodySolver::chest_delta() const {
  return global_[chest_].rotation * glm::conjugate(calibration_global_[chest_].rotation);
}

void UpperBodySolver::set_trunk(glm::quat pelvis_delta, glm::quat lean_delta,
                                std::optional<glm::quat> measured_chest_delta, glm::quat head_delta,
                                Pose& pose) {
  const Skeleton& s = *skeleton_;
  const auto place = [&](JointIndex joint, glm::quat delta) {
    const RigidTransform& parent = global_[s.parent(joint)];
    const glm::quat rotation = glm::normalize(delta * calibration_global_[joint].rotation);
    pose.local_rotations[joint] = glm::normalize(glm::conjugate(parent.rotation) * rotation);
    global_[joint].rotation = rotation;
    global_[joint].translation_m = parent.apply(pose.local_translations_m[joint]);
  };
  // The spine bends evenly from the pelvis to the lean, the chest included; a tracked chest
  // turns as measured, and the joints below it bend to carry it where it is.
  const glm::quat chest_delta = measured_chest_delta.value_or(lean_delta);
  const float shares = static_cast<float>(measured_chest_delta ? spine_.size() - 1 : spine_.size());
  for (std::size_t k = 0; k + 1 < spine_.size(); ++k) {
    place(spine_[k], glm::slerp(pelvis_delta, lean_delta, static_cast<float>(k + 1) / shares));
  }
  place(chest_, chest_delta);
  const float neck_count = static_cast<float>(neck_.size() + 1);
  for (std::size_t m = 0; m < neck_.size(); ++m) {
    place(neck_[m], glm::slerp(chest_delta, head_delta, static_cast<float>(m + 1) / neck_count));
  }
  place(head_, head_delta);
}

void UpperBodySolver::solve_trunk(const TrackedDevices& devices, Pose& pose) {
  const Skeleton& s = *skeleton_;
  const DevicePose& waist = devices.tracker(TrackerRole::kWaist);
  const DevicePose& chest = devices.tracker(TrackerRole::kChest);
  const DeviceMount& waist_mount = mounts_.trackers[static_cast<int>(TrackerRole::kWaist)];
  const DeviceMount& chest_mount = mounts_.trackers[static_cast<int>(TrackerRole::kChest)];
  report_.head_tracked = usable(devices.head, mounts_.head);
  if (!report_.head_tracked)
    return;  // the trunk stays as the previous frame had it

  // The pelvis: on the chair, or where the waist tracker puts it.
  pose.local_rotations[hips_] = calibration_.local_rotations[hips_];
  pose.local_translations_m[hips_] = calibration_.local_translations_m[hips_];
  compute_global_transforms(s, pose, global_);
  const bool waist_tracked = usable(waist, waist_mount);
  if (waist_tracked) {
    const RigidTransform hips = joint_from_device(waist, waist_mount);
    set_global_rotation(s, global_, hips_, hips.rotation, pose);
    set_global_position(s, global_, hips_, hips.translation_m, pose);
    compute_global_transforms(s, pose, global_);
  }
  const glm::quat pelvis_delta =
      glm::normalize(global_[hips_].rotation * glm::conjugate(calibration_global_[hips_].rotation));
  const glm::vec3 hips_m = global_[hips_].translation_m;

  const RigidTransform head = joint_from_device(devices.head, mounts_.head);
  const glm::quat head_delta =
      glm::normalize(head.rotation * glm::conjugate(calibration_global_[head_].rotation));

  const bool chest_tracked = usable(chest, chest_mount);
  std::optional<glm::quat> measured_chest_delta;
  glm::quat chest_delta;
  glm::vec3 target_m = head.translation_m;
  JointIndex target_joint = head_;
  if (chest_tracked) {
    const RigidTransform measured = joint_from_device(chest, chest_mount);
    chest_delta =
        glm::normalize(measured.rotation * glm::conjugate(calibration_global_[chest_].rotation));
    measured_chest_delta = chest_delta;
    target_m = measured.translation_m;
    target_joint = chest_;
  } else {
    // The chest turns by a share of the head's turn about the pelvis's vertical.
    const float head_turn = twist_angle(glm::conjugate(pelvis_delta) * head_delta, up_calibration_);
    chest_delta = glm::normalize(
        pelvis_delta * glm::angleAxis(settings_.trunk_twist_share * head_turn, up_calibration_));
  }
  // The trunk leans about its lowest spine joint (which the pelvis carries) until its target
  // joint (the head, or the tracked chest) is on the line from there to where it is measured.
  glm::quat lean_delta = chest_delta;
  set_trunk(pelvis_delta, lean_delta, measured_chest_delta, head_delta, pose);
  const glm::vec3 pivot_m = global_[spine_.front()].translation_m;
  for (int i = 0; i < kLeanIterations; ++i) {
    set_trunk(pelvis_delta, lean_delta, measured_chest_delta, head_delta, pose);
    const glm::vec3 reached = global_[target_joint].translation_m - pivot_m;
    const glm::vec3 wanted = target_m - pivot_m;
    if (glm::length(reached) < 1e-4f || glm::length(wanted) < 1e-4f)
      break;
    lean_delta = glm::normalize(
        egoreach::detail::minimal_rotation(glm::normalize(reached), glm::normalize(wanted)) *
        lean_delta);
  }
  set_trunk(pelvis_delta, lean_delta, measured_chest_delta, head_delta, pose);
  // What the rotations cannot meet moves the body, unless the waist tracker holds it.
  if (!waist_tracked) {
    const glm::vec3 shift_m = target_m - global_[target_joint].translation_m;
    set_global_position(s, global_, hips_, hips_m + shift_m, pose);
  }
}

void UpperBodySolver::place_clavicle(int side, float elevation_rad, Pose& pose) {
  const Arm& arm = arms_[side];
  if (arm.clavicle == kNoJoint)
    return;
  // +1 on the left: a positive turn about forward raises the left clavicle's tip and one
  // about up draws it back; the right side mirrors both.
  const float sign = side == kLeft ? 1.0f : -1.0f;
  const float change_rad = elevation_rad - arm.calibration_elevation_rad;
  const glm::quat rhythm =
      glm::angleAxis(sign * settings_.clavicle_retraction_per_rad * change_rad, up_calibration_) *
      glm::angleAxis(sign * settings_.clavicle_elevation_per_rad * change_rad,
                     forward_calibration_);
  set_global_rotation(
      *skeleton_, global_, arm.clavicle,
      glm::normalize(chest_delta() * rhythm * calibration_global_[arm.clavicle].rotation), pose);
  compute_global_transforms(*skeleton_, pose, global_);
}

void UpperBodySolver::turn_clavicle(int side, glm::vec3 upper_arm_target_m, float max_angle_rad,
                                    Pose& pose) {
  const Arm& arm = arms_[side];
  if (arm.clavicle == kNoJoint)
    return;
  const glm::vec3 root_m = global_[arm.clavicle].translation_m;
  const glm::vec3 from = global_[arm.chain.root].translation_m - root_m;
  const glm::vec3 to = upper_arm_target_m - root_m;
  if (glm::length(from) < 1e-4f || glm::length(to) < 1e-4f)
    return;
  glm::quat turn = egoreach::detail::minimal_rotation(glm::normalize(from), glm::normalize(to));
  const float angle = 2.0f * std::acos(std::clamp(std::abs(turn.w), 0.0f, 1.0f));
  if (angle > max_angle_rad)
    turn = glm::slerp(glm::quat(1.0f, 0.0f, 0.0f, 0.0f), turn, max_angle_rad / angle);
  set_global_rotation(*skeleton_, global_, arm.clavicle,
                      glm::normalize(turn * global_[arm.clavicle].rotation), pose);
  compute_global_transforms(*skeleton_, pose, global_);
}

void UpperBodySolver::extend_reach(int side, glm::vec3 wrist_m, Pose& pose) {
  const Arm& arm = arms_[side];
  if (arm.clavicle == kNoJoint)
    return;
  const float reach_m = arm.upper_m + arm.lower_m;
  const glm::vec3 root_m = global_[arm.clavicle].translation_m;
  const glm::vec3 clavicle = global_[arm.chain.root].translation_m - root_m;
  const glm::vec3 to_wrist = wrist_m - root_m;
  if (glm::distance(root_m + clavicle, wrist_m) <= reach_m)
    return;
  // In the plane of the clavicle and the wrist, the turn towards the wrist that brings the
  // shoulder within reach: |to_wrist - R(turn) clavicle| = reach, by the law of cosines.
  const double d = glm::length(to_wrist);
  const double c = glm::length(clavicle);
  if (d < 1e-6 || c < 1e-6)
    return;
  const double angle_now = angle_between(clavicle, to_wrist);
  const double cos_needed = (d * d + c * c - double(reach_m) * reach_m) / (2.0 * d * c);
  const double angle_needed = cos_needed >= 1.0 ? 0.0 : std::acos(std::max(-1.0, cos_needed));
  // When the clavicle already points at the wrist (arms out to the side) turning it gains
  // little reach for much shoulder travel: the shoulder moves at most twice the excess.
  const double excess_m = glm::distance(root_m + clavicle, wrist_m) - double(reach_m);
  const double max_turn =
      std::min(double(settings_.max_reach_clavicle_rad), kMaxShoulderShiftPerExcess * excess_m / c);
  const float turn_rad = static_cast<float>(std::clamp(angle_now - angle_needed, 0.0, max_turn));
  const glm::vec3 axis = glm::cross(clavicle, to_wrist);
  if (turn_rad <= 0.0f || glm::length(axis) < 1e-9f)
    return;
  set_global_rotation(*skeleton_, global_, arm.clavicle,
                      glm::normalize(glm::angleAxis(turn_rad, glm::normalize(axis)) *
                                     global_[arm.clavicle].rotation),
                      pose);
  compute_global_transforms(*skeleton_, pose, global_);
}

void UpperBodySolver::solve_arm(int side, const TrackedDevices& devices, Pose& pose) {
  Arm& arm = arms_[side];
  const int wrist_joint = static_cast<int>(HandJoint::kWrist);
  RigidTransform wrist;
  if (usable(devices.grip[side], mounts_.grip[side])) {
    wrist = joint_from_device(devices.grip[side], mounts_.grip[side]);
  } else if (devices.hands[side].valid && usable(devices.hands[side].joints[wrist_joint],
                                                 mounts_.hand_joints[side][wrist_joint])) {
    wrist = joint_from_device(devices.hands[side].joints[wrist_joint],
                              mounts_.hand_joints[side][wrist_joint]);
  } else {
    return;  // the arm stays as the previous frame had it
  }
  report_.wrist_tracked[side] = true;

  const TrackerRole elbow_role = side == kLeft ? TrackerRole::kLeftElbow : TrackerRole::kRightElbow;
  const DevicePose& elbow_tracker = devices.tracker(elbow_role);
  const DeviceMount& elbow_mount = mounts_.trackers[static_cast<int>(elbow_role)];
  const bool elbow_tracked = usable(elbow_tracker, elbow_mount);
  RigidTransform upper_arm;
  if (elbow_tracked) {
    upper_arm = joint_from_device(elbow_tracker, elbow_mount);
  }

  float elevation_rad = arm.elevation_rad;
  LimbIkSolution solution;
  for (int pass = 0; pass < 2; ++pass) {
    if (elbow_tracked) {
      place_clavicle(side, arm.calibration_elevation_rad, pose);
      turn_clavicle(side, upper_arm.translation_m, glm::pi<float>(), pose);
    } else {
      place_clavicle(side, elevation_rad, pose);
      extend_reach(side, wrist.translation_m, pose);
    }
    const glm::vec3 shoulder_m = global_[arm.chain.root].translation_m;
    const glm::quat trunk = chest_delta();
    const glm::vec3 down = trunk * -up_calibration_;

    glm::vec3 hint_m;
    if (elbow_tracked) {
      hint_m = upper_arm.apply(arm.elbow_in_upper_m);
    } else {
      SwivelInput input;
      input.shoulder_m = shoulder_m;
      input.wrist_m = wrist.translation_m;
      input.upper_m = arm.upper_m;
      input.lower_m = arm.lower_m;
      input.hand_distal = wrist.rotation * arm.hand_distal_local;
      input.hand_radial = wrist.rotation * arm.hand_radial_local;
      input.hand_palmar = wrist.rotation * arm.hand_palmar_local;
      input.down = down;
      input.medial = trunk * (side == kLeft ? -left_calibration_ : left_calibration_);
      input.previous_direction = arm.swivel_direction;
      const SwivelChoice choice = choose_elbow_swivel(input, settings_.swivel);
      hint_m = choice.elbow_m;
      arm.swivel_direction = choice.direction;
    }
    LimbIkGoal goal;
    goal.root_pos_m = shoulder_m;
    goal.upper_length_m = arm.upper_m;
    goal.lower_length_m = arm.lower_m;
    goal.goal_pos_m = wrist.translation_m;
    goal.swivel_hint_pos_m = hint_m;
    solution = arm.ik.solve(goal);
    const float solved_elevation = angle_between(solution.mid_pos_m - shoulder_m, down);
    const bool settled = std::abs(solved_elevation - elevation_rad) < kElevationToleranceRad;
    elevation_rad = solved_elevation;
    if (elbow_tracked || settled)
      break;
  }
  apply_limb_solution(*skeleton_, arm.chain, solution, wrist.rotation, pose, global_);
  arm.elevation_rad = elevation_rad;
  report_.wrist_reached[side] = solution.reached;
  report_.wrist_miss_m[side] = solution.miss_distance_m;
}

}  // namespace egoreach::tracking
