// The compact motion format: exact layout (sizes worked out from the documented format),
// round trip within the quantisation bound, and clear errors for damaged recordings.
#include <QtTest>

#include <cstring>
#include <random>

#include <glm/gtc/quaternion.hpp>

#include "egoreach/db/motion_format.h"

using namespace egoreach;
using namespace egoreach::db;

class TestMotionFormat : public QObject {
  Q_OBJECT
 private slots:
  void layout_matches_the_documented_sizes();
  void round_trip_within_quantisation();
  void negated_quaternion_is_the_same_rotation();
  void damaged_recordings_are_refused_with_the_offset();
};

namespace {
std::vector<JointSample> random_joints(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<float> pos(-2.0f, 2.0f), comp(-1.0f, 1.0f);
  std::vector<JointSample> joints(n);
  for (JointSample& j : joints) {
    j.position_world_m = {pos(rng), pos(rng), pos(rng)};
    j.rotation_world = glm::normalize(glm::quat(comp(rng), comp(rng), comp(rng), comp(rng)));
  }
  return joints;
}
}  // namespace

void TestMotionFormat::layout_matches_the_documented_sizes() {
  // 12-byte header + per frame 8 (time) + 20 per joint (3 x f32 + 4 x i16).
  QCOMPARE(motion_frame_bytes(20), std::size_t{8 + 20 * 20});
  MotionEncoder enc(3);
  std::mt19937 rng(1);
  for (int f = 0; f < 5; ++f)
    enc.add(f / 90.0, random_joints(rng, 3));
  QCOMPARE(enc.frame_count(), 5u);
  const std::string bytes = enc.take();
  QCOMPARE(bytes.size(), std::size_t{12 + 5 * (8 + 3 * 20)});
  QCOMPARE(bytes.substr(0, 4), std::string("EGMO"));
  QCOMPARE(static_cast<int>(bytes[4]), 1);  // version, little-endian
  QCOMPARE(static_cast<int>(bytes[6]), 3);  // joint count
  QCOMPARE(static_cast<int>(bytes[8]), 5);  // frame count
  double t1 = 0;
  std::memcpy(&t1, bytes.data() + 12 + 68, sizeof t1);  // second frame's time
  QCOMPARE(t1, 1 / 90.0);
  QCOMPARE(enc.frame_count(), 0u);  // take() empties the encoder
  QCOMPARE(enc.take().size(), std::size_t{12});
}

void TestMotionFormat::round_trip_within_quantisation() {
  std::mt19937 rng(7);
  MotionEncoder enc(20);
  std::vector<std::vector<JointSample>> frames;
  for (int f = 0; f < 200; ++f) {
    frames.push_back(random_joints(rng, 20));
    enc.add(0.5 + f / 90.0, frames.back());
  }
  auto decoded = decode_motion(enc.take());
  QVERIFY(decoded.ok());
  QCOMPARE(decoded.value().size(), frames.size());
  float worst_deg = 0.0f;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    QCOMPARE(decoded.value()[f].time_s, 0.5 + static_cast<double>(f) / 90.0);  // f64: exact
    for (std::size_t j = 0; j < 20; ++j) {
      const JointSample& in = frames[f][j];
      const JointSample& out = decoded.value()[f].joints[j];
      QCOMPARE(out.position_world_m, in.position_world_m);  // f32: exact
      // Angle between the rotations from the chord between the (sign-aligned) unit
      // quaternions, in double: 4 asin(|q1 - q2| / 2). acos of a dot product near 1
      // would only resolve about 0.04 degree in float.
      const glm::dquat a(in.rotation_world);
      glm::dquat b(out.rotation_world);
      if (glm::dot(a, b) < 0.0)
        b = -b;
      const double chord = glm::length(glm::dvec4(a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w));
      worst_deg =
          std::max(worst_deg, static_cast<float>(glm::degrees(4.0 * std::asin(chord / 2.0))));
    }
  }
  // Each component is off by at most 1/65534, so the chord by at most 2/65534 and the
  // angle by 4 asin(1/65534) = 0.0035 degree.
  QVERIFY2(worst_deg < 0.0035f, qPrintable(QString::number(worst_deg)));
  QVERIFY(worst_deg > 0.0f);  // quantisation is real: the check above is not vacuous
}

void TestMotionFormat::negated_quaternion_is_the_same_rotation() {
  MotionEncoder enc(1);
  const glm::quat q = glm::angleAxis(2.5f, glm::normalize(glm::vec3(1, -2, 0.5f)));
  const JointSample neg{{0, 0, 0}, -q};
  enc.add(0.0, std::span<const JointSample>(&neg, 1));
  auto decoded = decode_motion(enc.take());
  QVERIFY(decoded.ok());
  const glm::quat out = decoded.value()[0].joints[0].rotation_world;
  QVERIFY(out.w >= 0.0f);
  QVERIFY(std::abs(glm::dot(out, q)) > 1.0f - 1e-6f);
}

void TestMotionFormat::damaged_recordings_are_refused_with_the_offset() {
  MotionEncoder enc(2);
  std::mt19937 rng(3);
  enc.add(0.0, random_joints(rng, 2));
  enc.add(0.1, random_joints(rng, 2));
  const std::string good = enc.take();
  QVERIFY(decode_motion(good).ok());

  auto short_header = decode_motion(good.substr(0, 7));
  QVERIFY(!short_header.ok() && short_header.error().find("header") != std::string::npos);
  std::string bad_magic = good;
  bad_magic[0] = 'X';
  auto m = decode_motion(bad_magic);
  QVERIFY(!m.ok() && m.error().find("byte 0") != std::string::npos);
  std::string bad_version = good;
  bad_version[4] = 9;
  auto v = decode_motion(bad_version);
  QVERIFY(!v.ok() && v.error().find("byte 4") != std::string::npos);
  auto cut = decode_motion(good.substr(0, good.size() - 1));
  QVERIFY(!cut.ok());
  QVERIFY2(cut.error().find("truncated") != std::string::npos, cut.error().c_str());
  std::string zero_joints = good;
  zero_joints[6] = 0;
  QVERIFY(!decode_motion(zero_joints).ok());
}

QTEST_APPLESS_MAIN(TestMotionFormat)
#include "test_motion_format.moc"
