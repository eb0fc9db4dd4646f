// The calibration in the headset, on postures whose truth is known: synthetic seated
// patients of three statures (the default humanoid) and the real recording (its arms-out
// T-pose and arms-hanging frames, the shoulder touches made from them by the limb IK, the grip
// movements from the hanging frame), with the touching palm on the skin as the body model has
// it rather than where the calibration assumes it. The measured proportions are within a
// centimetre or two of the truth, the calibrated skeleton puts the eyes where they were seen,
// and reconstructing the whole recording on the calibrated skeleton meets SPEC section 9's
// targets, with the controllers held as the default assumes or off it (measured, under 2 mm
// and a degree of jitter). Noisy samples with
// glances aside still calibrate; postures without their devices or out of a seated adult's
// range are refused, naming the posture.
#include <QtTest>

#include <random>

#include <glm/geometric.hpp>

#include "../support/mocap_fixtures.h"
#include "egoreach/core/ik/limb_pose.h"
#include "egoreach/core/simulation/default_humanoid.h"
#include "egoreach/core/tracking/calibration_postures.h"
#include "egoreach/core/tracking/headset_calibration.h"
#include "egoreach/core/tracking/tracking_accuracy.h"
#include "egoreach/core/tracking/upper_body_solver.h"

using namespace egoreach;
using namespace egoreach::tracking;

class TestHeadsetCalibration : public QObject {
  Q_OBJECT
 private slots:
  void synthetic_patients_are_measured();
  void calibrated_skeleton_sees_what_the_headset_saw();
  void noisy_samples_and_glances_still_calibrate();
  void recording_calibrates_and_meets_the_targets();
  void bad_postures_are_refused_by_name();
};

namespace {

// A body, its headset and the postures' frames.
struct Subject {
  Skeleton skeleton;
  HumanoidMap humanoid;
  HeadsetModel mounts;
  std::array<float, kHandCount> upper_arm_radius_m{};  // the skin above each shoulder joint
};

Subject make_subject(Skeleton skeleton, const Pose& reference, const BodyModel& body) {
  Subject s;
  s.skeleton = std::move(skeleton);
  s.humanoid = map_humanoid(s.skeleton).value();
  s.mounts = make_headset_model(s.skeleton, reference).value();
  for (const LimbCapsule& capsule : body.capsules) {
    if (capsule.role == HumanoidJoint::kLeftUpperArm)
      s.upper_arm_radius_m[kLeft] = capsule.radius_m;
    if (capsule.role == HumanoidJoint::kRightUpperArm)
      s.upper_arm_radius_m[kRight] = capsule.radius_m;
  }
  return s;
}

TrackedDevices devices_of(const Subject& s, const Pose& pose) {
  std::vector<RigidTransform> global(s.skeleton.joint_count());
  compute_global_transforms(s.skeleton, pose, global);
  return derive_tracked_devices(s.skeleton, global, s.mounts);
}

glm::vec3 joint_at(const Subject& s, const Pose& pose, HumanoidJoint joint) {
  std::vector<RigidTransform> global(s.skeleton.joint_count());
  compute_global_transforms(s.skeleton, pose, global);
  return global[s.humanoid[joint]].translation_m;
}

// `base` with the palm of the hand on `side`, holding its controller, laid on top of the other
// shoulder: the grip on the skin above the shoulder joint (the upper arm's capsule radius),
// the palm facing down, the fingers pointing out over the shoulder. nullopt when the arm
// cannot reach.
std::optional<Pose> touch_shoulder(const Subject& s, const Pose& base, int side) {
  const int touched = 1 - side;
  const bool left = side == kLeft;
  Pose pose = base;
  std::vector<RigidTransform> global(s.skeleton.joint_count());
  compute_global_transforms(s.skeleton, pose, global);
  const HumanoidJoint touched_joint =
      touched == kLeft ? HumanoidJoint::kLeftUpperArm : HumanoidJoint::kRightUpperArm;
  const glm::vec3 shoulder_m = global[s.humanoid[touched_joint]].translation_m;
  const glm::vec3 up(0, 1, 0);
  const glm::vec3 grip_m = shoulder_m + s.upper_arm_radius_m[touched] * up;
  // The body's left, from the shoulders.
  const glm::vec3 body_left =
      glm::normalize(global[s.humanoid[HumanoidJoint::kLeftUpperArm]].translation_m -
                     global[s.humanoid[HumanoidJoint::kRightUpperArm]].translation_m);
  const glm::vec3 distal = touched == kLeft ? body_left : -body_left;
  const glm::vec3 palmar = -up;
  const glm::vec3 radial = left ? glm::cross(palmar, distal) : glm::cross(distal, palmar);
  // The grip's axes (tracked_devices.h): +X out of the left palm / into the right one, +Y
  // proximal, -Z radial.
  const glm::vec3 x = left ? palmar : -palmar;
  const glm::quat grip_rotation = glm::quat_cast(glm::mat3(x, -distal, -radial));
  const DeviceMount& mount = s.mounts.grip[side];
  const glm::quat hand_rotation = grip_rotation * glm::conjugate(mount.in_joint.rotation);
  const glm::vec3 wrist_m = grip_m - hand_rotation * mount.in_joint.translation_m;
  const LimbChain chain{
      s.humanoid[left ? HumanoidJoint::kLeftUpperArm : HumanoidJoint::kRightUpperArm],
      s.humanoid[left ? HumanoidJoint::kLeftLowerArm : HumanoidJoint::kRightLowerArm],
      s.humanoid[left ? HumanoidJoint::kLeftHand : HumanoidJoint::kRightHand]};
  LimbIkSolver ik(glm::vec3(0, -1, 0));
  if (!meet_limb_goal(s.skeleton, chain, ik, wrist_m, hand_rotation, pose, global).reached)
    return std::nullopt;
  return pose;
}

Pose t_pose_of(const Skeleton& skeleton, const Pose& seated) {
  Pose pose = seated;
  pose.local_rotations[skeleton.find("LeftUpperArm")] =
      glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
  pose.local_rotations[skeleton.find("RightUpperArm")] =
      glm::angleAxis(glm::radians(-90.0f), glm::vec3(0, 0, 1));
  return pose;
}

// The two grip movements from `pose` (arms hanging), as calibration_postures.h performs them.
void add_grip_movements(const Subject& s, const Pose& pose, CalibrationSamples& samples) {
  auto performer = PosturePerformer::create(s.skeleton, pose, s.mounts);
  if (!performer)
    qFatal("%s", performer.error().c_str());
  samples.turn_wrists =
      performer.value().perform(CalibrationPosture::kTurnWrists, 180, 90.0).value();
  samples.bend_elbows =
      performer.value().perform(CalibrationPosture::kBendElbows, 225, 90.0).value();
}

// The six postures of a default humanoid of stature h, a few frames each for the held ones.
CalibrationSamples synthetic_samples(const Subject& s, const Pose& seated, int frames) {
  CalibrationSamples samples;
  add_grip_movements(s, seated, samples);
  const Pose out = t_pose_of(s.skeleton, seated);
  const Pose touch_left = touch_shoulder(s, seated, kRight).value();
  const Pose touch_right = touch_shoulder(s, seated, kLeft).value();
  for (int i = 0; i < frames; ++i) {
    samples.upright.push_back(devices_of(s, seated));
    samples.arms_out.push_back(devices_of(s, out));
    samples.touch_left_shoulder.push_back(devices_of(s, touch_left));
    samples.touch_right_shoulder.push_back(devices_of(s, touch_right));
  }
  return samples;
}

struct Synthetic {
  Skeleton skeleton;
  Pose seated;
  Subject subject;
};

Synthetic synthetic(float height_m) {
  Skeleton skeleton = simulation::make_default_humanoid(height_m);
  const Pose seated = simulation::make_seated_pose(skeleton);
  const BodyModel body = build_body_from_proportions(skeleton, seated).value();
  Subject subject = make_subject(skeleton, seated, body);
  return {std::move(skeleton), seated, std::move(subject)};
}

}  // namespace

void TestHeadsetCalibration::synthetic_patients_are_measured() {
  for (const float h : {1.55f, 1.70f, 1.88f}) {
    const Synthetic p = synthetic(h);
    const Subject& s = p.subject;
    auto calibration = calibrate_in_headset(synthetic_samples(s, p.seated, 3));
    QVERIFY2(calibration, calibration ? "" : calibration.error().c_str());
    const BodyProportions& m = calibration.value().proportions;
    // The truth, from the skeleton.
    const glm::vec3 left_m = joint_at(s, p.seated, HumanoidJoint::kLeftUpperArm);
    const glm::vec3 right_m = joint_at(s, p.seated, HumanoidJoint::kRightUpperArm);
    const float arm_m = (0.186f + 0.146f) * h;
    const Pose out = t_pose_of(s.skeleton, p.seated);
    const float span_m = glm::distance(joint_at(s, out, HumanoidJoint::kLeftHand),
                                       joint_at(s, out, HumanoidJoint::kRightHand));
    const float eyes_m = devices_of(s, p.seated).head.position_m.y;
    const QString at = QString("stature %1: ").arg(h);
    QVERIFY2(std::abs(m.eye_height_m - eyes_m) < 1e-5f, qPrintable(at + "eyes"));
    // The palm lies on the skin (4-5 cm above the joint), not 5 cm above: within 1.5 cm.
    QVERIFY2(std::abs(m.shoulder_width_m - glm::distance(left_m, right_m)) < 0.015f,
             qPrintable(at + QString("width %1").arg(m.shoulder_width_m)));
    for (const int side : {kLeft, kRight}) {
      QVERIFY2(std::abs(m.measured_arm_m[side] - arm_m) < 0.015f,
               qPrintable(at + QString("arm %1 vs %2").arg(m.measured_arm_m[side]).arg(arm_m)));
    }
    QVERIFY(std::abs(m.upper_arm_m + m.forearm_m -
                     std::max(m.measured_arm_m[0], m.measured_arm_m[1])) < 1e-6f);
    QVERIFY(std::abs(m.upper_arm_m / (m.upper_arm_m + m.forearm_m) - 0.186f / 0.332f) < 1e-5f);
    // The stature is the humanoid's own, though its wrist span is 0.923 of it, not the 0.784
    // a span equal to the stature implies: within the arm's 1.5 cm over 0.332.
    QVERIFY2(std::abs(m.stature_m - h) < 0.015f / 0.332f,
             qPrintable(at + QString("stature %1").arg(m.stature_m)));
    QVERIFY2(std::abs(span_m - 0.923f * h) < 0.01f,
             qPrintable(at + QString("span %1").arg(span_m)));
  }
}

void TestHeadsetCalibration::calibrated_skeleton_sees_what_the_headset_saw() {
  const Synthetic p = synthetic(1.7f);
  const CalibrationSamples samples = synthetic_samples(p.subject, p.seated, 2);
  auto calibration = calibrate_in_headset(samples);
  QVERIFY(calibration);
  const HeadsetCalibration& c = calibration.value();
  std::vector<RigidTransform> global(c.skeleton.joint_count());
  compute_global_transforms(c.skeleton, c.calibration_pose, global);
  // The calibrated body wears its headset where the patient's was seen.
  const TrackedDevices seen = samples.upright[0];
  const TrackedDevices worn = derive_tracked_devices(c.skeleton, global, c.mounts);
  QVERIFY2(
      glm::distance(worn.head.position_m, seen.head.position_m) < 1e-4f,
      qPrintable(QString("%1 m").arg(glm::distance(worn.head.position_m, seen.head.position_m))));
  QVERIFY(std::abs(glm::dot(worn.head.orientation, seen.head.orientation)) > 1.0f - 1e-5f);
  // The shoulders where the touches put them; arm bones as measured; canonical names.
  const auto at = [&](const char* joint) { return global[c.skeleton.find(joint)].translation_m; };
  for (const auto& [shoulder, posture, hand] :
       {std::tuple{"LeftUpperArm", &samples.touch_left_shoulder, kRight},
        std::tuple{"RightUpperArm", &samples.touch_right_shoulder, kLeft}}) {
    const glm::vec3 palm = (*posture)[0].grip[hand].position_m;
    QVERIFY(glm::distance(at(shoulder), palm - glm::vec3(0.0f, kShoulderBelowPalmM, 0.0f)) < 1e-5f);
  }
  QVERIFY(std::abs(glm::distance(at("LeftUpperArm"), at("LeftLowerArm")) -
                   c.proportions.upper_arm_m) < 1e-5f);
  QVERIFY(std::abs(glm::distance(at("RightLowerArm"), at("RightHand")) - c.proportions.forearm_m) <
          1e-5f);
  // Seated: the knees at the hips' height, in front of them; arms hanging.
  QVERIFY(std::abs(at("LeftLowerLeg").y - at("LeftUpperLeg").y) < 0.01f);
  QVERIFY(at("LeftHand").y < at("LeftLowerArm").y && at("LeftLowerArm").y < at("LeftUpperArm").y);
  // The body model follows the skeleton and the solver accepts the calibration.
  QVERIFY(!c.body.capsules.empty());
  QVERIFY(UpperBodySolver::create(c.skeleton, c.calibration_pose, c.mounts));
  // Reconstructing the patient on the calibrated skeleton: the wrists land on the truth's
  // wrists (the grip's offset is the same on every rig).
  auto solver = UpperBodySolver::create(c.skeleton, c.calibration_pose, c.mounts).value();
  Pose rebuilt = c.calibration_pose;
  solver.solve(samples.touch_left_shoulder[0], rebuilt);
  const glm::vec3 truth_wrist = joint_at(
      p.subject, touch_shoulder(p.subject, p.seated, kRight).value(), HumanoidJoint::kRightHand);
  QVERIFY(glm::distance(solver.global()[c.skeleton.find("RightHand")].translation_m, truth_wrist) <
          1e-4f);
}

void TestHeadsetCalibration::noisy_samples_and_glances_still_calibrate() {
  const Synthetic p = synthetic(1.7f);
  auto clean = calibrate_in_headset(synthetic_samples(p.subject, p.seated, 1));
  QVERIFY(clean);
  CalibrationSamples noisy = synthetic_samples(p.subject, p.seated, 60);
  std::mt19937 rng(9);
  std::normal_distribution<float> jitter(0.0f, 0.002f);
  for (auto* posture :
       {&noisy.upright, &noisy.arms_out, &noisy.touch_left_shoulder, &noisy.touch_right_shoulder}) {
    for (std::size_t i = 0; i < posture->size(); ++i) {
      TrackedDevices& d = (*posture)[i];
      for (DevicePose* device : {&d.head, &d.grip[kLeft], &d.grip[kRight]})
        device->position_m += glm::vec3(jitter(rng), jitter(rng), jitter(rng));
      if (i % 10 == 3) {  // a glance aside, a controller waved, a lost frame
        d.head.orientation = glm::angleAxis(1.0f, glm::vec3(0, 1, 0)) * d.head.orientation;
        d.grip[kLeft].position_m += glm::vec3(0.2f, 0.0f, 0.0f);
        d.grip[kRight].valid = false;
      }
    }
  }
  auto calibration = calibrate_in_headset(noisy);
  QVERIFY2(calibration, calibration ? "" : calibration.error().c_str());
  const BodyProportions& a = clean.value().proportions;
  const BodyProportions& b = calibration.value().proportions;
  QVERIFY(std::abs(a.eye_height_m - b.eye_height_m) < 0.002f);
  QVERIFY(std::abs(a.shoulder_width_m - b.shoulder_width_m) < 0.003f);
  QVERIFY(std::abs(a.upper_arm_m - b.upper_arm_m) < 0.003f);
  QVERIFY(std::abs(a.stature_m - b.stature_m) < 0.01f);
}

namespace {
void check_recording_calibration(const BvhMotion& motion, const BodyModel& body,
                                 const GripHold& hold);
}  // namespace

void TestHeadsetCalibration::recording_calibrates_and_meets_the_targets() {
  EGOREACH_REQUIRE_MOCAP();
  const BvhMotion motion = test::load_motion("source_animation-boca.bvh");
  const BodyModel body = test::load_calibrated_body(motion, "source_surface.csv");
  // The default hold, the controller 1 cm deeper and turned 10 degrees about the palm's
  // normal, and a corner of the grid of grip_offset's test: the calibration measures each.
  const float deg = 3.14159265f / 180.0f;
  for (const GripHold& hold : {GripHold{}, GripHold{0.01f, 0.0f, 0.0f, 10.0f * deg, 0.0f},
                               GripHold{-0.02f, 0.015f, 20.0f * deg, -20.0f * deg, 20.0f * deg}}) {
    check_recording_calibration(motion, body, hold);
    if (QTest::currentTestFailed())
      return;
  }
}

namespace {

void check_recording_calibration(const BvhMotion& motion, const BodyModel& body,
                                 const GripHold& hold) {
  // Frame 0 is the T-pose the mounts are read in; the patient holds the controllers so.
  Subject s = make_subject(motion.skeleton, motion.pose_at(0), body);
  hold_grips(hold, s.mounts);
  // Frames 0-39: arms out; 160-199: arms hanging, sitting still. The touches are made from
  // the hanging frames.
  CalibrationSamples samples;
  Pose pose = motion.pose_at(0);
  for (int f = 0; f < 40; ++f) {
    motion.pose_at(f, pose);
    samples.arms_out.push_back(devices_of(s, pose));
  }
  for (int f = 160; f < 200; ++f) {
    motion.pose_at(f, pose);
    samples.upright.push_back(devices_of(s, pose));
    samples.touch_left_shoulder.push_back(devices_of(s, touch_shoulder(s, pose, kRight).value()));
    samples.touch_right_shoulder.push_back(devices_of(s, touch_shoulder(s, pose, kLeft).value()));
  }
  motion.pose_at(180, pose);
  add_grip_movements(s, pose, samples);
  // A headset's jitter on every sample: 2 mm and 1 degree.
  std::mt19937 rng(23);
  std::normal_distribution<float> n(0.0f, 1.0f);
  for (auto* posture :
       {&samples.upright, &samples.arms_out, &samples.touch_left_shoulder,
        &samples.touch_right_shoulder, &samples.turn_wrists, &samples.bend_elbows}) {
    for (TrackedDevices& d : *posture) {
      for (DevicePose* device : {&d.head, &d.grip[kLeft], &d.grip[kRight]}) {
        device->position_m += 0.002f * glm::vec3(n(rng), n(rng), n(rng));
        device->orientation =
            glm::normalize(glm::angleAxis(glm::radians(1.0f) * n(rng),
                                          glm::normalize(glm::vec3(n(rng), n(rng), n(rng)))) *
                           device->orientation);
      }
    }
  }
  auto calibration = calibrate_in_headset(samples);
  QVERIFY2(calibration, calibration ? "" : calibration.error().c_str());
  const HeadsetCalibration& c = calibration.value();
  const BodyProportions& m = c.proportions;
  motion.pose_at(180, pose);
  const glm::vec3 left_m = joint_at(s, pose, HumanoidJoint::kLeftUpperArm);
  const glm::vec3 right_m = joint_at(s, pose, HumanoidJoint::kRightUpperArm);
  const float upper_m = glm::distance(right_m, joint_at(s, pose, HumanoidJoint::kRightLowerArm));
  const float arm_m = upper_m + glm::distance(joint_at(s, pose, HumanoidJoint::kRightLowerArm),
                                              joint_at(s, pose, HumanoidJoint::kRightHand));
  qInfo(
      "recording: shoulders %.3f m apart (measured %.3f), arm %.3f m (measured %.3f, %.3f: "
      "the T-pose's elbows are bent 29 degrees), stature %.2f m, eyes %.2f m",
      double(glm::distance(left_m, right_m)), double(m.shoulder_width_m), double(arm_m),
      double(m.measured_arm_m[kLeft]), double(m.measured_arm_m[kRight]), double(m.stature_m),
      double(m.eye_height_m));
  QVERIFY(std::abs(m.shoulder_width_m - glm::distance(left_m, right_m)) < 0.01f);
  QVERIFY(std::abs(std::max(m.measured_arm_m[0], m.measured_arm_m[1]) - arm_m) < 0.03f);
  // The subject is 1.71 m tall (the rig's head end site above its soles), its arm 0.315 of
  // that rather than Drillis & Contini's 0.332, and held 2 cm short: the estimate is low by
  // 8 %, within 10 %.
  QVERIFY2(std::abs(m.stature_m - 1.71f) < 0.171f, qPrintable(QString::number(m.stature_m)));

  // The whole recording rebuilt on the calibrated skeleton, compared joint by joint.
  auto solver = UpperBodySolver::create(c.skeleton, c.calibration_pose, c.mounts);
  QVERIFY2(solver, solver ? "" : solver.error().c_str());
  const std::array<std::pair<HumanoidJoint, const char*>, 6> compared = {
      {{HumanoidJoint::kLeftUpperArm, "LeftUpperArm"},
       {HumanoidJoint::kRightUpperArm, "RightUpperArm"},
       {HumanoidJoint::kLeftLowerArm, "LeftLowerArm"},
       {HumanoidJoint::kRightLowerArm, "RightLowerArm"},
       {HumanoidJoint::kLeftHand, "LeftHand"},
       {HumanoidJoint::kRightHand, "RightHand"}}};
  JointTracks recorded{6, {}}, rebuilt{6, {}};
  std::vector<RigidTransform> global(motion.skeleton.joint_count());
  Pose out = c.calibration_pose;
  for (int f = 0; f < motion.frame_count; ++f) {
    motion.pose_at(f, pose);
    compute_global_transforms(motion.skeleton, pose, global);
    solver.value().solve(derive_tracked_devices(motion.skeleton, global, s.mounts), out);
    for (const auto& [role, name] : compared) {
      recorded.positions_m.push_back(global[s.humanoid[role]].translation_m);
      rebuilt.positions_m.push_back(solver.value().global()[c.skeleton.find(name)].translation_m);
    }
  }
  const int shoulders[] = {0, 1}, elbows[] = {2, 3}, wrists[] = {4, 5};
  const ErrorStats shoulder = pooled_errors(recorded, rebuilt, 0, shoulders);
  const ErrorStats elbow = pooled_errors(recorded, rebuilt, 0, elbows);
  const ErrorStats wrist = pooled_errors(recorded, rebuilt, 0, wrists);
  qInfo(
      "hold %.3f m %.3f m %.0f %.0f %.0f degrees; calibrated skeleton, mean / p95: wrist %.4f / "
      "%.4f m, shoulder %.4f / %.4f m, elbow "
      "%.4f / %.4f m",
      double(hold.depth_m), double(hold.lateral_m), double(glm::degrees(hold.roll_rad)),
      double(glm::degrees(hold.pitch_rad)), double(glm::degrees(hold.yaw_rad)), wrist.mean_m,
      wrist.p95_m, shoulder.mean_m, shoulder.p95_m, elbow.mean_m, elbow.p95_m);
  QVERIFY(wrist.mean_m <= 0.01 && wrist.p95_m <= 0.01);
  QVERIFY(shoulder.mean_m <= 0.03);
  QVERIFY(elbow.mean_m <= 0.05 && elbow.p95_m <= 0.08);
  // The hold as measured: the wrist within 4 mm, the forearm's direction within 2 degrees of
  // the forearm of frame 180, the pose the movements started from (its wrist is not as
  // straight as frame 0's, which the default mount is read in).
  motion.pose_at(180, pose);
  compute_global_transforms(motion.skeleton, pose, global);
  for (const int side : {kLeft, kRight}) {
    const GripOffset truth = held_grip_offset(nominal_grip_offset({}, side), hold);
    const GripOffset& measured = c.grips[side];
    const glm::vec3 forearm =
        joint_at(s, pose, side == kLeft ? HumanoidJoint::kLeftHand : HumanoidJoint::kRightHand) -
        joint_at(s, pose,
                 side == kLeft ? HumanoidJoint::kLeftLowerArm : HumanoidJoint::kRightLowerArm);
    const DevicePose grip = mounted_pose(s.mounts.grip[side], global);
    const glm::vec3 forearm_in_grip = glm::conjugate(grip.orientation) * glm::normalize(forearm);
    const float wrist_m = glm::distance(truth.wrist_in_grip_m, measured.wrist_in_grip_m);
    const float distal_deg =
        glm::degrees(std::acos(std::min(1.0f, glm::dot(forearm_in_grip, measured.distal))));
    qInfo("  side %d: the wrist measured %.4f m off, the forearm %.2f degrees", side,
          double(wrist_m), double(distal_deg));
    QVERIFY(wrist_m < 0.004f && distal_deg < 2.0f);
  }
}

}  // namespace

void TestHeadsetCalibration::bad_postures_are_refused_by_name() {
  const Synthetic p = synthetic(1.7f);
  const CalibrationSamples good = synthetic_samples(p.subject, p.seated, 2);
  QVERIFY(calibrate_in_headset(good));
  const auto refused = [](const CalibrationSamples& samples, const char* words) {
    auto result = calibrate_in_headset(samples);
    if (result)
      return QString("accepted");
    return QString::fromStdString(result.error()).contains(words)
               ? QString()
               : QString::fromStdString(result.error());
  };
  CalibrationSamples no_upright = good;
  no_upright.upright.clear();
  QCOMPARE(refused(no_upright, "upright: no sample with the headset tracked"), QString());
  CalibrationSamples lost_head = good;
  for (TrackedDevices& d : lost_head.upright)
    d.head.valid = false;
  QCOMPARE(refused(lost_head, "upright: no sample"), QString());
  CalibrationSamples no_touch = good;
  for (TrackedDevices& d : no_touch.touch_right_shoulder)
    d.grip[kLeft].valid = false;
  QCOMPARE(refused(no_touch, "touch the right shoulder: no sample with the left controller"),
           QString());
  CalibrationSamples arms_down = good;
  arms_down.arms_out = good.upright;
  QCOMPARE(refused(arms_down, "arms out: the wrists are"), QString());
  CalibrationSamples on_the_floor = good;
  for (auto* posture : {&on_the_floor.upright, &on_the_floor.arms_out,
                        &on_the_floor.touch_left_shoulder, &on_the_floor.touch_right_shoulder}) {
    for (TrackedDevices& d : *posture) {
      for (DevicePose* device : {&d.head, &d.grip[kLeft], &d.grip[kRight]})
        device->position_m.y -= 1.0f;  // the floor level was never set
    }
  }
  QCOMPARE(refused(on_the_floor, "above the floor, not 0.8 to 2 m"), QString());
  CalibrationSamples swapped = good;
  std::swap(swapped.touch_left_shoulder, swapped.touch_right_shoulder);
  QVERIFY(!calibrate_in_headset(swapped));
  CalibrationSamples looking_down = good;
  for (TrackedDevices& d : looking_down.upright)
    d.head.orientation = glm::angleAxis(glm::radians(-80.0f), glm::vec3(1, 0, 0));
  QCOMPARE(refused(looking_down, "look straight ahead"), QString());
}

QTEST_APPLESS_MAIN(TestHeadsetCalibration)
#include "test_headset_calibration.moc"
