// What a headset reports for a body pose: on the default seated humanoid every device sits
// where the anatomy of headset_model.h puts it, with OpenXR's axes (worked out by hand from
// the body's directions), the devices follow their joints rigidly in any pose, moving the
// whole body moves every device with it, optional devices appear only when worn, and rigs
// or reference poses without body directions are refused. On the real recording, every
// frame gives finite devices at their mounts' distances.
#include <QtTest>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "../support/mocap_fixtures.h"
#include "egoreach/core/simulation/default_humanoid.h"
#include "egoreach/core/tracking/headset_model.h"
#include "test_rigs.h"

using namespace egoreach;
using namespace egoreach::tracking;

class TestHeadsetModel : public QObject {
  Q_OBJECT
 private slots:
  void seated_devices_sit_on_the_anatomy();
  void t_pose_grips_have_openxr_axes();
  void aim_points_from_the_top_of_the_handle();
  void trackers_and_hand_joints_only_when_worn();
  void hand_joints_follow_openxr_conventions();
  void devices_follow_their_joints_rigidly();
  void moving_the_body_moves_every_device();
  void refuses_rigs_and_poses_without_directions();
  void real_recording_gives_finite_devices();
};

namespace {

constexpr float kTolM = 1e-5f;
constexpr float kTolDir = 1e-5f;

struct Body {
  Skeleton skeleton = simulation::make_default_humanoid(1.7f);
  Pose seated = simulation::make_seated_pose(skeleton);
  std::vector<RigidTransform> global = std::vector<RigidTransform>(skeleton.joint_count());

  const std::vector<RigidTransform>& pose(const Pose& pose) {
    compute_global_transforms(skeleton, pose, global);
    return global;
  }
  glm::vec3 at(const char* joint) const { return global[skeleton.find(joint)].translation_m; }
};

HeadsetOptions everything() {
  HeadsetOptions options;
  options.trackers = {true, true, true, true};
  options.hand_tracking = true;
  return options;
}

void compare_vec(glm::vec3 actual, glm::vec3 expected, float tolerance, const char* what) {
  if (glm::distance(actual, expected) > tolerance) {
    QFAIL(qPrintable(QString("%1: (%2, %3, %4), expected (%5, %6, %7)")
                         .arg(what)
                         .arg(actual.x)
                         .arg(actual.y)
                         .arg(actual.z)
                         .arg(expected.x)
                         .arg(expected.y)
                         .arg(expected.z)));
  }
}

// Checks a device's axes (its rotation's images of X, Y, Z) against world directions.
void compare_axes(const DevicePose& pose, glm::vec3 x, glm::vec3 y, glm::vec3 z, const char* what) {
  QVERIFY2(pose.valid, what);
  compare_vec(pose.orientation * glm::vec3(1, 0, 0), x, kTolDir, what);
  compare_vec(pose.orientation * glm::vec3(0, 1, 0), y, kTolDir, what);
  compare_vec(pose.orientation * glm::vec3(0, 0, 1), z, kTolDir, what);
}

RigidTransform relative(const DevicePose& device, const RigidTransform& joint) {
  return {glm::conjugate(joint.rotation) * device.orientation,
          joint.apply_inverse(device.position_m)};
}

Pose random_pose(const Skeleton& skeleton, const Pose& base, std::mt19937& rng) {
  std::normal_distribution<float> n(0.0f, 1.0f);
  std::uniform_real_distribution<float> angle(-1.2f, 1.2f);
  Pose pose = base;
  for (JointIndex j = 0; j < skeleton.joint_count(); ++j) {
    const glm::vec3 axis = glm::normalize(glm::vec3(n(rng), n(rng), n(rng)) + 1e-3f);
    pose.local_rotations[j] = glm::angleAxis(angle(rng), axis) * pose.local_rotations[j];
  }
  pose.local_translations_m[0] += glm::vec3(n(rng), n(rng), n(rng)) * 0.3f;
  return pose;
}

}  // namespace

void TestHeadsetModel::seated_devices_sit_on_the_anatomy() {
  Body body;
  auto model = make_headset_model(body.skeleton, body.seated, everything());
  QVERIFY2(model, model ? "" : model.error().c_str());
  const TrackedDevices devices =
      derive_tracked_devices(body.skeleton, body.pose(body.seated), model.value());
  // The default humanoid faces +Z with its left at +X: forward (0,0,1), up (0,1,0), and
  // OpenXR's right (its +X) is world -X.
  const glm::vec3 forward(0, 0, 1), up(0, 1, 0), left(1, 0, 0);
  compare_vec(devices.head.position_m, body.at("Head") + 0.08f * forward + 0.05f * up, kTolM,
              "eyes");
  compare_axes(devices.head, -left, up, -forward, "head (VIEW)");

  // Arms hanging: the hand points down, the thumb forward, each palm faces the thigh.
  for (const auto& [side, wrist, palmar] :
       {std::tuple{kLeft, "LeftHand", -left}, std::tuple{kRight, "RightHand", left}}) {
    compare_vec(devices.grip[side].position_m, body.at(wrist) - 0.06f * up + 0.025f * palmar, kTolM,
                "grip");
    // +X out of the left palm / into the right one: to the user's right for both; -Z
    // radial (forward); +Y proximal (up).
    compare_axes(devices.grip[side], -left, up, -forward, "grip");
  }
  // Trackers: on the back of each upper arm at 80 % of its length, 5 cm out; on the chest
  // and the belt, 10 cm in front and 5 cm above their joints.
  for (const auto& [role, shoulder, elbow] :
       {std::tuple{TrackerRole::kLeftElbow, "LeftUpperArm", "LeftLowerArm"},
        std::tuple{TrackerRole::kRightElbow, "RightUpperArm", "RightLowerArm"}}) {
    const glm::vec3 expected =
        body.at(shoulder) + 0.8f * (body.at(elbow) - body.at(shoulder)) - 0.05f * forward;
    compare_vec(devices.tracker(role).position_m, expected, kTolM, tracker_role_name(role));
    // +Y towards the shoulder (up), +Z out of the skin (back), +X = Y x Z.
    compare_axes(devices.tracker(role), glm::cross(up, -forward), up, -forward,
                 tracker_role_name(role));
  }
  compare_vec(devices.tracker(TrackerRole::kChest).position_m,
              body.at("Chest") + 0.10f * forward + 0.05f * up, kTolM, "chest");
  compare_vec(devices.tracker(TrackerRole::kWaist).position_m,
              body.at("Hips") + 0.10f * forward + 0.05f * up, kTolM, "waist");
  compare_axes(devices.tracker(TrackerRole::kWaist), left, up, forward, "waist");
}

void TestHeadsetModel::t_pose_grips_have_openxr_axes() {
  Body body;
  Pose t_pose = body.seated;
  // Arms out to the sides, palms down: the left arm along +X, the right along -X.
  t_pose.local_rotations[body.skeleton.find("LeftUpperArm")] =
      glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
  t_pose.local_rotations[body.skeleton.find("RightUpperArm")] =
      glm::angleAxis(glm::radians(-90.0f), glm::vec3(0, 0, 1));
  auto model = make_headset_model(body.skeleton, t_pose);
  QVERIFY(model);
  const TrackedDevices devices =
      derive_tracked_devices(body.skeleton, body.pose(t_pose), model.value());
  const glm::vec3 forward(0, 0, 1), up(0, 1, 0), left(1, 0, 0);
  // Left hand: distal +X, radial forward, palm down. Grip +X = out of the palm (down),
  // +Y proximal (-X), -Z radial.
  compare_vec(devices.grip[kLeft].position_m, body.at("LeftHand") + 0.06f * left - 0.025f * up,
              kTolM, "left grip");
  compare_axes(devices.grip[kLeft], -up, -left, -forward, "left grip");
  // Right hand: distal -X; grip +X = into the palm (up), +Y proximal (+X).
  compare_vec(devices.grip[kRight].position_m, body.at("RightHand") - 0.06f * left - 0.025f * up,
              kTolM, "right grip");
  compare_axes(devices.grip[kRight], up, left, -forward, "right grip");
  QVERIFY(!devices.hands[kLeft].valid && !devices.tracker(TrackerRole::kChest).valid);
}

void TestHeadsetModel::aim_points_from_the_top_of_the_handle() {
  Body body;
  auto model = make_headset_model(body.skeleton, body.seated);
  QVERIFY(model);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const Pose pose = random_pose(body.skeleton, body.seated, rng);
    const TrackedDevices devices =
        derive_tracked_devices(body.skeleton, body.pose(pose), model.value());
    for (const int side : {kLeft, kRight}) {
      const DevicePose& grip = devices.grip[side];
      const DevicePose& aim = devices.aim[side];
      QVERIFY(aim.valid);
      const glm::vec3 handle_top = grip.position_m + grip.orientation * glm::vec3(0, 0, -0.03f);
      compare_vec(aim.position_m, handle_top, kTolM, "aim origin");
      // The ray is the handle's axis (-Z) turned 50 degrees about the grip's X towards the
      // hand's distal direction (-Y of the grip).
      const glm::vec3 expected = grip.orientation * glm::vec3(0.0f, -std::sin(glm::radians(50.0f)),
                                                              -std::cos(glm::radians(50.0f)));
      compare_vec(aim.orientation * glm::vec3(0, 0, -1), expected, kTolDir, "aim ray");
      compare_vec(aim.orientation * glm::vec3(1, 0, 0), grip.orientation * glm::vec3(1, 0, 0),
                  kTolDir, "aim X");
    }
  }
}

void TestHeadsetModel::trackers_and_hand_joints_only_when_worn() {
  Body body;
  for (int role = 0; role < kTrackerRoleCount; ++role) {
    HeadsetOptions options;
    options.trackers[role] = true;
    auto model = make_headset_model(body.skeleton, body.seated, options);
    QVERIFY(model);
    const TrackedDevices devices =
        derive_tracked_devices(body.skeleton, body.pose(body.seated), model.value());
    for (int other = 0; other < kTrackerRoleCount; ++other) {
      QCOMPARE(devices.trackers[other].valid, other == role);
    }
    QVERIFY(devices.head.valid && devices.grip[kLeft].valid && devices.aim[kRight].valid);
    QVERIFY(!devices.hands[kLeft].valid && !devices.hands[kRight].valid);
  }
  QCOMPARE(QString(tracker_role_name(TrackerRole::kLeftElbow)), QString("left_elbow"));
  QCOMPARE(QString(tracker_role_name(TrackerRole::kRightElbow)), QString("right_elbow"));
  QCOMPARE(QString(tracker_role_name(TrackerRole::kChest)), QString("chest"));
  QCOMPARE(QString(tracker_role_name(TrackerRole::kWaist)), QString("waist"));
}

void TestHeadsetModel::hand_joints_follow_openxr_conventions() {
  Body body;
  auto model = make_headset_model(body.skeleton, body.seated, everything());
  QVERIFY(model);
  const TrackedDevices devices =
      derive_tracked_devices(body.skeleton, body.pose(body.seated), model.value());
  const float forearm_m = glm::distance(body.at("LeftLowerArm"), body.at("LeftHand"));
  const float scale = forearm_m / 0.26f;
  const glm::vec3 down(0, -1, 0), forward(0, 0, 1);
  for (const auto& [side, wrist, palmar] : {std::tuple{kLeft, "LeftHand", glm::vec3(-1, 0, 0)},
                                            std::tuple{kRight, "RightHand", glm::vec3(1, 0, 0)}}) {
    const HandJoints& hand = devices.hands[side];
    QVERIFY(hand.valid);
    const auto joint = [&](HandJoint j) { return hand.joints[static_cast<int>(j)]; };
    compare_vec(joint(HandJoint::kWrist).position_m, body.at(wrist), kTolM, "wrist");
    compare_vec(joint(HandJoint::kPalm).position_m, body.at(wrist) + 0.05f * scale * down, kTolM,
                "palm");
    // The middle finger hangs straight down from the wrist, 19.2 cm long for a 26 cm forearm.
    compare_vec(joint(HandJoint::kMiddleTip).position_m, body.at(wrist) + 0.192f * scale * down,
                kTolM, "middle tip");
    // The index finger is on the thumb's side (forward), the little finger behind.
    QVERIFY(glm::dot(joint(HandJoint::kIndexTip).position_m - body.at(wrist), forward) > 0.02f);
    QVERIFY(glm::dot(joint(HandJoint::kLittleTip).position_m - body.at(wrist), forward) < -0.03f);
    for (int j = 0; j < kHandJointCount; ++j) {
      const DevicePose& pose = hand.joints[j];
      QVERIFY(pose.valid);
      QVERIFY(hand.radii_m[j] > 0.004f && hand.radii_m[j] < 0.025f);
      // +Y out of the back of the hand: against the palm's normal.
      const glm::vec3 y = pose.orientation * glm::vec3(0, 1, 0);
      QVERIFY2(glm::dot(y, palmar) < -0.9f, qPrintable(QString("joint %1").arg(j)));
    }
    // -Z of a finger joint points along its bone to the next joint.
    for (const auto& [from, to] :
         {std::pair{HandJoint::kIndexProximal, HandJoint::kIndexIntermediate},
          std::pair{HandJoint::kThumbMetacarpal, HandJoint::kThumbProximal},
          std::pair{HandJoint::kLittleDistal, HandJoint::kLittleTip}}) {
      const glm::vec3 bone = glm::normalize(joint(to).position_m - joint(from).position_m);
      compare_vec(joint(from).orientation * glm::vec3(0, 0, -1), bone, kTolDir, "bone");
    }
    compare_vec(joint(HandJoint::kLittleTip).orientation * glm::vec3(0, 0, -1),
                joint(HandJoint::kLittleDistal).orientation * glm::vec3(0, 0, -1), kTolDir,
                "tip keeps its bone's direction");
  }
}

void TestHeadsetModel::devices_follow_their_joints_rigidly() {
  Body body;
  auto model = make_headset_model(body.skeleton, body.seated, everything());
  QVERIFY(model);
  const std::vector<RigidTransform> rest = body.pose(body.seated);
  const TrackedDevices reference = derive_tracked_devices(body.skeleton, rest, model.value());
  const JointIndex head = body.skeleton.find("Head");
  const JointIndex left_hand = body.skeleton.find("LeftHand");
  const JointIndex right_upper = body.skeleton.find("RightUpperArm");
  const JointIndex chest = body.skeleton.find("Chest");
  const RigidTransform head_mount = relative(reference.head, rest[head]);
  const RigidTransform grip_mount = relative(reference.grip[kLeft], rest[left_hand]);
  const RigidTransform elbow_mount =
      relative(reference.tracker(TrackerRole::kRightElbow), rest[right_upper]);
  const RigidTransform chest_mount = relative(reference.tracker(TrackerRole::kChest), rest[chest]);
  const RigidTransform tip_mount = relative(
      reference.hands[kLeft].joints[static_cast<int>(HandJoint::kThumbTip)], rest[left_hand]);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    const Pose pose = random_pose(body.skeleton, body.seated, rng);
    const std::vector<RigidTransform>& g = body.pose(pose);
    const TrackedDevices devices = derive_tracked_devices(body.skeleton, g, model.value());
    for (const auto& [device, joint, mount] :
         {std::tuple{devices.head, head, head_mount},
          std::tuple{devices.grip[kLeft], left_hand, grip_mount},
          std::tuple{devices.tracker(TrackerRole::kRightElbow), right_upper, elbow_mount},
          std::tuple{devices.tracker(TrackerRole::kChest), chest, chest_mount},
          std::tuple{devices.hands[kLeft].joints[static_cast<int>(HandJoint::kThumbTip)], left_hand,
                     tip_mount}}) {
      const RigidTransform now = relative(device, g[joint]);
      compare_vec(now.translation_m, mount.translation_m, 2e-6f, "mount position");
      QVERIFY(std::abs(glm::dot(now.rotation, mount.rotation)) > 1.0f - 1e-6f);
      QVERIFY(std::abs(glm::length(device.orientation) - 1.0f) < 1e-5f);
    }
  }
}

void TestHeadsetModel::moving_the_body_moves_every_device() {
  Body body;
  auto model = make_headset_model(body.skeleton, body.seated, everything());
  QVERIFY(model);
  std::mt19937 rng(3);
  const Pose pose = random_pose(body.skeleton, body.seated, rng);
  const TrackedDevices before =
      derive_tracked_devices(body.skeleton, body.pose(pose), model.value());
  // The whole body turned 130 degrees about a tilted axis and moved: every device moves
  // by the same rigid motion.
  const RigidTransform motion{
      glm::angleAxis(glm::radians(130.0f), glm::normalize(glm::vec3(0.2f, 1, -0.3f))),
      {0.4f, -0.2f, 1.5f}};
  Pose moved = pose;
  moved.local_rotations[0] = motion.rotation * pose.local_rotations[0];
  moved.local_translations_m[0] = motion.apply(pose.local_translations_m[0]);
  const TrackedDevices after =
      derive_tracked_devices(body.skeleton, body.pose(moved), model.value());
  const auto check = [&](const DevicePose& a, const DevicePose& b) {
    compare_vec(b.position_m, motion.apply(a.position_m), 1e-5f, "moved position");
    QVERIFY(std::abs(glm::dot(b.orientation, motion.rotation * a.orientation)) > 1.0f - 1e-6f);
  };
  check(before.head, after.head);
  for (const int side : {kLeft, kRight}) {
    check(before.grip[side], after.grip[side]);
    check(before.aim[side], after.aim[side]);
    for (int j = 0; j < kHandJointCount; ++j)
      check(before.hands[side].joints[j], after.hands[side].joints[j]);
  }
  for (int role = 0; role < kTrackerRoleCount; ++role)
    check(before.trackers[role], after.trackers[role]);
}

void TestHeadsetModel::refuses_rigs_and_poses_without_directions() {
  // A rig without arms.
  Skeleton stick;
  const JointIndex hips = stick.add_joint("Hips", kNoJoint, {0, 1, 0});
  stick.add_joint("Head", hips, {0, 0.6f, 0});
  auto no_arms = make_headset_model(stick, make_rest_pose(stick));
  QVERIFY(!no_arms);
  QVERIFY2(no_arms.error().find("LeftUpperArm") != std::string::npos, no_arms.error().c_str());

  Body body;
  // The shoulders on top of each other: no left.
  Pose squeezed = body.seated;
  for (const char* side : {"LeftShoulder", "RightShoulder"}) {
    const JointIndex j = body.skeleton.find(side);
    squeezed.local_translations_m[j] = {0, 0.1f, 0};
    squeezed.local_translations_m[body.skeleton.find(
        std::string(side) == "LeftShoulder" ? "LeftUpperArm" : "RightUpperArm")] = {0, 0, 0};
  }
  auto no_left = make_headset_model(body.skeleton, squeezed);
  QVERIFY(!no_left);
  QVERIFY2(no_left.error().find("shoulders") != std::string::npos, no_left.error().c_str());

  // The right forearm pointing forward: no radial direction for the hand.
  Pose pointing = body.seated;
  pointing.local_rotations[body.skeleton.find("RightLowerArm")] =
      glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0));
  auto no_radial = make_headset_model(body.skeleton, pointing);
  QVERIFY(!no_radial);
  QVERIFY2(no_radial.error().find("right forearm") != std::string::npos, no_radial.error().c_str());

  // A chest tracker on a rig with no chest joint.
  const Skeleton chestless = test::chestless_rig();
  HeadsetOptions chest;
  chest.trackers[static_cast<int>(TrackerRole::kChest)] = true;
  QVERIFY(make_headset_model(chestless, make_rest_pose(chestless)));
  auto no_chest = make_headset_model(chestless, make_rest_pose(chestless), chest);
  // The arms hang from the hips: the rig has no chest role.
  QCOMPARE(map_humanoid(chestless).value()[HumanoidJoint::kChest], kNoJoint);
  QVERIFY(!no_chest);
  QVERIFY2(no_chest.error().find("chest") != std::string::npos, no_chest.error().c_str());
}

void TestHeadsetModel::real_recording_gives_finite_devices() {
  EGOREACH_REQUIRE_MOCAP();
  const BvhMotion motion = test::load_motion("source_animation-boca.bvh");
  // Frame 0 is a T-pose with the palms down.
  auto model = make_headset_model(motion.skeleton, motion.pose_at(0), everything());
  QVERIFY2(model, model ? "" : model.error().c_str());
  auto humanoid = map_humanoid(motion.skeleton);
  QVERIFY(humanoid);
  std::vector<RigidTransform> global(motion.skeleton.joint_count());
  Pose pose = motion.pose_at(0);
  const float grip_reach_m = std::hypot(0.06f, 0.025f);
  for (int frame = 0; frame < motion.frame_count; ++frame) {
    motion.pose_at(frame, pose);
    compute_global_transforms(motion.skeleton, pose, global);
    const TrackedDevices devices = derive_tracked_devices(motion.skeleton, global, model.value());
    const glm::vec3 head = global[humanoid.value()[HumanoidJoint::kHead]].translation_m;
    QVERIFY(std::abs(glm::distance(devices.head.position_m, head) - std::hypot(0.08f, 0.05f)) <
            1e-5f);
    // The performer sits facing +Z and never turns round: the view looks forward.
    QVERIFY((devices.head.orientation * glm::vec3(0, 0, -1)).z > 0.5f);
    for (const auto& [side, wrist] : {std::pair{kLeft, HumanoidJoint::kLeftHand},
                                      std::pair{kRight, HumanoidJoint::kRightHand}}) {
      const float d = glm::distance(devices.grip[side].position_m,
                                    global[humanoid.value()[wrist]].translation_m);
      QVERIFY(std::abs(d - grip_reach_m) < 1e-5f);
      QVERIFY(std::isfinite(devices.aim[side].position_m.x));
    }
  }
}

QTEST_APPLESS_MAIN(TestHeadsetModel)
#include "test_headset_model.moc"
