// The motion recording format: its documented layout, round trips within the tolerances
// (world positions and rotations of every joint after forward kinematics, measured here
// independently of the codec) over the whole range of rotations and on the real capture
// of ../shared/mocap at 120 Hz and resampled to 90 Hz, its size per second, damaged
// blobs (every byte changed in turn, truncated, extended, or rewritten with a valid
// checksum) refused without a crash, empty and one-frame recordings, joints with
// translation channels, and format 1 still read.
#include <QtTest>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <random>

#include <zlib.h>
#include <zstd.h>
#include <glm/gtc/quaternion.hpp>

#include "egoreach/core/motion/bvh.h"
#include "egoreach/db/motion_format.h"
#include "legacy_motion.h"
#include "motion_test_support.h"

using namespace egoreach;
using namespace egoreach::db;
using namespace egoreach::db::testing;

class TestMotionFormat : public QObject {
  Q_OBJECT
 private slots:
  void header_payload_and_checksum_are_as_documented();
  void round_trip_keeps_every_joint_within_tolerance();
  void every_rotation_round_trips();
  void positions_round_trip_over_the_whole_range();
  void joints_with_translation_channels();
  void empty_and_one_frame_recordings();
  void chunk_boundaries();
  void unusable_inputs_are_replaced_and_counted();
  void recording_without_a_skeleton_infers_one();
  void every_changed_byte_is_refused();
  void truncated_and_extended_blobs_are_refused();
  void damage_behind_a_valid_checksum_is_bounded();
  void legacy_format_is_still_read();
  void real_capture_at_90_and_120_hz();
};

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string encode(const Skeleton& skeleton, const std::vector<MotionFrame>& frames) {
  MotionEncoder encoder(skeleton);
  for (const MotionFrame& f : frames)
    encoder.add(f.time_s, f.joints);
  return encoder.take();
}

std::vector<MotionFrame> decoded_frames(const std::string& blob) {
  auto decoded = decode_motion(blob);
  if (!decoded.ok())
    qFatal("decode failed: %s", decoded.error().c_str());
  return std::move(decoded).value();
}

// The world samples of `skeleton` posed by local rotations and translations.
std::vector<JointSample> pose_world(const Skeleton& skeleton, const std::vector<glm::quat>& rot,
                                    const std::vector<glm::vec3>& trans) {
  Pose pose;
  pose.local_rotations = rot;
  pose.local_translations_m = trans;
  return world_samples(skeleton, pose);
}

// A branching skeleton of 24 joints with bones up to 0.45 m, and smooth random motion of
// every joint (several radians of travel, angular speeds up to about 6 rad/s).
struct Synthetic {
  Skeleton skeleton;
  std::vector<MotionFrame> frames;
};

Synthetic synthetic(int frame_count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Synthetic s;
  s.skeleton.add_joint("Root", kNoJoint, {0.1f, 0.9f, -0.2f});
  for (int j = 1; j < 24; ++j) {
    const int parent = j < 8 ? j - 1 : static_cast<int>(rng() % static_cast<unsigned>(j));
    const glm::vec3 dir = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
    s.skeleton.add_joint("J" + std::to_string(j), parent, dir * (0.05f + 0.4f * std::abs(u(rng))));
  }
  std::vector<glm::vec3> axes, freq;
  for (int j = 0; j < 24; ++j) {
    axes.push_back(glm::normalize(glm::vec3(u(rng), u(rng), u(rng))));
    freq.push_back(glm::vec3(0.3f + std::abs(u(rng)), 0.2f + std::abs(u(rng)), 1.3f * u(rng)));
  }
  std::vector<glm::quat> rot(24);
  std::vector<glm::vec3> trans(24);
  for (int f = 0; f < frame_count; ++f) {
    const float t = static_cast<float>(f) / 90.0f;
    for (int j = 0; j < 24; ++j) {
      const glm::vec3 k = freq[static_cast<std::size_t>(j)];
      const glm::vec3 axis =
          glm::normalize(axes[static_cast<std::size_t>(j)] +
                         0.5f * glm::vec3(std::sin(k.x * t), std::cos(k.y * t), 0));
      rot[static_cast<std::size_t>(j)] =
          glm::angleAxis(1.5f * std::sin(k.x * 3.0f * t) + k.z, axis);
      trans[static_cast<std::size_t>(j)] = s.skeleton.rest_offset_m(j);
    }
    trans[0] +=
        glm::vec3(0.3f * std::sin(t), 0.05f * std::sin(3.0f * t), 0.2f * std::cos(0.7f * t));
    s.frames.push_back({100.0 + f / 90.0, pose_world(s.skeleton, rot, trans)});
  }
  return s;
}

// The payload of a format 2 blob, decompressed here (not by the code under test).
std::string payload_of(const std::string& blob) {
  std::uint32_t payload_bytes = 0, compressed = 0;
  std::memcpy(&payload_bytes, blob.data() + 12, 4);
  std::memcpy(&compressed, blob.data() + 16, 4);
  std::string payload(payload_bytes, '\0');
  const std::size_t n =
      ZSTD_decompress(payload.data(), payload.size(), blob.data() + 20, compressed);
  if (ZSTD_isError(n) || n != payload_bytes)
    qFatal("payload does not decompress");
  return payload;
}

std::uint32_t crc_of(const char* data, std::size_t n) {
  return static_cast<std::uint32_t>(crc32_z(0L, reinterpret_cast<const Bytef*>(data), n));
}

// A format 2 blob around `payload` with a correct header and checksum.
std::string blob_with_payload(const std::string& original, const std::string& payload) {
  std::string compressed(ZSTD_compressBound(payload.size()), '\0');
  compressed.resize(
      ZSTD_compress(compressed.data(), compressed.size(), payload.data(), payload.size(), 3));
  std::string out = original.substr(0, 12);
  const auto p = static_cast<std::uint32_t>(payload.size());
  const auto c = static_cast<std::uint32_t>(compressed.size());
  out.append(reinterpret_cast<const char*>(&p), 4);
  out.append(reinterpret_cast<const char*>(&c), 4);
  out += compressed;
  const std::uint32_t crc = crc_of(out.data(), out.size());
  out.append(reinterpret_cast<const char*>(&crc), 4);
  return out;
}

std::string small_blob() {
  Skeleton sk;
  sk.add_joint("A", kNoJoint, {0, 1, 0});
  sk.add_joint("B", 0, {0, 0.3f, 0});
  sk.add_joint("C", 1, {0.2f, 0, 0});
  std::vector<MotionFrame> frames;
  for (int i = 0; i < 5; ++i) {
    const auto f = static_cast<float>(i);
    const glm::quat q = glm::angleAxis(0.1f * f, glm::vec3(0, 0, 1));
    frames.push_back(
        {i / 90.0,
         pose_world(sk, {q, q, q}, {{0.01f * f, 1, 0}, {0, 0.3f, 0}, {0.2f, 0.001f * f * f, 0}})});
  }
  return encode(sk, frames);
}

std::string mocap_file(const char* name) {
  return std::string(EGOREACH_MOCAP_DIR) + "/" + name;
}

}  // namespace

void TestMotionFormat::header_payload_and_checksum_are_as_documented() {
  const std::string blob = small_blob();
  QCOMPARE(blob.substr(0, 4), std::string("EGMO"));
  std::uint16_t version = 0, joints = 0;
  std::uint32_t frames = 0, payload_bytes = 0, compressed = 0, crc = 0;
  std::memcpy(&version, blob.data() + 4, 2);
  std::memcpy(&joints, blob.data() + 6, 2);
  std::memcpy(&frames, blob.data() + 8, 4);
  std::memcpy(&payload_bytes, blob.data() + 12, 4);
  std::memcpy(&compressed, blob.data() + 16, 4);
  std::memcpy(&crc, blob.data() + blob.size() - 4, 4);
  QCOMPARE(version, std::uint16_t{2});
  QCOMPARE(motion_format_version(blob), std::optional<std::uint16_t>(2));
  QCOMPARE(joints, std::uint16_t{3});
  QCOMPARE(frames, 5u);
  QCOMPARE(blob.size(), std::size_t{20} + compressed + 4);
  QCOMPARE(crc, crc_of(blob.data(), blob.size() - 4));  // CRC-32 of everything before it

  // The payload: settings, then the skeleton, then frame 0's time.
  const std::string payload = payload_of(blob);
  QCOMPARE(payload.size(), std::size_t{payload_bytes});
  QCOMPARE(static_cast<int>(payload[0]), 0);   // flags: skeleton given
  QCOMPARE(static_cast<int>(payload[1]), 13);  // translation step 2^-13 m
  std::uint16_t chunk = 0, parent = 0;
  std::memcpy(&chunk, payload.data() + 2, 2);
  QCOMPARE(chunk, std::uint16_t{64});
  std::memcpy(&parent, payload.data() + 4, 2);
  QCOMPARE(parent, std::uint16_t{0xffff});  // the root
  float rest[3];
  std::memcpy(rest, payload.data() + 6, 12);
  QCOMPARE(rest[1], 1.0f);
  QCOMPARE(static_cast<int>(payload[18]), 13);  // the root's lever is B's 0.3 m bone
  QCOMPARE(static_cast<int>(payload[19]), 1);   // name length
  QCOMPARE(payload[20], 'A');
  std::memcpy(&parent, payload.data() + 21, 2);
  QCOMPARE(parent, std::uint16_t{0});                // B hangs from A
  QCOMPARE(static_cast<int>(payload[21 + 14]), 12);  // B's lever: C's 0.2 m bone
  QCOMPARE(static_cast<int>(payload[21 + 2 + 12 + 1 + 1 + 1 + 14]), 11);  // C: a leaf
}

void TestMotionFormat::round_trip_keeps_every_joint_within_tolerance() {
  const Synthetic s = synthetic(900, 11);
  const std::string blob = encode(s.skeleton, s.frames);
  auto recording = decode_motion_recording(blob);
  QVERIFY2(recording.ok(), recording.ok() ? "" : recording.error().c_str());
  const MotionRecording& r = recording.value();
  QCOMPARE(r.frame_count(), 900);
  QVERIFY(!r.skeleton_inferred);
  for (int j = 0; j < s.skeleton.joint_count(); ++j) {
    QCOMPARE(r.skeleton.name(j), s.skeleton.name(j));
    QCOMPARE(r.skeleton.parent(j), s.skeleton.parent(j));
    QCOMPARE(r.skeleton.rest_offset_m(j), s.skeleton.rest_offset_m(j));
  }
  const MotionErrors e = compare_motion(s.frames, decoded_frames(blob));
  qInfo("synthetic 24 joints: %zu bytes, max errors %.4f mm %.5f deg %.2g s", blob.size(),
        e.position_m * 1e3, e.rotation_rad / kDeg, e.time_s);
  // The documented bounds: rest offsets kept within 0.4 mm, otherwise sqrt(3)/2 x 2^-13 m;
  // rotations within sqrt(3)/2 x 2^-11 rad = 0.0242 degree; times within 0.5 us.
  QVERIFY(e.position_m <= 0.4e-3 + 1e-6);
  QVERIFY(e.rotation_rad <= std::sqrt(3.0) / 2.0 * std::ldexp(1.0, -11) + 1e-6);
  QVERIFY(e.time_s <= 0.5e-6 + 1e-9);
  QVERIFY(e.rotation_rad > 1e-5 && e.position_m > 1e-6);  // quantisation is real
  // The local pose composes to the world samples (forward kinematics of the skeleton).
  Pose pose = make_rest_pose(r.skeleton);
  for (int f = 0; f < r.frame_count(); f += 97) {
    for (int j = 0; j < r.joint_count(); ++j) {
      pose.local_rotations[j] = r.local_frame(f)[j].rotation;
      pose.local_translations_m[j] = r.local_frame(f)[j].translation_m;
    }
    const std::vector<JointSample> world = world_samples(r.skeleton, pose);
    for (int j = 0; j < r.joint_count(); ++j) {
      QVERIFY(glm::distance(world[j].position_world_m, r.world_frame(f)[j].position_world_m) <
              1e-5f);
      QVERIFY(rotation_angle_rad(world[j].rotation_world, r.world_frame(f)[j].rotation_world) <
              1e-5);
    }
  }
  // The library's own error measure agrees with this one.
  auto measured = motion_error(s.frames, r);
  QVERIFY(measured.ok() && measured.value().within_tolerance());
  QVERIFY(std::abs(measured.value().position_m - e.position_m) < 1e-6);
  QVERIFY(std::abs(measured.value().rotation_rad - e.rotation_rad) < 1e-6);
}

void TestMotionFormat::every_rotation_round_trips() {
  // One joint turned to every rotation of a grid over the whole of SO(3): angles 0 to pi
  // (both included, and just either side of pi, where the vector's direction flips) about
  // axes spread over the sphere; consecutive frames jump anywhere.
  Skeleton sk;
  sk.add_joint("R", kNoJoint, {0, 0, 0});
  sk.add_joint("C", 0, {0, 0.5f, 0});
  std::vector<MotionFrame> frames;
  const double pi = std::numbers::pi;
  std::vector<double> angles;
  for (int i = 0; i <= 64; ++i)
    angles.push_back(pi * i / 64);
  for (double d : {1e-7, 1e-5, 1e-3})
    angles.insert(angles.end(), {pi - d, d});
  double t = 0.0;
  for (double a : angles) {
    for (int k = 0; k < 200; ++k) {
      // A Fibonacci sphere of axes.
      const double z = 1.0 - 2.0 * (k + 0.5) / 200.0;
      const double phi = k * pi * (3.0 - std::sqrt(5.0));
      const glm::dvec3 axis(std::sqrt(1 - z * z) * std::cos(phi),
                            std::sqrt(1 - z * z) * std::sin(phi), z);
      const glm::quat q(glm::angleAxis(a, axis));
      frames.push_back({t, pose_world(sk, {q, glm::inverse(q)}, {{0, 0, 0}, {0, 0.5f, 0}})});
      t += 1 / 90.0;
    }
  }
  // And slow turns through pi, where the vector of each frame is taken near the last one.
  for (int f = 0; f < 400; ++f) {
    const glm::quat q(glm::angleAxis(pi - 0.2 + 0.001 * f, glm::normalize(glm::dvec3(1, 2, 3))));
    frames.push_back({t, pose_world(sk, {q, q}, {{0, 0, 0}, {0, 0.5f, 0}})});
    t += 1 / 90.0;
  }
  const std::string blob = encode(sk, frames);
  const MotionErrors e = compare_motion(frames, decoded_frames(blob));
  qInfo("rotation grid of %zu frames: max errors %.4f mm %.5f deg", frames.size(),
        e.position_m * 1e3, e.rotation_rad / kDeg);
  QVERIFY(e.rotation_rad <= std::sqrt(3.0) / 2.0 * std::ldexp(1.0, -11) + 1e-6);
  QVERIFY(e.position_m <= 0.4e-3 + 1e-6);
}

void TestMotionFormat::positions_round_trip_over_the_whole_range() {
  // A root anywhere within the 1 km the format takes, jumping, and a child far away.
  Skeleton sk;
  sk.add_joint("R", kNoJoint, {0, 0, 0});
  sk.add_joint("C", 0, {0, 0.3f, 0});
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-570.0f, 570.0f);  // |p| < 1 km
  std::vector<MotionFrame> frames;
  for (int f = 0; f < 300; ++f) {
    const glm::vec3 root(u(rng), u(rng), u(rng));
    const glm::vec3 child =
        f % 2 == 0 ? glm::vec3(0, 0.3f, 0) : glm::vec3(u(rng), u(rng), u(rng)) * 0.01f;
    frames.push_back(
        {f / 90.0, pose_world(sk, {glm::quat(1, 0, 0, 0), glm::quat(1, 0, 0, 0)}, {root, child})});
  }
  for (float x : {-999.0f, -1.0f, 0.0f, 1e-6f, 999.0f})
    frames.push_back({static_cast<double>(frames.size()) / 90.0,
                      pose_world(sk, {glm::quat(1, 0, 0, 0), glm::quat(1, 0, 0, 0)},
                                 {{x, 0, 0}, {0, 0.3f, 0}})});
  MotionEncoder encoder(sk);
  for (const MotionFrame& f : frames)
    encoder.add(f.time_s, f.joints);
  QCOMPARE(encoder.replaced_samples(), std::uint64_t{0});
  const MotionErrors e = compare_motion(frames, decoded_frames(encoder.take()));
  qInfo("positions up to 1 km: max error %.4f mm", e.position_m * 1e3);
  // float32 inputs near 1 km are themselves only good to 61 um.
  QVERIFY(e.position_m <= std::sqrt(3.0) / 2.0 * std::ldexp(1.0, -13) + 1e-4);
}

void TestMotionFormat::joints_with_translation_channels() {
  // A sliding joint (its local translation animated over 20 cm) between rigid ones, and a
  // joint whose translation channel holds its rest offset (as every joint of the boca
  // capture does): only the sliding one (and the moving root) need translations stored.
  const WorldMotion m = sliding_joint_motion(300, 1.0f);
  const std::string blob = encode(m.skeleton, m.frames);
  auto r = decode_motion_recording(blob);
  QVERIFY(r.ok());
  QCOMPARE(r.value().translated, (std::vector<bool>{true, true, false}));
  const MotionErrors e = compare_motion(m.frames, decoded_frames(blob));
  QVERIFY(e.position_m <= 0.4e-3 + 1e-6);
  QVERIFY(e.rotation_rad <= 0.025 * kDeg);
  // The slide is in the local translations the decoder gives.
  const float slide = r.value().local_frame(150)[1].translation_m.y;
  QVERIFY(std::abs(slide - (0.2f + 0.1f * std::sin(2 * 150 / 90.0f))) < 2e-4f);
}

void TestMotionFormat::empty_and_one_frame_recordings() {
  Skeleton sk;
  sk.add_joint("Hips", kNoJoint, {0, 1, 0});
  sk.add_joint("Head", 0, {0, 0.6f, 0});
  MotionEncoder encoder(sk);
  const std::string empty = encoder.take();
  auto r0 = decode_motion_recording(empty);
  QVERIFY2(r0.ok(), r0.ok() ? "" : r0.error().c_str());
  QCOMPARE(r0.value().frame_count(), 0);
  QCOMPARE(r0.value().skeleton.name(1), std::string("Head"));
  QVERIFY(decode_motion(empty).value().empty());

  const glm::quat q = glm::angleAxis(0.7f, glm::vec3(1, 0, 0));
  const std::vector<JointSample> pose = pose_world(sk, {q, q}, {{0.5f, 1, 0}, {0, 0.6f, 0}});
  encoder.add(12.25, pose);
  QCOMPARE(encoder.frame_count(), 1u);
  const std::string one = encoder.take();
  QCOMPARE(encoder.frame_count(), 0u);  // take() starts a new recording
  const std::vector<MotionFrame> original{{12.25, pose}};
  const std::vector<MotionFrame> decoded = decoded_frames(one);
  QCOMPARE(decoded.size(), std::size_t{1});
  QCOMPARE(decoded[0].time_s, 12.25);  // frame 0's time is stored exactly
  const MotionErrors e = compare_motion(original, decoded);
  QVERIFY(e.position_m <= 0.4e-3 && e.rotation_rad <= 0.025 * kDeg);

  // Inferred skeletons too.
  MotionEncoder unknown(3);
  auto r = decode_motion_recording(unknown.take());
  QVERIFY(r.ok());
  QVERIFY(r.value().skeleton_inferred);
  QCOMPARE(r.value().joint_count(), 3);
  QCOMPARE(r.value().frame_count(), 0);
}

void TestMotionFormat::chunk_boundaries() {
  const Synthetic s = synthetic(200, 3);
  for (int n : {1, 2, 63, 64, 65, 127, 128, 129, 200}) {
    const std::vector<MotionFrame> frames(s.frames.begin(), s.frames.begin() + n);
    const std::vector<MotionFrame> decoded = decoded_frames(encode(s.skeleton, frames));
    QCOMPARE(static_cast<int>(decoded.size()), n);
    const MotionErrors e = compare_motion(frames, decoded);
    QVERIFY2(e.position_m <= 0.4e-3 + 1e-6 && e.rotation_rad <= 0.025 * kDeg,
             qPrintable(QString::number(n)));
  }
}

void TestMotionFormat::unusable_inputs_are_replaced_and_counted() {
  Skeleton sk;
  sk.add_joint("Hips", kNoJoint, {0, 1, 0});
  sk.add_joint("Hand", 0, {0.5f, 0, 0});
  MotionEncoder encoder(sk);
  const glm::quat id(1, 0, 0, 0);
  const std::vector<JointSample> good = pose_world(sk, {id, id}, {{0, 1, 0}, {0.5f, 0, 0}});
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  encoder.add(0.0, good);
  std::vector<JointSample> bad = good;
  bad[1].position_world_m.x = nan;
  encoder.add(0.1, bad);
  bad = good;
  bad[0].rotation_world = glm::quat(0, 0, 0, 0);
  bad[1].position_world_m = {2000, 0, 0};
  encoder.add(0.2, bad);
  bad = good;
  bad[0].rotation_world.x = inf;
  encoder.add(std::numeric_limits<double>::quiet_NaN(), bad);
  QCOMPARE(encoder.replaced_samples(), std::uint64_t{5});
  const std::vector<MotionFrame> decoded = decoded_frames(encoder.take());
  QCOMPARE(decoded.size(), std::size_t{4});
  // Each replaced sample is the joint's previous one; the time the previous frame's.
  for (const MotionFrame& f : decoded) {
    QVERIFY(std::isfinite(f.time_s));
    QVERIFY(glm::distance(f.joints[1].position_world_m, good[1].position_world_m) < 0.5e-3f);
    QVERIFY(rotation_angle_rad(f.joints[0].rotation_world, id) < 0.025 * kDeg);
  }
  QVERIFY(std::abs(decoded[3].time_s - 0.2) < 1e-6);
}

void TestMotionFormat::recording_without_a_skeleton_infers_one() {
  const Synthetic s = synthetic(300, 8);
  MotionEncoder encoder(static_cast<std::uint16_t>(s.skeleton.joint_count()));
  for (const MotionFrame& f : s.frames)
    encoder.add(f.time_s, f.joints);
  const std::string blob = encoder.take();
  auto r = decode_motion_recording(blob);
  QVERIFY(r.ok());
  QVERIFY(r.value().skeleton_inferred);
  QCOMPARE(r.value().skeleton.name(5), std::string("joint5"));
  // A rigid skeleton: every joint finds a parent that holds it at a constant offset, so no
  // translation needs storing but the root's.
  for (int j = 1; j < s.skeleton.joint_count(); ++j)
    QVERIFY2(!r.value().translated[static_cast<std::size_t>(j)], qPrintable(QString::number(j)));
  const MotionErrors e = compare_motion(s.frames, decoded_frames(blob));
  QVERIFY(e.position_m <= 0.4e-3 + 1e-6 && e.rotation_rad <= 0.025 * kDeg);
  QVERIFY(blob.size() < encode(s.skeleton, s.frames).size() * 11 / 10);
}

void TestMotionFormat::every_changed_byte_is_refused() {
  // Every byte of a blob set to each of its 255 other values in turn.
  const std::string good = small_blob();
  QVERIFY(decode_motion(good).ok());
  int refused = 0;
  for (std::size_t i = 0; i < good.size(); ++i) {
    for (int x = 1; x < 256; ++x) {
      std::string bad = good;
      bad[i] =
          static_cast<char>(static_cast<unsigned char>(bad[i]) ^ static_cast<unsigned char>(x));
      auto r = decode_motion_recording(bad);
      if (r.ok())
        QFAIL(qPrintable(QStringLiteral("byte %1 ^ %2 accepted").arg(i).arg(x)));
      ++refused;
    }
  }
  qInfo("%d changed blobs of %zu bytes refused", refused, good.size());
  QCOMPARE(refused, static_cast<int>(good.size()) * 255);
  // The message says what: the checksum for a payload byte, the size for a size byte.
  std::string bad = good;
  bad[30] ^= 0x20;
  QVERIFY(decode_motion(bad).error().find("checksum") != std::string::npos);
  bad = good;
  bad[17] ^= 0x01;
  QVERIFY(decode_motion(bad).error().find("byte 16") != std::string::npos);
}

void TestMotionFormat::truncated_and_extended_blobs_are_refused() {
  const std::string good = small_blob();
  for (std::size_t n = 0; n < good.size(); ++n) {
    auto r = decode_motion_recording(good.substr(0, n));
    QVERIFY2(!r.ok(), qPrintable(QString::number(n)));
  }
  QVERIFY(decode_motion(good.substr(0, good.size() - 1)).error().find("truncated") !=
          std::string::npos);
  std::mt19937 rng(2);
  for (int extra = 1; extra <= 64; ++extra) {
    std::string longer = good;
    for (int k = 0; k < extra; ++k)
      longer.push_back(static_cast<char>(rng()));
    auto r = decode_motion_recording(longer);
    QVERIFY(!r.ok());
    QVERIFY(r.error().find("extended") != std::string::npos);
  }
}

void TestMotionFormat::damage_behind_a_valid_checksum_is_bounded() {
  // Rewritten payloads with a correct checksum (as a bug or deliberate edit would give):
  // the bounds checks alone must refuse them, or decode finite values, never crash.
  const std::string good = small_blob();
  const std::string payload = payload_of(good);
  QVERIFY(decode_motion(blob_with_payload(good, payload)).ok());
  const auto refused = [&](std::string p, const char* what) {
    auto r = decode_motion_recording(blob_with_payload(good, p));
    if (r.ok())
      qWarning("accepted: %s", what);
    return !r.ok();
  };
  std::string p = payload;
  p[4] = 1;  // the root's parent
  QVERIFY(refused(p, "root with a parent"));
  p = payload;
  p[21] = 1;  // B (joint 1) as its own parent
  p[22] = 0;
  QVERIFY(refused(p, "joint as its own parent"));
  p = payload;
  p[19] = 0;  // empty name
  QVERIFY(refused(p, "empty name"));
  p = payload;
  p[20] = ' ';
  QVERIFY(refused(p, "name with a blank"));
  p = payload;
  p[1] = 60;  // translation step exponent
  QVERIFY(refused(p, "translation exponent"));
  p = payload;
  p[18] = 40;  // rotation step exponent
  QVERIFY(refused(p, "rotation exponent"));
  p = payload;
  p[2] = p[3] = 0;  // chunks of 0 frames
  QVERIFY(refused(p, "zero chunk"));
  p = payload;
  std::memcpy(p.data() + 6, "\0\0\xc0\x7f", 4);  // NaN rest offset
  QVERIFY(refused(p, "NaN offset"));
  QVERIFY(refused(payload + std::string(1, '\0'), "trailing byte"));
  QVERIFY(refused(payload.substr(0, payload.size() - 1), "short payload"));
  QVERIFY(refused(payload + std::string(11, '\xff'), "overlong varint"));
  // Frame and joint counts in the header that the payload cannot hold.
  for (int field : {6, 8}) {
    std::string b = blob_with_payload(good, payload);
    b[static_cast<std::size_t>(field) + 1] = 0x7f;
    const std::uint32_t crc = crc_of(b.data(), b.size() - 4);
    std::memcpy(b.data() + b.size() - 4, &crc, 4);
    QVERIFY(!decode_motion_recording(b).ok());
  }
  // Random rewrites of payload bytes.
  std::mt19937 rng(9);
  int accepted = 0;
  for (int k = 0; k < 3000; ++k) {
    std::string q = payload;
    const int changes = 1 + static_cast<int>(rng() % 4);
    for (int c = 0; c < changes; ++c)
      q[rng() % q.size()] = static_cast<char>(rng());
    auto r = decode_motion_recording(blob_with_payload(good, q));
    if (!r.ok())
      continue;
    ++accepted;
    for (const JointSample& s : r.value().world) {
      QVERIFY(std::isfinite(s.position_world_m.x) && std::isfinite(s.rotation_world.w));
      QVERIFY(std::abs(glm::length(s.rotation_world) - 1.0f) < 1e-4f);
    }
  }
  qInfo("%d of 3000 random payload rewrites decode (to finite poses)", accepted);
}

void TestMotionFormat::legacy_format_is_still_read() {
  const Synthetic s = synthetic(150, 4);
  const std::string v1 =
      encode_legacy_motion(s.frames, static_cast<std::uint16_t>(s.skeleton.joint_count()));
  QCOMPARE(v1.size(), std::size_t{12} + 150 * (8 + 24 * 20));
  QCOMPARE(motion_format_version(v1), std::optional<std::uint16_t>(1));
  // decode_motion gives format 1's own values.
  const std::vector<MotionFrame> legacy = decoded_frames(v1);
  for (std::size_t f = 0; f < legacy.size(); ++f) {
    QCOMPARE(legacy[f].time_s, s.frames[f].time_s);
    QCOMPARE(legacy[f].joints[7].position_world_m, s.frames[f].joints[7].position_world_m);
    QVERIFY(rotation_angle_rad(legacy[f].joints[7].rotation_world,
                               s.frames[f].joints[7].rotation_world) < 0.004 * kDeg);
  }
  // As a recording: a skeleton inferred, within the tolerances of format 1's values.
  auto r = decode_motion_recording(v1);
  QVERIFY(r.ok());
  QCOMPARE(r.value().format_version, std::uint16_t{1});
  QVERIFY(r.value().skeleton_inferred);
  auto e = motion_error(legacy, r.value());
  QVERIFY(e.ok() && e.value().within_tolerance());
  // Format 1's own checks.
  QVERIFY(decode_motion(v1.substr(0, v1.size() - 1)).error().find("truncated") !=
          std::string::npos);
  std::string zero = v1;
  zero[6] = zero[7] = 0;
  QVERIFY(!decode_motion(zero).ok());
  std::string unknown = v1;
  unknown[4] = 9;
  QVERIFY(decode_motion(unknown).error().find("version 9") != std::string::npos);
  QVERIFY(decode_motion("EGM").error().find("shorter") != std::string::npos);
  QVERIFY(decode_motion(std::string("XGMO") + v1.substr(4)).error().find("magic") !=
          std::string::npos);
}

void TestMotionFormat::real_capture_at_90_and_120_hz() {
  const std::string path = mocap_file("source_animation-boca.bvh");
  if (!std::filesystem::exists(path))
    QSKIP(qPrintable(
        QString::fromStdString("no motion capture at " + path +
                               " (EGOREACH_MOCAP_DIR): real-capture round trip skipped")));
  auto bvh = read_bvh_file(path);
  QVERIFY(bvh.ok());
  for (const int rate : {90, 120}) {
    const WorldMotion m = rate == 120 ? world_motion(bvh.value(), 50.0)
                                      : resampled_world_motion(bvh.value(), 90.0, 50.0);
    QCOMPARE(m.skeleton.joint_count(), 30);
    const std::string blob = encode(m.skeleton, m.frames);
    const double bytes_per_s = static_cast<double>(blob.size()) / m.duration_s();
    auto r = decode_motion_recording(blob);
    QVERIFY(r.ok());
    int translated = 0;
    for (bool t : r.value().translated)
      translated += t ? 1 : 0;
    const MotionErrors e = compare_motion(m.frames, decoded_frames(blob));
    // Format 1 would take 8 + 20 x 30 bytes a frame.
    qInfo(
        "boca at %d Hz: %zu frames, %zu bytes = %.0f bytes/s (format 1: %.0f), max errors "
        "%.4f mm %.5f deg, %d joints with stored translations",
        rate, m.frames.size(), blob.size(), bytes_per_s, (8.0 + 20 * 30) * rate, e.position_m * 1e3,
        e.rotation_rad / kDeg, translated);
    QVERIFY2(bytes_per_s <= 4000.0, qPrintable(QString::number(bytes_per_s)));
    QVERIFY(e.position_m <= kMotionPositionTolerance_m);
    QVERIFY(e.rotation_rad <= kMotionRotationTolerance_rad);
    QVERIFY(e.time_s <= kMotionTimeTolerance_s);
    for (int j = 0; j < 30; ++j) {
      QCOMPARE(r.value().skeleton.name(j), m.skeleton.name(j));
      QCOMPARE(r.value().skeleton.parent(j), m.skeleton.parent(j));
    }
  }
}

QTEST_APPLESS_MAIN(TestMotionFormat)
#include "test_motion_format.moc"
