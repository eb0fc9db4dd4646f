// BVH reading and writing: the two real mocap files, exact round trips, Euler angle
// conversion in every rotation order checked against rotation matrices composed
// independently with glm::rotate, branch selection, and every kind of malformed file.
#include <QtTest>

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "egoreach/core/motion/bvh.h"

using namespace egoreach;

class TestBvh : public QObject {
  Q_OBJECT
 private slots:
  void parses_real_source_file();
  void parses_real_target_file();
  void forced_unit_overrides_detection();
  void detects_metres_for_small_skeletons();
  void real_files_round_trip_exactly();
  void unchanged_pose_keeps_values_bit_identical();
  void first_frame_forward_kinematics_is_plausible();
  void euler_convention_matches_hand_derivation();
  void euler_matches_matrix_composition_in_all_orders();
  void set_pose_round_trips_random_rotations_in_all_orders();
  void set_pose_round_trips_near_gimbal_lock();
  void gimbal_lock_keeps_previous_first_angle();
  void branch_nearest_to_previous_values();
  void partial_rotation_channels_round_trip();
  void translation_channels_on_any_joint();
  void crlf_tabs_trailing_space_and_no_final_newline();
  void malformed_files_name_source_and_line_data();
  void malformed_files_name_source_and_line();
  void deep_nesting_fails_without_crashing();
  void write_file_replaces_atomically();
  void values_at_their_bounds_data();
  void values_at_their_bounds();
  void joint_and_frame_counts_are_bounded();
  void errors_quote_a_short_excerpt();
  void devices_and_folders_are_not_read();
  void non_finite_values_are_never_written();
};

namespace {

const std::string kMocapDir = EGOREACH_MOCAP_DIR;

bool mocap_present() {
  return std::filesystem::exists(kMocapDir + "/source_animation-boca.bvh") &&
         std::filesystem::exists(kMocapDir + "/target_skeleton.bvh");
}

#define REQUIRE_MOCAP()                                             \
  do {                                                              \
    if (!mocap_present())                                           \
      QSKIP("real mocap fixtures not found in EGOREACH_MOCAP_DIR"); \
  } while (false)

BvhMotion read_or_fail(const std::string& path) {
  Result<BvhMotion> motion = read_bvh_file(path);
  if (!motion.ok())
    qFatal("%s", motion.error().c_str());
  return std::move(motion).value();
}

constexpr std::array<BvhChannel, 3> kRotationChannel = {
    BvhChannel::kXrotation, BvhChannel::kYrotation, BvhChannel::kZrotation};

glm::dvec3 unit_axis(BvhChannel channel) {
  glm::dvec3 axis(0.0);
  axis[channel_axis(channel)] = 1.0;
  return axis;
}

// The rotation R_A(a) R_B(b) R_C(c), composed as matrices with glm::rotate: the
// reference, independent of the quaternion code under test.
glm::dmat3 reference_matrix(std::span<const BvhChannel> order, std::span<const double> degrees) {
  glm::dmat4 m(1.0);
  for (std::size_t n = 0; n < order.size(); ++n) {
    m = m * glm::rotate(glm::dmat4(1.0), glm::radians(degrees[n]), unit_axis(order[n]));
  }
  return glm::dmat3(m);
}

double max_abs_difference(const glm::dmat3& a, const glm::dmat3& b) {
  double worst = 0.0;
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r)
      worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
  }
  return worst;
}

// The six orders of three distinct axes.
std::vector<std::array<BvhChannel, 3>> all_orders() {
  std::vector<std::array<BvhChannel, 3>> orders;
  std::array<int, 3> p = {0, 1, 2};
  do {
    orders.push_back({kRotationChannel[p[0]], kRotationChannel[p[1]], kRotationChannel[p[2]]});
  } while (std::next_permutation(p.begin(), p.end()));
  return orders;
}

std::string order_text(std::span<const BvhChannel> order) {
  std::string text;
  for (const BvhChannel c : order)
    text += std::string(bvh_channel_name(c)) + " ";
  return text;
}

// A one-joint file with the given rotation channels and one frame of zeros.
BvhMotion single_joint(std::span<const BvhChannel> order, std::span<const double> first_frame) {
  std::string text = "HIERARCHY\nROOT j\n{\nOFFSET 0 0 0\nCHANNELS " +
                     std::to_string(order.size()) + " " + order_text(order) +
                     "\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.01\n";
  for (const double v : first_frame)
    text += std::to_string(v) + " ";
  text += "\n";
  Result<BvhMotion> motion = parse_bvh(text, "single");
  if (!motion.ok())
    qFatal("%s", motion.error().c_str());
  return std::move(motion).value();
}

glm::quat random_rotation(std::mt19937& rng) {
  std::normal_distribution<float> normal;
  return glm::normalize(glm::quat(normal(rng), normal(rng), normal(rng), normal(rng)));
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

void verify_same_motion(const BvhMotion& a, const BvhMotion& b) {
  QCOMPARE(a.skeleton.joint_count(), b.skeleton.joint_count());
  for (JointIndex j = 0; j < a.skeleton.joint_count(); ++j) {
    QCOMPARE(a.skeleton.name(j), b.skeleton.name(j));
    QCOMPARE(a.skeleton.parent(j), b.skeleton.parent(j));
    QVERIFY(a.skeleton.rest_offset_m(j) == b.skeleton.rest_offset_m(j));
    QCOMPARE(a.skeleton.end_site_m(j).has_value(), b.skeleton.end_site_m(j).has_value());
    if (a.skeleton.end_site_m(j))
      QVERIFY(*a.skeleton.end_site_m(j) == *b.skeleton.end_site_m(j));
    QVERIFY(a.channels[j] == b.channels[j]);
    QCOMPARE(a.first_channel[j], b.first_channel[j]);
    QVERIFY(a.rest_offsets_file_units[j] == b.rest_offsets_file_units[j]);
  }
  QCOMPARE(a.channels_per_frame, b.channels_per_frame);
  QCOMPARE(a.frame_count, b.frame_count);
  QVERIFY(same_bits(a.frame_time_s, b.frame_time_s));
  QVERIFY(same_bits(a.file_unit_to_m, b.file_unit_to_m));
  QCOMPARE(a.values.size(), b.values.size());
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    if (!same_bits(a.values[i], b.values[i])) {
      QFAIL(qPrintable(QString("value %1 differs: %2 vs %3")
                           .arg(i)
                           .arg(a.values[i], 0, 'g', 17)
                           .arg(b.values[i], 0, 'g', 17)));
    }
  }
}

// The base file of the malformed-input tests; line numbers are written on the right.
const char* const kValidFile =
    "HIERARCHY\n"                                                                 // 1
    "ROOT Hips\n"                                                                 // 2
    "{\n"                                                                         // 3
    "  OFFSET 0 1 0\n"                                                            // 4
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"  // 5
    "  JOINT Chest\n"                                                             // 6
    "  {\n"                                                                       // 7
    "    OFFSET 0 0.3 0\n"                                                        // 8
    "    CHANNELS 3 Zrotation Xrotation Yrotation\n"                              // 9
    "    End Site\n"                                                              // 10
    "    {\n"                                                                     // 11
    "      OFFSET 0 0.2 0\n"                                                      // 12
    "    }\n"                                                                     // 13
    "  }\n"                                                                       // 14
    "}\n"                                                                         // 15
    "MOTION\n"                                                                    // 16
    "Frames: 2\n"                                                                 // 17
    "Frame Time: 0.01\n"                                                          // 18
    "0 1 0 0 0 0 10 20 30\n"                                                      // 19
    "0 1 0 0 0 0 11 21 31\n";                                                     // 20

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines)
    text += line + "\n";
  return text;
}

// The first `count` lines of kValidFile.
std::string first_lines(int count) {
  const std::vector<std::string> lines = split_lines(kValidFile);
  return join_lines({lines.begin(), lines.begin() + count});
}

// kValidFile with line `line` (1-based) replaced; an empty replacement removes it.
std::string with_line(int line, const std::string& replacement, bool remove = false) {
  std::vector<std::string> lines = split_lines(kValidFile);
  if (remove) {
    lines.erase(lines.begin() + (line - 1));
  } else {
    lines[line - 1] = replacement;
  }
  return join_lines(lines);
}

}  // namespace

void TestBvh::parses_real_source_file() {
  REQUIRE_MOCAP();
  const BvhMotion m = read_or_fail(kMocapDir + "/source_animation-boca.bvh");
  // README: 30 joints, 6 channels each (X Y Z position then Z X Y rotation), 948 frames.
  QCOMPARE(m.skeleton.joint_count(), 30);
  const std::vector<BvhChannel> layout = {BvhChannel::kXposition, BvhChannel::kYposition,
                                          BvhChannel::kZposition, BvhChannel::kZrotation,
                                          BvhChannel::kXrotation, BvhChannel::kYrotation};
  int end_sites = 0;
  for (JointIndex j = 0; j < 30; ++j) {
    QVERIFY(m.channels[j] == layout);
    QCOMPARE(m.first_channel[j], 6 * j);
    end_sites += m.skeleton.end_site_m(j).has_value() ? 1 : 0;
  }
  QCOMPARE(end_sites, 7);  // head, two hand thumbs + middles, two toes ("End Site" x7)
  QCOMPARE(m.channels_per_frame, 180);
  QCOMPARE(m.frame_count, 948);
  QCOMPARE(m.values.size(), std::size_t{948 * 180});
  QCOMPARE(m.frame_time_s, 0.00833333);
  QCOMPARE(m.file_unit_to_m, 0.01);  // the rest skeleton spans ~170 units: centimetres
  QCOMPARE(m.skeleton.name(0), std::string("Hips"));
  QCOMPARE(m.skeleton.name(7), std::string("Head"));
  QCOMPARE(m.skeleton.parent(m.skeleton.find("RightShoulder")), m.skeleton.find("Spine3"));
  // OFFSET 4.03046 97.0102 -2.29783 (cm) and the head's End Site OFFSET 0 9.72808 0.
  const glm::vec3 hips = m.skeleton.rest_offset_m(0);
  QVERIFY(std::abs(hips.x - 0.0403046f) < 1e-7f);
  QVERIFY(std::abs(hips.y - 0.970102f) < 1e-7f);
  QVERIFY(std::abs(hips.z + 0.0229783f) < 1e-7f);
  QVERIFY(std::abs(m.skeleton.end_site_m(7)->y - 0.0972808f) < 1e-7f);
  // Values stay in file units: first and last numbers of the MOTION section.
  QCOMPARE(m.values[0], 4.03046);
  QCOMPARE(m.values[3], 0.779201);
  QCOMPARE(m.values[6], 8.88178e-16);  // written "8.88178e-016" in the file
  QCOMPARE(m.values.back(), -3.22296e-15);
  // pose_at: the root translation channels in metres.
  const Pose pose = m.pose_at(0);
  QVERIFY(std::abs(pose.local_translations_m[0].y - 0.970102f) < 1e-7f);
  QVERIFY(std::abs(pose.local_translations_m[1].y - 0.110026f) < 1e-7f);
  // Hips rotation Zrotation 0.779201 Xrotation -13.86 Yrotation -2.24453.
  const std::array<double, 3> hips_deg = {0.779201, -13.86, -2.24453};
  const std::array<BvhChannel, 3> zxy = {BvhChannel::kZrotation, BvhChannel::kXrotation,
                                         BvhChannel::kYrotation};
  QVERIFY(max_abs_difference(glm::mat3_cast(glm::dquat(pose.local_rotations[0])),
                             reference_matrix(zxy, hips_deg)) < 1e-6);
}

void TestBvh::parses_real_target_file() {
  REQUIRE_MOCAP();
  const BvhMotion m = read_or_fail(kMocapDir + "/target_skeleton.bvh");
  // The README says 163 joints "incl. End Sites"; the file has 1 ROOT + 130 JOINT lines
  // and 49 "End Site" lines (counted with grep -c): 131 joints, 49 end sites.
  QCOMPARE(m.skeleton.joint_count(), 131);
  int end_sites = 0;
  for (JointIndex j = 0; j < m.skeleton.joint_count(); ++j) {
    QCOMPARE(m.channels[j].size(), std::size_t{6});
    QCOMPARE(m.channels[j][3], BvhChannel::kZrotation);
    QCOMPARE(m.channels[j][4], BvhChannel::kXrotation);
    QCOMPARE(m.channels[j][5], BvhChannel::kYrotation);
    end_sites += m.skeleton.end_site_m(j).has_value() ? 1 : 0;
  }
  QCOMPARE(end_sites, 49);
  QCOMPARE(m.channels_per_frame, 786);  // 131 * 6
  QCOMPARE(m.frame_count, 1);
  QCOMPARE(m.frame_time_s, 0.00833333);
  QCOMPARE(m.file_unit_to_m, 0.01);
  QVERIFY(std::abs(m.skeleton.rest_offset_m(0).y - 0.804f) < 1e-7f);  // OFFSET 0 80.4 0
  QCOMPARE(m.skeleton.parent(m.skeleton.find("upperarm02.L")), m.skeleton.find("upperarm01.L"));
  QCOMPARE(m.skeleton.parent(m.skeleton.find("lowerarm01.L")), m.skeleton.find("upperarm02.L"));
  // Frame line "0 80.4 0 180 89.8873 -180 7.47957e-014 ...", without a final newline.
  QCOMPARE(m.values[3], 180.0);
  QCOMPARE(m.values[4], 89.8873);
  QCOMPARE(m.values[6], 7.47957e-14);
}

void TestBvh::forced_unit_overrides_detection() {
  REQUIRE_MOCAP();
  Result<BvhMotion> m =
      read_bvh_file(kMocapDir + "/source_animation-boca.bvh", BvhReadOptions{LengthUnit::kMetres});
  QVERIFY(m.ok());
  QCOMPARE(m.value().file_unit_to_m, 1.0);
  QVERIFY(std::abs(m.value().skeleton.rest_offset_m(0).y - 97.0102f) < 1e-4f);
  QCOMPARE(m.value().values[1], 97.0102);  // values untouched by the unit
}

void TestBvh::detects_metres_for_small_skeletons() {
  // kValidFile spans 1 + 0.3 + 0.2 = 1.5 units along Y (< 3): metres.
  Result<BvhMotion> m = parse_bvh(kValidFile, "valid");
  QVERIFY2(m.ok(), m.ok() ? "" : m.error().c_str());
  QCOMPARE(m.value().file_unit_to_m, 1.0);
  QVERIFY(std::abs(m.value().skeleton.end_site_m(1)->y - 0.2f) < 1e-7f);
  // The same file forced to centimetres.
  Result<BvhMotion> cm = parse_bvh(kValidFile, "valid", BvhReadOptions{LengthUnit::kCentimetres});
  QVERIFY(cm.ok());
  QVERIFY(std::abs(cm.value().skeleton.rest_offset_m(1).y - 0.003f) < 1e-9f);
  // Scaled by 100 along X only (a lying or T-posed rig): 150 units wide, centimetres.
  Result<BvhMotion> wide = parse_bvh(with_line(8, "    OFFSET 150 0 0"), "wide");
  QVERIFY(wide.ok());
  QCOMPARE(wide.value().file_unit_to_m, 0.01);
}

void TestBvh::real_files_round_trip_exactly() {
  REQUIRE_MOCAP();
  for (const char* name : {"/source_animation-boca.bvh", "/target_skeleton.bvh"}) {
    const BvhMotion original = read_or_fail(kMocapDir + name);
    const std::string text = format_bvh(original);
    Result<BvhMotion> reparsed = parse_bvh(text, "formatted");
    QVERIFY2(reparsed.ok(), reparsed.ok() ? "" : reparsed.error().c_str());
    verify_same_motion(original, reparsed.value());
    // Formatting is a fixed point: the same text again.
    QCOMPARE(format_bvh(reparsed.value()), text);
  }
}

void TestBvh::unchanged_pose_keeps_values_bit_identical() {
  REQUIRE_MOCAP();
  BvhMotion m = read_or_fail(kMocapDir + "/source_animation-boca.bvh");
  const std::vector<double> before = m.values;
  Pose pose = make_rest_pose(m.skeleton);
  for (int frame = 0; frame < m.frame_count; ++frame) {
    m.pose_at(frame, pose);
    m.set_pose(frame, pose);
  }
  for (std::size_t i = 0; i < before.size(); ++i)
    QVERIFY(same_bits(before[i], m.values[i]));
}

void TestBvh::first_frame_forward_kinematics_is_plausible() {
  REQUIRE_MOCAP();
  const BvhMotion m = read_or_fail(kMocapDir + "/source_animation-boca.bvh");
  const Pose pose = m.pose_at(0);
  std::vector<RigidTransform> global(m.skeleton.joint_count());
  compute_global_transforms(m.skeleton, pose, global);
  const glm::vec3 hips = global[m.skeleton.find("Hips")].translation_m;
  const glm::vec3 head = global[m.skeleton.find("Head")].translation_m;
  const glm::vec3 left_hand = global[m.skeleton.find("LeftHand")].translation_m;
  const glm::vec3 right_hand = global[m.skeleton.find("RightHand")].translation_m;
  const float head_above_hips = head.y - hips.y;
  QVERIFY2(head_above_hips > 0.4f && head_above_hips < 0.9f,
           qPrintable(QString::number(head_above_hips)));
  // Bone lengths are kept by FK: hand to forearm is the 25.0424 cm hand offset.
  const glm::vec3 right_forearm = global[m.skeleton.find("RightForeArm")].translation_m;
  QVERIFY(std::abs(glm::distance(right_hand, right_forearm) - 0.250424f) < 1e-5f);
  // The hands are on opposite sides of the body and below the head.
  QVERIFY(glm::distance(left_hand, right_hand) > 0.1f);
  QVERIFY(left_hand.y < head.y && right_hand.y < head.y);
}

void TestBvh::euler_convention_matches_hand_derivation() {
  const std::array<BvhChannel, 3> zxy = {BvhChannel::kZrotation, BvhChannel::kXrotation,
                                         BvhChannel::kYrotation};
  // Z 90 alone turns +X into +Y.
  const glm::quat z90 = quat_from_bvh_euler(zxy, std::array{90.0, 0.0, 0.0});
  QVERIFY(glm::distance(z90 * glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)) < 1e-6f);
  // "Zrotation Xrotation": R = Rz(90) Rx(90). On +Y: Rx(90) gives +Z, Rz leaves +Z.
  const glm::quat zx = quat_from_bvh_euler(zxy, std::array{90.0, 90.0, 0.0});
  QVERIFY(glm::distance(zx * glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)) < 1e-6f);
  // "Xrotation Zrotation": R = Rx(90) Rz(90). On +Y: Rz(90) gives -X, Rx leaves -X.
  const std::array<BvhChannel, 2> xz = {BvhChannel::kXrotation, BvhChannel::kZrotation};
  const glm::quat xz_q = quat_from_bvh_euler(xz, std::array{90.0, 90.0});
  QVERIFY(glm::distance(xz_q * glm::vec3(0, 1, 0), glm::vec3(-1, 0, 0)) < 1e-6f);
}

void TestBvh::euler_matches_matrix_composition_in_all_orders() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-400.0, 400.0);
  for (const auto& order : all_orders()) {
    for (int n = 0; n < 50; ++n) {
      const std::array<double, 3> deg = {angle(rng), angle(rng), angle(rng)};
      const glm::dquat q = dquat_from_bvh_euler(order, deg);
      QVERIFY(max_abs_difference(glm::mat3_cast(q), reference_matrix(order, deg)) < 1e-12);
    }
  }
}

void TestBvh::set_pose_round_trips_random_rotations_in_all_orders() {
  std::mt19937 rng(11);
  for (const auto& order : all_orders()) {
    BvhMotion m = single_joint(order, std::array{0.0, 0.0, 0.0});
    Pose pose = m.pose_at(0);
    for (int n = 0; n < 200; ++n) {
      const glm::quat wanted = random_rotation(rng);
      pose.local_rotations[0] = wanted;
      m.set_pose(0, pose);
      const std::span<const double> deg = m.frame_values(0);
      const glm::dmat3 written = reference_matrix(order, deg);
      QVERIFY2(max_abs_difference(written, glm::mat3_cast(glm::dquat(wanted))) < 1e-6,
               qPrintable(QString::fromStdString(order_text(order))));
      // Through the file text as well.
      Result<BvhMotion> reparsed = parse_bvh(format_bvh(m), "rt");
      QVERIFY(reparsed.ok());
      QVERIFY(std::abs(glm::dot(reparsed.value().pose_at(0).local_rotations[0], wanted)) >
              1.0f - 1e-6f);
    }
  }
}

void TestBvh::set_pose_round_trips_near_gimbal_lock() {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> outer(-180.0, 180.0);
  for (const auto& order : all_orders()) {
    for (const double middle : {90.0, -90.0, 90.0 - 1e-6, -90.0 + 1e-4, 89.99, 90.0 + 1e-5}) {
      BvhMotion m = single_joint(order, std::array{0.0, 0.0, 0.0});
      Pose pose = m.pose_at(0);
      const std::array<double, 3> deg = {outer(rng), middle, outer(rng)};
      const glm::dmat3 target = reference_matrix(order, deg);
      pose.local_rotations[0] = glm::quat(glm::quat_cast(target));
      m.set_pose(0, pose);
      const glm::dmat3 written = reference_matrix(order, m.frame_values(0));
      QVERIFY2(max_abs_difference(written, target) < 1e-6,
               qPrintable(QString("%1 middle %2").arg(order_text(order).c_str()).arg(middle)));
    }
  }
}

void TestBvh::gimbal_lock_keeps_previous_first_angle() {
  // R = Rz(10) Rx(90) Ry(20), built from glm::angleAxis. Rx(90) takes +Y to +Z, so
  // Rx(90) Ry(c) = Rz(c) Rx(90) and R = Rz(30) Rx(90): only Z + Y = 30 is determined.
  // With a previous Z of 33 the first angle stays 33 and Y = 30 - 33 = -3.
  const glm::dquat q = glm::angleAxis(glm::radians(10.0), glm::dvec3(0, 0, 1)) *
                       glm::angleAxis(glm::radians(90.0), glm::dvec3(1, 0, 0)) *
                       glm::angleAxis(glm::radians(20.0), glm::dvec3(0, 1, 0));
  const std::array<BvhChannel, 3> zxy = {BvhChannel::kZrotation, BvhChannel::kXrotation,
                                         BvhChannel::kYrotation};
  std::array<double, 3> out{};
  bvh_euler_from_quat(zxy, q, std::array{33.0, 80.0, 0.0}, out);
  QVERIFY(std::abs(out[0] - 33.0) < 1e-9);
  QVERIFY(std::abs(out[1] - 90.0) < 1e-6);
  QVERIFY(std::abs(out[2] + 3.0) < 1e-6);
}

void TestBvh::branch_nearest_to_previous_values() {
  const glm::quat z181 = glm::angleAxis(glm::radians(181.0f), glm::vec3(0, 0, 1));
  {  // One Z channel: previous 179, new rotation 181 degrees: 181, not -179.
    const std::array<BvhChannel, 1> z = {BvhChannel::kZrotation};
    BvhMotion m = single_joint(z, std::array{179.0});
    Pose pose = m.pose_at(0);
    pose.local_rotations[0] = z181;
    m.set_pose(0, pose);
    QVERIFY2(std::abs(m.values[0] - 181.0) < 1e-4, qPrintable(QString::number(m.values[0])));
  }
  {  // Z X Y, previous (179, 0, 0): (181, 0, 0), not (-179, 0, 0) or (1, 180, 180).
    const std::array<BvhChannel, 3> zxy = {BvhChannel::kZrotation, BvhChannel::kXrotation,
                                           BvhChannel::kYrotation};
    BvhMotion m = single_joint(zxy, std::array{179.0, 0.0, 0.0});
    Pose pose = m.pose_at(0);
    pose.local_rotations[0] = z181;
    m.set_pose(0, pose);
    QVERIFY(std::abs(m.values[0] - 181.0) < 1e-4);
    QVERIFY(std::abs(m.values[1]) < 1e-4 && std::abs(m.values[2]) < 1e-4);
  }
  // Random angles with previous values off by whole turns, or on the other solution
  // (a + 180, 180 - b, c + 180): the output follows the previous values exactly.
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> angle(-170.0, 170.0);
  std::uniform_real_distribution<double> middle(-80.0, 80.0);
  for (const auto& order : all_orders()) {
    for (int n = 0; n < 50; ++n) {
      const std::array<double, 3> truth = {angle(rng), middle(rng), angle(rng)};
      const glm::dquat q = glm::quat_cast(reference_matrix(order, truth));
      const std::array<std::array<double, 3>, 2> previous = {{
          {truth[0] + 360.0, truth[1] - 720.0, truth[2] + 0.5},
          {truth[0] + 180.0 + 0.3, 180.0 - truth[1], truth[2] - 180.0},
      }};
      const std::array<std::array<double, 3>, 2> expected = {{
          {truth[0] + 360.0, truth[1] - 720.0, truth[2]},
          {truth[0] + 180.0, 180.0 - truth[1], truth[2] - 180.0},
      }};
      for (int k = 0; k < 2; ++k) {
        std::array<double, 3> out{};
        bvh_euler_from_quat(order, q, previous[k], out);
        for (int a = 0; a < 3; ++a)
          QVERIFY(std::abs(out[a] - expected[k][a]) < 1e-8);
      }
    }
  }
}

void TestBvh::partial_rotation_channels_round_trip() {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> angle(-170.0, 170.0);
  // One axis: any rotation about it round trips; two axes A B: any R_A(a) R_B(b).
  for (const BvhChannel axis : kRotationChannel) {
    const std::array<BvhChannel, 1> one = {axis};
    BvhMotion m = single_joint(one, std::array{0.0});
    Pose pose = m.pose_at(0);
    const double a = angle(rng);
    pose.local_rotations[0] =
        glm::angleAxis(glm::radians(static_cast<float>(a)), glm::vec3(unit_axis(axis)));
    m.set_pose(0, pose);
    QVERIFY(std::abs(m.values[0] - a) < 1e-4);
    // Not representable: a rotation about a perpendicular axis is projected to no twist.
    pose.local_rotations[0] =
        glm::angleAxis(0.5f, glm::vec3(unit_axis(kRotationChannel[(channel_axis(axis) + 1) % 3])));
    m.set_pose(0, pose);
    QVERIFY(std::abs(m.values[0]) < 1e-4);
  }
  for (const auto& order : all_orders()) {
    const std::array<BvhChannel, 2> two = {order[0], order[1]};
    BvhMotion m = single_joint(two, std::array{0.0, 0.0});
    Pose pose = m.pose_at(0);
    for (int n = 0; n < 50; ++n) {
      const std::array<double, 2> deg = {angle(rng), n % 10 == 0 ? 90.0 : angle(rng)};
      const glm::dmat3 target = reference_matrix(two, deg);
      pose.local_rotations[0] = glm::quat(glm::quat_cast(target));
      m.set_pose(0, pose);
      QVERIFY2(max_abs_difference(reference_matrix(two, m.frame_values(0)), target) < 1e-5,
               qPrintable(QString::fromStdString(order_text(two))));
    }
  }
}

void TestBvh::translation_channels_on_any_joint() {
  // Root: X and Z positions and a Y rotation; child: positions after and between its
  // rotations; a joint without channels. Centimetres forced.
  const std::string text =
      "HIERARCHY\nROOT a\n{\n OFFSET 1 2 3\n CHANNELS 3 Zposition Yrotation Xposition\n"
      " JOINT b\n {\n  OFFSET 0 10 0\n  CHANNELS 4 Zrotation Yposition Xrotation Zposition\n"
      "  JOINT c\n  {\n   OFFSET 0 5 0\n   End Site\n   {\n    OFFSET 0 1 0\n   }\n  }\n }\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.5\n30 90 40 0 50 0 60\n";
  Result<BvhMotion> parsed = parse_bvh(text, "layout", BvhReadOptions{LengthUnit::kCentimetres});
  QVERIFY2(parsed.ok(), parsed.ok() ? "" : parsed.error().c_str());
  BvhMotion m = std::move(parsed).value();
  QCOMPARE(m.channels_per_frame, 7);
  QCOMPARE(m.first_channel[1], 3);
  QCOMPARE(m.first_channel[2], 7);
  Pose pose = m.pose_at(0);
  // Root: x = 40 cm, y = the rest 2 cm, z = 30 cm; child b: y = 50 cm, z = 60 cm.
  QVERIFY(glm::distance(pose.local_translations_m[0], glm::vec3(0.40f, 0.02f, 0.30f)) < 1e-7f);
  QVERIFY(glm::distance(pose.local_translations_m[1], glm::vec3(0.0f, 0.50f, 0.60f)) < 1e-7f);
  QVERIFY(glm::distance(pose.local_translations_m[2], glm::vec3(0.0f, 0.05f, 0.0f)) < 1e-7f);
  // Y rotation 90 turns the child offset... the root rotation is about Y: +X goes to -Z.
  QVERIFY(glm::distance(pose.local_rotations[0] * glm::vec3(1, 0, 0), glm::vec3(0, 0, -1)) < 1e-6f);
  // Move the root and the child: values change in centimetres, the rest stay.
  pose.local_translations_m[0].x = 0.25f;
  pose.local_translations_m[1].z = -0.125f;
  m.set_pose(0, pose);
  QCOMPARE(m.values[0], 30.0);
  QCOMPARE(m.values[1], 90.0);
  QVERIFY(std::abs(m.values[2] - 25.0) < 1e-5);
  QCOMPARE(m.values[4], 50.0);
  QVERIFY(std::abs(m.values[6] + 12.5) < 1e-5);
  Result<BvhMotion> reparsed =
      parse_bvh(format_bvh(m), "layout", BvhReadOptions{LengthUnit::kCentimetres});
  QVERIFY(reparsed.ok());
  verify_same_motion(m, reparsed.value());
}

void TestBvh::crlf_tabs_trailing_space_and_no_final_newline() {
  std::string crlf;
  for (const char c : std::string(kValidFile)) {
    if (c == '\n') {
      crlf += " \t\r\n";
    } else {
      crlf += c == ' ' ? '\t' : c;
    }
  }
  crlf.resize(crlf.size() - 4);  // no final line break
  Result<BvhMotion> a = parse_bvh(kValidFile, "lf");
  Result<BvhMotion> b = parse_bvh(crlf, "crlf");
  QVERIFY2(b.ok(), b.ok() ? "" : b.error().c_str());
  QVERIFY(a.ok());
  verify_same_motion(a.value(), b.value());
  QCOMPARE(b.value().values.back(), 31.0);
}

void TestBvh::malformed_files_name_source_and_line_data() {
  QTest::addColumn<QString>("text");
  QTest::addColumn<int>("line");
  auto row = [](const char* name, const std::string& text, int line) {
    QTest::newRow(name) << QString::fromStdString(text) << line;
  };
  row("empty file", "", 1);
  row("blank file", "\n  \n", 2);
  row("not a bvh", "hello\n", 1);
  row("truncated hierarchy", first_lines(9), 9);
  row("missing closing brace", with_line(14, "", true), 15);
  row("missing opening brace", with_line(7, "", true), 7);
  row("channel count above names", with_line(9, "    CHANNELS 4 Zrotation Xrotation Yrotation"), 9);
  row("channel count below names", with_line(9, "    CHANNELS 2 Zrotation Xrotation Yrotation"), 9);
  row("unknown channel",
      with_line(5, "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Wrotation"), 5);
  row("repeated channel", with_line(9, "    CHANNELS 3 Zrotation Xrotation Zrotation"), 9);
  row("offset not a number", with_line(8, "    OFFSET 0 abc 0"), 8);
  row("offset too short", with_line(4, "  OFFSET 0 1"), 4);
  row("offset infinite", with_line(12, "      OFFSET 0 inf 0"), 12);
  row("motion not a number", with_line(20, "0 1 0 0 0 x 11 21 31"), 20);
  row("motion nan", with_line(19, "0 1 0 0 0 nan 11 21 31"), 19);
  row("frame too short", with_line(19, "0 1 0 0 0 0 10 20"), 19);
  row("frame too long", with_line(20, "0 1 0 0 0 0 11 21 31 41"), 20);
  row("more frame lines", std::string(kValidFile) + "0 1 0 0 0 0 12 22 32\n", 21);
  {  // Frames: 3 with long enough lines that the count itself is plausible.
    std::vector<std::string> lines = split_lines(kValidFile);
    lines[16] = "Frames: 3";
    lines[18] =
        "0.0000000 1.0000000 0.0000000 0.0000000 0.0000000 0.0000000 10.000000 20.000000 30";
    lines[19] = lines[18];
    row("fewer frame lines", join_lines(lines), 20);
  }
  row("negative frame count", with_line(17, "Frames: -1"), 17);
  row("frame count beyond the text", with_line(17, "Frames: 100000"), 17);
  row("frame count beyond int", with_line(17, "Frames: 99999999999999"), 17);
  row("frame count not a number", with_line(17, "Frames: many"), 17);
  row("zero frame time", with_line(18, "Frame Time: 0"), 18);
  row("negative frame time", with_line(18, "Frame Time: -0.01"), 18);
  row("infinite frame time", with_line(18, "Frame Time: inf"), 18);
  row("missing frame time", with_line(18, "", true), 18);
  row("duplicate joint name", with_line(6, "  JOINT Hips"), 6);
  row("missing offset", with_line(8, "", true), 13);
  row("two roots", first_lines(15) + "ROOT Other\n", 16);
  row("end of file after MOTION", first_lines(16), 16);
}

void TestBvh::malformed_files_name_source_and_line() {
  QFETCH(QString, text);
  QFETCH(int, line);
  const std::string bytes = text.toStdString();
  Result<BvhMotion> m = parse_bvh(bytes, "bad.bvh");
  QVERIFY2(!m.ok(), "a malformed file was accepted");
  const std::string expected = "bad.bvh:" + std::to_string(line) + ":";
  QVERIFY2(m.error().rfind(expected, 0) == 0, m.error().c_str());
}

void TestBvh::deep_nesting_fails_without_crashing() {
  // kBvhMaxJoints nested joints never closed: an error at the last line (the walk has its
  // own stack); 200000 of them: refused at the first joint beyond the limit.
  for (const int depth : {kBvhMaxJoints, 200000}) {
    std::string text = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\n";
    for (int i = 1; i < depth; ++i)
      text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 0 0\n";
    Result<BvhMotion> m = parse_bvh(text, "deep");
    QVERIFY(!m.ok());
    const std::string expected =
        depth == kBvhMaxJoints
            ? "deep:" + std::to_string(4 + 3 * (depth - 1)) + ": truncated hierarchy"
            : "deep:" + std::to_string(5 + 3 * (kBvhMaxJoints - 1)) +
                  ": more than 1024 joints (the limit for a BVH file)";
    QVERIFY2(m.error().rfind(expected, 0) == 0, m.error().c_str());
  }
}

void TestBvh::write_file_replaces_atomically() {
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const std::string path = dir.filePath("out.bvh").toStdString();
  Result<BvhMotion> m = parse_bvh(kValidFile, "valid");
  QVERIFY(m.ok());
  QVERIFY(write_bvh_file(path, m.value()).ok());
  QVERIFY(write_bvh_file(path, m.value()).ok());  // over an existing file
  Result<BvhMotion> back = read_bvh_file(path);
  QVERIFY(back.ok());
  verify_same_motion(m.value(), back.value());
  // Nothing but the file itself is left in the folder.
  QCOMPARE(std::distance(std::filesystem::directory_iterator(dir.path().toStdString()),
                         std::filesystem::directory_iterator()),
           std::ptrdiff_t{1});
  // Unwritable destination and inconsistent motion: errors naming the path.
  const Status missing_dir =
      write_bvh_file(dir.filePath("no/such/dir.bvh").toStdString(), m.value());
  QVERIFY(!missing_dir.ok());
  QVERIFY(missing_dir.error().find("dir.bvh") != std::string::npos);
  BvhMotion broken = m.value();
  broken.values.pop_back();
  const Status inconsistent = write_bvh_file(path, broken);
  QVERIFY(!inconsistent.ok());
  Result<BvhMotion> still = read_bvh_file(path);
  QVERIFY(still.ok());  // the previous file is intact
  verify_same_motion(m.value(), still.value());
  Result<BvhMotion> absent = read_bvh_file(dir.filePath("absent.bvh").toStdString());
  QVERIFY(!absent.ok());
  QVERIFY(absent.error().find("absent.bvh") != std::string::npos);
}

// Each bound of bvh.h at its edge: the value on the bound is read, the next one refused
// with the line (0 for accepted). kValidFile is in metres (its skeleton is 1.5 m tall).
void TestBvh::values_at_their_bounds_data() {
  QTest::addColumn<QString>("text");
  QTest::addColumn<int>("line");
  auto row = [](const char* name, const std::string& text, int line) {
    QTest::newRow(name) << QString::fromStdString(text) << line;
  };
  row("position 1 km", with_line(19, "1000 -1000 0 0 0 0 10 20 30"), 0);
  row("position beyond 1 km", with_line(19, "1000.001 1 0 0 0 0 10 20 30"), 19);
  row("position 1e308", with_line(20, "0 1e308 0 0 0 0 11 21 31"), 20);
  row("rotation 1e6 degrees", with_line(20, "0 1 0 0 0 0 1e6 -1e6 31"), 0);
  row("rotation beyond 1e6 degrees", with_line(20, "0 1 0 0 0 0 11 1000001 31"), 20);
  // Read as centimetres once the skeleton is that large: 1e5 cm is the bound.
  row("offset 1e308", with_line(8, "    OFFSET 0 1e308 0"), 8);
  row("end site 1e6", with_line(12, "      OFFSET 0 1e6 0"), 12);
  row("offset 1 km in centimetres", with_line(12, "      OFFSET 0 100000 0"), 0);
  row("frame time 0.1 ms", with_line(18, "Frame Time: 0.0001"), 0);
  row("frame time 10 s", with_line(18, "Frame Time: 10"), 0);
  row("frame time below 0.1 ms", with_line(18, "Frame Time: 0.00009999"), 18);
  row("frame time beyond 10 s", with_line(18, "Frame Time: 10.000001"), 18);
  row("frame time 1e308", with_line(18, "Frame Time: 1e308"), 18);
  row("name of 256 bytes", with_line(6, "  JOINT " + std::string(256, 'c')), 0);
  row("name beyond 256 bytes", with_line(6, "  JOINT " + std::string(257, 'c')), 6);
}

void TestBvh::values_at_their_bounds() {
  QFETCH(QString, text);
  QFETCH(int, line);
  Result<BvhMotion> m = parse_bvh(text.toStdString(), "b.bvh");
  if (line == 0) {
    QVERIFY2(m.ok(), m.ok() ? "" : m.error().c_str());
    QVERIFY(check_bvh_motion(m.value()).ok());
    return;
  }
  QVERIFY(!m.ok());
  QVERIFY2(m.error().rfind("b.bvh:" + std::to_string(line) + ":", 0) == 0, m.error().c_str());
}

void TestBvh::joint_and_frame_counts_are_bounded() {
  // kBvhMaxJoints joints side by side are read; one more is refused at its line.
  auto flat = [](int joints) {
    std::string text = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
    for (int i = 1; i < joints; ++i)
      text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 0.001 0\nCHANNELS 1 Zrotation\n}\n";
    text += "}\nMOTION\nFrames: 1\nFrame Time: 0.01\n";
    for (int i = 0; i < joints; ++i)
      text += "1 ";
    return text + "\n";
  };
  Result<BvhMotion> most = parse_bvh(flat(kBvhMaxJoints), "flat.bvh");
  QVERIFY2(most.ok(), most.ok() ? "" : most.error().c_str());
  QCOMPARE(most.value().skeleton.joint_count(), kBvhMaxJoints);
  Result<BvhMotion> more = parse_bvh(flat(kBvhMaxJoints + 1), "flat.bvh");
  QVERIFY(!more.ok());
  QCOMPARE(more.error(), "flat.bvh:" + std::to_string(6 + 5 * (kBvhMaxJoints - 1)) +
                             ": more than 1024 joints (the limit for a BVH file)");
  // Without channels a frame line holds nothing, so only the frame limit bounds the count.
  const std::string empty = "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\n}\nMOTION\nFrames: ";
  Result<BvhMotion> longest = parse_bvh(empty + "1000000\nFrame Time: 0.01\n", "e.bvh");
  QVERIFY2(longest.ok(), longest.ok() ? "" : longest.error().c_str());
  QCOMPARE(longest.value().frame_count, kBvhMaxFrames);
  Result<BvhMotion> longer = parse_bvh(empty + "1000001\nFrame Time: 0.01\n", "e.bvh");
  QVERIFY(!longer.ok());
  QVERIFY2(longer.error().rfind("e.bvh:7: frame count 1000001 x 0 channels is more than", 0) == 0,
           longer.error().c_str());
}

void TestBvh::errors_quote_a_short_excerpt() {
  const std::string long_token(5000, '7');
  for (const std::string& text :
       {with_line(19, "0 1 0 0 0 0 10 20 x" + long_token), with_line(1, long_token),
        with_line(6, "  JOINT " + long_token + "\x1b[2J"), with_line(6, "  \x1b[2JJOINT Chest"),
        with_line(18, "Frame Time: " + long_token)}) {
    Result<BvhMotion> m = parse_bvh(text, "q.bvh");
    QVERIFY(!m.ok());
    QVERIFY2(m.error().size() < 200, m.error().c_str());
    QVERIFY2(std::all_of(m.error().begin(), m.error().end(),
                         [](char c) { return c >= 0x20 && c <= 0x7e; }),
             m.error().c_str());
  }
  Result<BvhMotion> m = parse_bvh(with_line(19, "0 1 0 0 0 0 10 20 " + long_token + "x"), "q.bvh");
  QCOMPARE(m.error(),
           "q.bvh:19: frame 0: '" + std::string(40, '7') + "'... is not a finite number");
}

void TestBvh::devices_and_folders_are_not_read() {
  Result<BvhMotion> zero = read_bvh_file("/dev/zero");
  QVERIFY(!zero.ok());
  QCOMPARE(zero.error(),
           std::string("/dev/zero:1: line longer than 1 MiB (the limit for a BVH file)"));
  QTemporaryDir dir;
  Result<BvhMotion> folder = read_bvh_file(dir.path().toStdString());
  QVERIFY(!folder.ok());
  QCOMPARE(folder.error(), dir.path().toStdString() + ": is a folder, not a BVH file");
}

// The last check before writing: a NaN or an infinity anywhere refuses the whole file,
// naming the frame, joint and channel; an existing file is left as it was.
void TestBvh::non_finite_values_are_never_written() {
  QTemporaryDir dir;
  const std::string path = dir.filePath("out.bvh").toStdString();
  const BvhMotion good = parse_bvh(kValidFile, "valid").value();
  QVERIFY(write_bvh_file(path, good).ok());
  const std::string before = format_bvh(good);
  for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    BvhMotion m = good;
    m.values[m.channels_per_frame + 7] = bad;  // frame 1, Chest's second channel
    const Status s = write_bvh_file(path, m);
    QVERIFY(!s.ok());
    const std::string what = std::isnan(bad) ? "NaN" : "infinite";
    QCOMPARE(s.error(), path + ": BVH motion: frame 1, joint 'Chest', channel Xrotation is " +
                            what + "; nothing was written");
    QVERIFY(!write_bvh_file(dir.filePath("new.bvh").toStdString(), m).ok());
    QVERIFY(!QFile::exists(dir.filePath("new.bvh")));
  }
  BvhMotion offset = good;
  offset.skeleton.set_end_site(1, glm::vec3(0.0f, std::nanf(""), 0.0f));
  const Status s = write_bvh_file(path, offset);
  QVERIFY(!s.ok());
  QVERIFY2(s.error().find("joint 'Chest'") != std::string::npos, s.error().c_str());
  QFile file(QString::fromStdString(path));
  QVERIFY(file.open(QIODevice::ReadOnly));
  QVERIFY(file.readAll().toStdString() == before);
  QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
           QStringList{"out.bvh"});
}

QTEST_APPLESS_MAIN(TestBvh)
#include "test_bvh.moc"
