// A decoded recording as BVH: written, read back with the project's BVH reader, and posed
// by forward kinematics, every joint of every frame lands where the recording has it
// (and so within the format's tolerances of the captured motion); the file is in
// centimetres with the recorded skeleton, frame time and frame count; joints whose
// translation the recording stores get position channels; empty recordings, gaps from
// dropped frames and inferred skeletons give valid files.
#include <QtTest>

#include <filesystem>
#include <numbers>

#include "egoreach/core/motion/bvh.h"
#include "egoreach/db/motion_bvh_export.h"
#include "egoreach/db/motion_format.h"
#include "motion_test_support.h"

using namespace egoreach;
using namespace egoreach::db;
using namespace egoreach::db::testing;

class TestMotionBvhExport : public QObject {
  Q_OBJECT
 private slots:
  void real_capture_reads_back_as_recorded();
  void translated_joints_get_position_channels();
  void empty_recording_and_dropped_frames();
  void inferred_skeleton_exports();
};

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

MotionRecording decoded(const std::string& blob) {
  auto r = decode_motion_recording(blob);
  if (!r.ok())
    qFatal("%s", r.error().c_str());
  return std::move(r).value();
}

std::string encode(const Skeleton& skeleton, const std::vector<MotionFrame>& frames) {
  MotionEncoder encoder(skeleton);
  for (const MotionFrame& f : frames)
    encoder.add(f.time_s, f.joints);
  return encoder.take();
}

// The BVH text read back, and the largest distance of its forward kinematics from
// `expected` (world samples per frame), joints matched by name.
struct ReadBack {
  BvhMotion motion;
  double position_m = 0.0;
  double rotation_rad = 0.0;
};

ReadBack read_back(const std::string& text, const Skeleton& skeleton,
                   const std::vector<std::vector<JointSample>>& expected) {
  ReadBack out;
  auto parsed = parse_bvh(text, "export.bvh");
  if (!parsed.ok())
    qFatal("%s", parsed.error().c_str());
  out.motion = std::move(parsed).value();
  Pose pose = make_rest_pose(out.motion.skeleton);
  for (int f = 0; f < out.motion.frame_count; ++f) {
    out.motion.pose_at(f, pose);
    const std::vector<JointSample> world = world_samples(out.motion.skeleton, pose);
    for (int j = 0; j < skeleton.joint_count(); ++j) {
      const JointIndex k = out.motion.skeleton.find(skeleton.name(j));
      if (k == kNoJoint)
        qFatal("joint %s missing", skeleton.name(j).c_str());
      const JointSample& e = expected[static_cast<std::size_t>(f)][static_cast<std::size_t>(j)];
      out.position_m = std::max(out.position_m, glm::distance(glm::dvec3(world[k].position_world_m),
                                                              glm::dvec3(e.position_world_m)));
      out.rotation_rad =
          std::max(out.rotation_rad, rotation_angle_rad(world[k].rotation_world, e.rotation_world));
    }
  }
  return out;
}

std::vector<std::vector<JointSample>> world_of(const MotionRecording& r) {
  std::vector<std::vector<JointSample>> out;
  for (int f = 0; f < r.frame_count(); ++f)
    out.emplace_back(r.world_frame(f).begin(), r.world_frame(f).end());
  return out;
}

}  // namespace

void TestMotionBvhExport::real_capture_reads_back_as_recorded() {
  const std::string path = std::string(EGOREACH_MOCAP_DIR) + "/source_animation-boca.bvh";
  if (!std::filesystem::exists(path))
    QSKIP(qPrintable(QString::fromStdString("no motion capture at " + path +
                                            " (EGOREACH_MOCAP_DIR): BVH export of it skipped")));
  auto bvh = read_bvh_file(path);
  QVERIFY(bvh.ok());
  const WorldMotion m = resampled_world_motion(bvh.value(), 90.0, 7.0);
  const MotionRecording r = decoded(encode(m.skeleton, m.frames));
  const BvhMotion exported = motion_to_bvh(r);
  QVERIFY(check_bvh_motion(exported).ok());
  const std::string text = format_bvh(exported);
  const ReadBack back = read_back(text, r.skeleton, world_of(r));
  qInfo("boca at 90 Hz through BVH: %.2g mm, %.2g deg from the decoded recording",
        back.position_m * 1e3, back.rotation_rad / kDeg);
  QVERIFY(back.position_m < 0.01e-3);
  QVERIFY(back.rotation_rad < 0.001 * kDeg);
  // And so within the format's tolerances of the capture itself.
  std::vector<std::vector<JointSample>> captured;
  for (const MotionFrame& f : m.frames)
    captured.push_back(f.joints);
  const ReadBack vs_capture = read_back(text, m.skeleton, captured);
  QVERIFY(vs_capture.position_m <= kMotionPositionTolerance_m);
  QVERIFY(vs_capture.rotation_rad <= kMotionRotationTolerance_rad);

  const BvhMotion& b = back.motion;
  QCOMPARE(b.frame_count, static_cast<int>(m.frames.size()));
  QVERIFY(std::abs(b.frame_time_s - 1 / 90.0) < 1e-9);
  QCOMPARE(b.file_unit_to_m, 0.01);  // centimetres
  QCOMPARE(b.skeleton.joint_count(), 30);
  // The recorded skeleton: names, parents and rest offsets (in centimetres in the file).
  for (int j = 0; j < 30; ++j) {
    const JointIndex k = b.skeleton.find(m.skeleton.name(j));
    QVERIFY(k != kNoJoint);
    const JointIndex parent = m.skeleton.parent(j);
    QCOMPARE(b.skeleton.parent(k),
             parent == kNoJoint ? kNoJoint : b.skeleton.find(m.skeleton.name(parent)));
    QVERIFY(glm::distance(b.skeleton.rest_offset_m(k), m.skeleton.rest_offset_m(j)) < 1e-6f);
  }
  QVERIFY(text.find("OFFSET 0 10.9693") != std::string::npos);  // Spine1 as the capture has it
  QVERIFY(text.find("CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation") !=
          std::string::npos);
}

void TestMotionBvhExport::translated_joints_get_position_channels() {
  // The root turns 3 rad/s, past 360 degrees.
  const WorldMotion m = sliding_joint_motion(200, 3.0f);
  const Skeleton& sk = m.skeleton;
  const std::vector<MotionFrame>& frames = m.frames;
  const MotionRecording r = decoded(encode(sk, frames));
  const BvhMotion exported = motion_to_bvh(r);
  QCOMPARE(exported.channels[0].size(), std::size_t{6});
  QCOMPARE(exported.channels[1].size(), std::size_t{6});
  QCOMPARE(exported.channels[2].size(), std::size_t{3});
  const ReadBack back = read_back(format_bvh(exported), sk, world_of(r));
  QVERIFY(back.position_m < 0.01e-3);
  QVERIFY(back.rotation_rad < 0.001 * kDeg);
  // The root's yaw turns continuously: no 360-degree jump between frames.
  for (int f = 1; f < exported.frame_count; ++f) {
    const double a = exported.frame_values(f - 1)[5], b = exported.frame_values(f)[5];
    QVERIFY2(std::abs(b - a) < 5.0, qPrintable(QString::number(f)));
  }
}

void TestMotionBvhExport::empty_recording_and_dropped_frames() {
  Skeleton sk;
  sk.add_joint("Hips", kNoJoint, {0, 1, 0});
  sk.add_joint("Head", 0, {0, 0.6f, 0});
  const MotionRecording empty = decoded(MotionEncoder(sk).take());
  const BvhMotion e = motion_to_bvh(empty);
  QCOMPARE(e.frame_count, 0);
  QVERIFY(std::abs(e.frame_time_s - 1 / 90.0) < 1e-12);
  auto parsed = parse_bvh(format_bvh(e), "empty.bvh");
  QVERIFY2(parsed.ok(), parsed.ok() ? "" : parsed.error().c_str());
  QCOMPARE(parsed.value().frame_count, 0);

  // 90 Hz with two frames dropped here and there: the frame time stays 1/90 s.
  MotionEncoder encoder(sk);
  const Pose rest = make_rest_pose(sk);
  int k = 0;
  for (int f = 0; f < 100; ++f) {
    if (f % 10 == 3 || f % 10 == 4)
      continue;
    encoder.add(f / 90.0, world_samples(sk, rest));
    ++k;
  }
  const BvhMotion gaps = motion_to_bvh(decoded(encoder.take()));
  QCOMPARE(gaps.frame_count, k);
  QVERIFY(std::abs(gaps.frame_time_s - 1 / 90.0) < 1e-6);
}

void TestMotionBvhExport::inferred_skeleton_exports() {
  Skeleton sk;
  sk.add_joint("Hips", kNoJoint, {0, 1, 0});
  sk.add_joint("Chest", 0, {0, 0.4f, 0});
  sk.add_joint("Hand", 1, {0.5f, 0.1f, 0});
  std::vector<MotionFrame> frames;
  MotionEncoder encoder(3);
  for (int f = 0; f < 120; ++f) {
    Pose pose = make_rest_pose(sk);
    pose.local_rotations[1] = glm::angleAxis(0.01f * static_cast<float>(f), glm::vec3(0, 0, 1));
    frames.push_back({f / 90.0, world_samples(sk, pose)});
    encoder.add(frames.back().time_s, frames.back().joints);
  }
  const MotionRecording r = decoded(encoder.take());
  QVERIFY(r.skeleton_inferred);
  const std::string text = format_bvh(motion_to_bvh(r));
  QVERIFY(text.find("ROOT joint0") != std::string::npos);
  std::vector<std::vector<JointSample>> captured;
  for (const MotionFrame& f : frames)
    captured.push_back(f.joints);
  const ReadBack back = read_back(text, r.skeleton, captured);
  QVERIFY(back.position_m <= kMotionPositionTolerance_m);
  QVERIFY(back.rotation_rad <= kMotionRotationTolerance_rad);
}

QTEST_APPLESS_MAIN(TestMotionBvhExport)
#include "test_motion_bvh_export.moc"
