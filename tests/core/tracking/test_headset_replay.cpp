// The accuracy of the upper body rebuilt from what a headset reports, on every recording of
// ../shared/mocap (SPEC section 9, the acceptance criteria): wrist mean and p95 <= 1 cm,
// shoulder mean <= 3 cm, elbow mean <= 5 cm and p95 <= 8 cm, after time alignment; with
// trackers on the elbows, chest and waist, better; the recording's hand-to-face contacts
// (made true touches by the limb IK, face_touches.h) still contacts on the reconstruction.
// A patient holding the controller differently from the calibrated mount moves the wrist by
// exactly that difference, and the elbow by a bounded amount; once the calibration measures
// the grips (the two grip movements from the first frame), every recording meets the targets
// again with the controllers held off the default, and the face touches stay contacts. Bad
// first frames are refused by frame.
#include <QtTest>

#include <QDir>

#include <glm/geometric.hpp>
#include <glm/gtx/quaternion.hpp>

#include "../support/face_touches.h"
#include "../support/mocap_fixtures.h"
#include "egoreach/core/tracking/headset_replay.h"

using namespace egoreach;
using namespace egoreach::tracking;

class TestHeadsetReplay : public QObject {
  Q_OBJECT
 private slots:
  void every_recording_meets_the_targets();
  void trackers_do_better();
  void face_contacts_stay_contacts();
  void a_differently_held_controller_moves_the_wrist_by_the_difference();
  void measured_grips_meet_the_targets_on_every_recording();
  void the_reconstruction_is_handed_over_frame_by_frame();
  void a_first_frame_without_directions_is_refused();
};

namespace {

QStringList recordings() {
  return QDir(EGOREACH_MOCAP_DIR).entryList({"*.bvh"}, QDir::Files, QDir::Name);
}

void print_table(const QString& title, const ReplayResult& result) {
  qInfo("%s: lag %d frames", qPrintable(title), result.accuracy.lag_frames);
  for (int a = 0; a < kArmJointCount; ++a) {
    const ErrorStats& e = result.arm_joints[a];
    qInfo("  %-8s mean %.4f  median %.4f  p95 %.4f  max %.4f m",
          arm_joint_name(static_cast<ArmJoint>(a)), e.mean_m, e.median_m, e.p95_m, e.max_m);
  }
}

void check_targets(const ReplayResult& result, const QString& what) {
  const ErrorStats& wrist = result.arm_joints[static_cast<int>(ArmJoint::kWrist)];
  const ErrorStats& shoulder = result.arm_joints[static_cast<int>(ArmJoint::kShoulder)];
  const ErrorStats& elbow = result.arm_joints[static_cast<int>(ArmJoint::kElbow)];
  QVERIFY2(wrist.mean_m <= 0.01 && wrist.p95_m <= 0.01, qPrintable(what + " wrist"));
  QVERIFY2(shoulder.mean_m <= 0.03, qPrintable(what + " shoulder"));
  QVERIFY2(elbow.mean_m <= 0.05 && elbow.p95_m <= 0.08, qPrintable(what + " elbow"));
}

}  // namespace

void TestHeadsetReplay::every_recording_meets_the_targets() {
  EGOREACH_REQUIRE_MOCAP();
  const QStringList files = recordings();
  QVERIFY(files.contains("source_animation-boca.bvh") && files.contains("target_skeleton.bvh"));
  for (const QString& file : files) {
    const BvhMotion motion = test::load_motion(qPrintable(file));
    auto result = replay_through_headset(motion, {});
    QVERIFY2(result, result ? "" : result.error().c_str());
    print_table(file + QString(" (%1 frames)").arg(motion.frame_count), result.value());
    check_targets(result.value(), file);
    QCOMPARE(result.value().accuracy.lag_frames, 0);  // the solver does not filter
    QCOMPARE(int(result.value().accuracy.joints.size()), motion.skeleton.joint_count());
  }
}

void TestHeadsetReplay::trackers_do_better() {
  EGOREACH_REQUIRE_MOCAP();
  const BvhMotion motion = test::load_motion("source_animation-boca.bvh");
  auto plain = replay_through_headset(motion, {});
  ReplayOptions options;
  options.headset.trackers = {true, true, true, true};
  auto tracked = replay_through_headset(motion, options);
  QVERIFY(plain && tracked);
  print_table("with elbow, chest and waist trackers", tracked.value());
  check_targets(tracked.value(), "trackers");
  for (const ArmJoint joint : {ArmJoint::kShoulder, ArmJoint::kElbow}) {
    const ErrorStats& with = tracked.value().arm_joints[static_cast<int>(joint)];
    const ErrorStats& without = plain.value().arm_joints[static_cast<int>(joint)];
    QVERIFY2(with.mean_m < 0.5 * without.mean_m && with.p95_m < 0.5 * without.p95_m,
             arm_joint_name(joint));
    QVERIFY2(with.p95_m < 0.005, arm_joint_name(joint));
  }
  // Elbows alone: the elbows pinned, the shoulders placed by the trackers too.
  ReplayOptions elbows;
  elbows.headset.trackers[static_cast<int>(TrackerRole::kLeftElbow)] = true;
  elbows.headset.trackers[static_cast<int>(TrackerRole::kRightElbow)] = true;
  auto elbow_only = replay_through_headset(motion, elbows);
  QVERIFY(elbow_only);
  print_table("with elbow trackers", elbow_only.value());
  for (const ArmJoint joint : {ArmJoint::kShoulder, ArmJoint::kElbow}) {
    const ErrorStats& with = elbow_only.value().arm_joints[static_cast<int>(joint)];
    const ErrorStats& without = plain.value().arm_joints[static_cast<int>(joint)];
    QVERIFY2(with.mean_m < 0.5 * without.mean_m && with.p95_m < 0.5 * without.p95_m,
             arm_joint_name(joint));
  }
}

void TestHeadsetReplay::face_contacts_stay_contacts() {
  EGOREACH_REQUIRE_MOCAP();
  BvhMotion motion = test::load_motion("source_animation-boca.bvh");
  const BodyModel body = test::load_calibrated_body(motion, "source_surface.csv");
  // Every frame whose right hand hovers before the face becomes a touch.
  Pose pose = motion.pose_at(0);
  int touches = 0;
  for (int f = 1; f < motion.frame_count; ++f) {
    motion.pose_at(f, pose);
    if (test::touch_the_face(motion.skeleton, body, Effector::kRightHand, pose)) {
      motion.set_pose(f, pose);
      ++touches;
    }
  }
  ReplayOptions options;
  options.body = &body;
  auto result = replay_through_headset(motion, options);
  QVERIFY(result);
  const ContactAgreement& right = result.value().contacts[kRight];
  qInfo("%d face touches made; contact frames recorded %d, reconstructed %d, kept %d", touches,
        right.recorded_frames, right.reconstructed_frames, right.kept_frames);
  // BVH stores angles in degrees at the file's precision: a few touches round off the skin.
  QVERIFY(right.recorded_frames >= touches * 9 / 10 && touches >= 100);
  QCOMPARE(right.kept_frames, right.recorded_frames);
  QVERIFY(right.reconstructed_frames <= right.recorded_frames + right.recorded_frames / 20);
  check_targets(result.value(), "touched recording");
}

void TestHeadsetReplay::a_differently_held_controller_moves_the_wrist_by_the_difference() {
  EGOREACH_REQUIRE_MOCAP();
  // The patient holds the controller 1 cm deeper in the hand and turned 10 degrees about the
  // palm's normal; the solver assumes the calibrated (nominal) mount. The wrist the solver
  // infers is then off by the same rigid offset in every frame:
  // |(grip_true * grip_nominal^-1).translation|; the elbow stays within a bound.
  const BvhMotion motion = test::load_motion("source_animation-boca.bvh");
  const Pose calibration = motion.pose_at(0);
  HeadsetOptions held;
  held.geometry.grip_distal_m += 0.01f;
  auto nominal = make_headset_model(motion.skeleton, calibration);
  auto actual = make_headset_model(motion.skeleton, calibration, held);
  QVERIFY(nominal && actual);
  for (DeviceMount& grip : actual.value().grip)
    grip.in_joint.rotation =
        grip.in_joint.rotation * glm::angleAxis(glm::radians(10.0f), glm::vec3(1, 0, 0));
  auto solver = UpperBodySolver::create(motion.skeleton, calibration, nominal.value());
  QVERIFY(solver);
  const HumanoidMap& humanoid = solver.value().humanoid();
  std::array<float, kHandCount> expected_m{};
  for (const int side : {kLeft, kRight}) {
    const RigidTransform& t = actual.value().grip[side].in_joint;
    const RigidTransform& n = nominal.value().grip[side].in_joint;
    // wrist_inferred = wrist * t * n^-1: its offset from the true wrist, in the wrist's frame.
    expected_m[side] =
        glm::length(t.translation_m - (t.rotation * glm::conjugate(n.rotation)) * n.translation_m);
  }
  std::vector<RigidTransform> global(motion.skeleton.joint_count());
  Pose pose = calibration, out = calibration;
  double elbow_sum_m = 0.0;
  for (int f = 0; f < motion.frame_count; ++f) {
    motion.pose_at(f, pose);
    compute_global_transforms(motion.skeleton, pose, global);
    const UpperBodyReport& report =
        solver.value().solve(derive_tracked_devices(motion.skeleton, global, actual.value()), out);
    for (const auto& [side, wrist, elbow] :
         {std::tuple{kLeft, HumanoidJoint::kLeftHand, HumanoidJoint::kLeftLowerArm},
          std::tuple{kRight, HumanoidJoint::kRightHand, HumanoidJoint::kRightLowerArm}}) {
      const float error = glm::distance(solver.value().global()[humanoid[wrist]].translation_m,
                                        global[humanoid[wrist]].translation_m);
      // A wrist beyond the arm's reach (the arms out, the grip deeper) stops short by its miss.
      QVERIFY2(std::abs(error - expected_m[side]) <= 1e-4f + report.wrist_miss_m[side],
               qPrintable(QString("frame %1: wrist off by %2, expected %3")
                              .arg(f)
                              .arg(error)
                              .arg(expected_m[side])));
      elbow_sum_m += glm::distance(solver.value().global()[humanoid[elbow]].translation_m,
                                   global[humanoid[elbow]].translation_m);
    }
  }
  const double elbow_mean_m = elbow_sum_m / (2.0 * motion.frame_count);
  qInfo(
      "controller held 1 cm deeper and turned 10 degrees: wrist off by %.4f / %.4f m, elbow "
      "mean %.4f m",
      double(expected_m[kLeft]), double(expected_m[kRight]), elbow_mean_m);
  QVERIFY(expected_m[kLeft] > 0.01f && expected_m[kLeft] < 0.025f);
  // The swivel rule reads the forearm from the hand's orientation, so a controller turned in
  // the palm turns the forearm with it: 10 degrees bring the elbow's mean error from 1.5 cm
  // (the calibrated mount) to about 5 cm. Bounded, not the target: measuring that angle needs a
  // posture that shows the forearm.
  QVERIFY(elbow_mean_m <= 0.08);
}

void TestHeadsetReplay::measured_grips_meet_the_targets_on_every_recording() {
  EGOREACH_REQUIRE_MOCAP();
  const float deg = 3.14159265f / 180.0f;
  const GripHold holds[] = {{0.01f, 0.0f, 0.0f, 10.0f * deg, 0.0f},
                            {0.02f, 0.015f, 20.0f * deg, 20.0f * deg, 20.0f * deg},
                            {-0.02f, -0.015f, -20.0f * deg, -20.0f * deg, -20.0f * deg}};
  for (const QString& file : recordings()) {
    const BvhMotion motion = test::load_motion(qPrintable(file));
    for (const GripHold& hold : holds) {
      ReplayOptions options;
      options.held = hold;
      auto assumed = replay_through_headset(motion, options);
      options.measure_grips = true;
      auto measured = replay_through_headset(motion, options);
      QVERIFY2(assumed && measured, measured ? "" : measured.error().c_str());
      const QString what = file + QString(" held %1 m %2 m %3 %4 %5 degrees")
                                      .arg(hold.depth_m)
                                      .arg(hold.lateral_m)
                                      .arg(glm::degrees(hold.roll_rad))
                                      .arg(glm::degrees(hold.pitch_rad))
                                      .arg(glm::degrees(hold.yaw_rad));
      print_table(what + ", the default assumed", assumed.value());
      print_table(what + ", measured", measured.value());
      check_targets(measured.value(), what);
      // The default hold assumed puts the wrist off by the hold's shift.
      QVERIFY(assumed.value().arm_joints[static_cast<int>(ArmJoint::kWrist)].mean_m > 0.009);
      QVERIFY(measured.value().measured_grips.has_value());
      for (const int side : {kLeft, kRight}) {
        const GripOffset& m = (*measured.value().measured_grips)[side];
        const GripOffset& truth = measured.value().held_grips[side];
        QVERIFY2(glm::distance(m.wrist_in_grip_m, truth.wrist_in_grip_m) < 0.001f,
                 qPrintable(what));
        QVERIFY2(glm::dot(m.distal, truth.distal) > std::cos(2.0f * deg), qPrintable(what));
        QVERIFY2(glm::dot(m.palmar, truth.palmar) > std::cos(3.0f * deg), qPrintable(what));
      }
    }
  }
  // The face touches stay contacts with a measured off-default hold.
  BvhMotion motion = test::load_motion("source_animation-boca.bvh");
  const BodyModel body = test::load_calibrated_body(motion, "source_surface.csv");
  Pose pose = motion.pose_at(0);
  for (int f = 1; f < motion.frame_count; ++f) {
    motion.pose_at(f, pose);
    if (test::touch_the_face(motion.skeleton, body, Effector::kRightHand, pose))
      motion.set_pose(f, pose);
  }
  ReplayOptions options;
  options.body = &body;
  options.held = holds[1];
  options.measure_grips = true;
  auto result = replay_through_headset(motion, options);
  QVERIFY(result);
  const ContactAgreement& right = result.value().contacts[kRight];
  qInfo("held off the default, measured: contact frames recorded %d, reconstructed %d, kept %d",
        right.recorded_frames, right.reconstructed_frames, right.kept_frames);
  QVERIFY(right.recorded_frames >= 100);
  QCOMPARE(right.kept_frames, right.recorded_frames);
  check_targets(result.value(), "touched recording, measured grips");
}

void TestHeadsetReplay::the_reconstruction_is_handed_over_frame_by_frame() {
  EGOREACH_REQUIRE_MOCAP();
  const BvhMotion motion = test::load_motion("source_animation-boca.bvh");
  int next = 0;
  bool in_order = true;
  Pose last;
  auto result = replay_through_headset(motion, {}, [&](int frame, const Pose& pose) {
    in_order = in_order && frame == next++;
    last = pose;
  });
  QVERIFY(result);
  QVERIFY(in_order);
  QCOMPARE(next, motion.frame_count);
  // The last frame's wrists, by forward kinematics of the handed-over pose, are the recording's.
  std::vector<RigidTransform> a(motion.skeleton.joint_count()), b(a.size());
  compute_global_transforms(motion.skeleton, motion.pose_at(motion.frame_count - 1), a);
  compute_global_transforms(motion.skeleton, last, b);
  const JointIndex hand = motion.skeleton.find("RightHand");
  QVERIFY(glm::distance(a[hand].translation_m, b[hand].translation_m) < 1e-5f);
}

void TestHeadsetReplay::a_first_frame_without_directions_is_refused() {
  EGOREACH_REQUIRE_MOCAP();
  BvhMotion motion = test::load_motion("target_skeleton.bvh");
  // The first frame with the right forearm turned to point forward.
  Pose pose = motion.pose_at(0);
  std::vector<RigidTransform> global(motion.skeleton.joint_count());
  compute_global_transforms(motion.skeleton, pose, global);
  const HumanoidMap humanoid = map_humanoid(motion.skeleton).value();
  const JointIndex elbow = humanoid[HumanoidJoint::kRightLowerArm];
  const glm::vec3 forearm =
      global[humanoid[HumanoidJoint::kRightHand]].translation_m - global[elbow].translation_m;
  set_global_rotation(
      motion.skeleton, global, elbow,
      glm::rotation(glm::normalize(forearm), glm::vec3(0, 0, 1)) * global[elbow].rotation, pose);
  motion.set_pose(0, pose);
  auto result = replay_through_headset(motion, {});
  QVERIFY(!result);
  QVERIFY2(result.error().find("frame 0") != std::string::npos &&
               result.error().find("right forearm") != std::string::npos,
           result.error().c_str());
}

QTEST_APPLESS_MAIN(TestHeadsetReplay)
#include "test_headset_replay.moc"
