// Bodies built from the two real calibrations of ../shared/mocap and from proportions.
#include <QtTest>

#include <algorithm>

#include <glm/geometric.hpp>

#include "../support/distance_reference.h"
#include "../support/mocap_fixtures.h"
#include "egoreach/core/body/body_state.h"
#include "egoreach/core/simulation/default_humanoid.h"

using namespace egoreach;
using namespace egoreach::test;

class TestBodyModel : public QObject {
  Q_OBJECT
 private slots:
  void parses_joint_relative_calibration();
  void parses_world_calibration();
  void malformed_calibrations_name_the_line();
  void calibration_values_are_bounded();
  void calibrated_source_body_is_plausible();
  void triangles_face_outwards();
  void the_depth_cap_stays_inside_the_body();
  void proportions_body_is_close_to_the_calibration();
  void effectors_skip_their_own_limb();
  void surface_state_matches_the_full_state();
};

namespace {
int point(const BodyModel& body, const char* name) {
  for (std::size_t i = 0; i < body.points.size(); ++i) {
    if (body.points[i].name == name)
      return static_cast<int>(i);
  }
  qFatal("no landmark %s", name);
}
}  // namespace

void TestBodyModel::parses_joint_relative_calibration() {
  EGOREACH_REQUIRE_MOCAP();
  auto calibration = read_body_calibration_file(mocap_path("source_surface.csv"));
  QVERIFY2(calibration.ok(), calibration.ok() ? "" : calibration.error().c_str());
  QCOMPARE(calibration.value().format, BodyCalibration::Format::kJointRelative);
  // Line 1 (chestRight): translation column 4, 8, 12 of the row-major matrix, in cm.
  const glm::vec3 chest_right = calibration.value().positions_m[0];
  QVERIFY(glm::distance(chest_right, glm::vec3(-0.12260873f, 0.01925676f, 0.11962351f)) < 1e-6f);
  // Line 7 (thighRight) is a radius: 8.903527 cm.
  QVERIFY(std::abs(calibration.value().radii_m[6] - 0.08903527f) < 1e-7f);
}

void TestBodyModel::parses_world_calibration() {
  EGOREACH_REQUIRE_MOCAP();
  auto calibration = read_body_calibration_file(mocap_path("target_surface.csv"));
  QVERIFY2(calibration.ok(), calibration.ok() ? "" : calibration.error().c_str());
  QCOMPARE(calibration.value().format, BodyCalibration::Format::kWorld);
  QVERIFY(glm::distance(calibration.value().positions_m[0],
                        glm::vec3(-0.08673f, 1.19886f, 0.01246f)) < 1e-6f);
  QVERIFY(calibration.value().hips_position_m.has_value());
  QVERIFY(glm::distance(*calibration.value().hips_position_m,
                        glm::vec3(0.0f, 0.80459f, -0.03355f)) < 1e-6f);
}

void TestBodyModel::malformed_calibrations_name_the_line() {
  std::string good;
  for (int i = 0; i < kLandmarkCount; ++i) {
    good += landmarks()[i].kind == LandmarkKind::kLimbRadius ? "0.04\n" : "0.1, 1.2, 0.0\n";
  }
  QVERIFY(parse_body_calibration(good, "good.csv").ok());

  std::string bad_number = good;
  bad_number.replace(bad_number.find("0.1, 1.2"), 3, "abc");
  auto r1 = parse_body_calibration(bad_number, "bad.csv");
  QVERIFY(!r1.ok());
  QVERIFY2(QString::fromStdString(r1.error()).contains("bad.csv:1"), r1.error().c_str());

  // Line 7 (thighRight) must be a radius, not a point.
  std::string wrong_width;
  for (int i = 0; i < kLandmarkCount; ++i)
    wrong_width +=
        i == 6 ? "1, 2, 3\n"
               : (landmarks()[i].kind == LandmarkKind::kLimbRadius ? "0.04\n" : "0.1, 1.2, 0.0\n");
  auto r2 = parse_body_calibration(wrong_width, "w.csv");
  QVERIFY(!r2.ok());
  QVERIFY2(QString::fromStdString(r2.error()).contains("w.csv:7"), r2.error().c_str());
  QVERIFY(QString::fromStdString(r2.error()).contains("thighRight"));

  auto r3 = parse_body_calibration("0.1, 0.2, 0.3\n", "short.csv");
  QVERIFY(!r3.ok());
  QVERIFY(QString::fromStdString(r3.error()).contains("expected 31"));

  std::string negative = good;
  negative.replace(negative.find("0.04"), 4, "-0.04");
  QVERIFY(!parse_body_calibration(negative, "n.csv").ok());
}

// Numbers beyond 1e5 (1 km in centimetres), positions beyond 1 km, radii beyond 1 m, and
// files or lines beyond their size limits are refused with the file and line.
void TestBodyModel::calibration_values_are_bounded() {
  auto lines = [](const char* point, const char* radius, const char* extra = nullptr) {
    std::string text;
    for (int i = 0; i < kLandmarkCount; ++i)
      text += std::string(landmarks()[i].kind == LandmarkKind::kLimbRadius ? radius : point) + "\n";
    return extra ? text + extra + "\n" : text;
  };
  // Metres: 1000 m is the largest position, 1 m the largest radius.
  auto edge = parse_body_calibration(lines("1000, -1000, 0", "1"), "edge.csv", LengthUnit::kMetres);
  QVERIFY2(edge.ok(), edge.ok() ? "" : edge.error().c_str());
  QCOMPARE(edge.value().positions_m[0].x, 1000.0f);
  QCOMPARE(edge.value().radii_m[6], 1.0f);
  auto far = parse_body_calibration(lines("1000.5, 0, 0", "0.04"), "far.csv", LengthUnit::kMetres);
  QVERIFY(!far.ok());
  QVERIFY2(far.error().rfind("far.csv:1: chestRight is beyond 1 km", 0) == 0, far.error().c_str());
  auto fat = parse_body_calibration(lines("0.1, 1, 0", "1.5"), "fat.csv", LengthUnit::kMetres);
  QVERIFY(!fat.ok());
  QVERIFY2(fat.error().rfind("fat.csv:7: radius of thighRight must be from 1 mm to 1 m", 0) == 0,
           fat.error().c_str());
  // Positive, but nothing a float can tell from zero: refused like zero.
  QVERIFY(
      parse_body_calibration(lines("0.1, 1, 0", "0.001"), "thin.csv", LengthUnit::kMetres).ok());
  QVERIFY(!parse_body_calibration(lines("0.1, 1, 0", "1e-320"), "thin.csv").ok());
  QVERIFY(
      !parse_body_calibration(lines("0.1, 1, 0", "0.0009"), "thin.csv", LengthUnit::kMetres).ok());
  // Centimetres: 1e5 cm is 1 km; anything larger is refused as a number.
  QVERIFY(parse_body_calibration(lines("100000, 0, 0", "4"), "cm.csv").ok());
  auto huge = parse_body_calibration(lines("1e308, 0, 0", "4"), "huge.csv");
  QVERIFY(!huge.ok());
  QCOMPARE(huge.error(), std::string("huge.csv:1: '1e308' is beyond 1e5 (1 km in centimetres)"));
  auto hips = parse_body_calibration(lines("0.1, 1, 0", "0.04", "0, 2000, 0"), "hips.csv",
                                     LengthUnit::kMetres);
  QVERIFY(!hips.ok());
  QVERIFY2(hips.error().rfind("hips.csv:32: the hips position is beyond 1 km", 0) == 0,
           hips.error().c_str());
  for (const char* bad : {"inf", "nan", "1e400", "0x10"}) {
    auto r = parse_body_calibration(lines(bad, "0.04"), "bad.csv");
    QVERIFY(!r.ok());
    QVERIFY2(r.error().rfind("bad.csv:1: '", 0) == 0, r.error().c_str());
  }
  // A 33rd line, a line of 5000 bytes, /dev/zero.
  auto extra = parse_body_calibration(lines("0.1, 1, 0", "0.04", "0, 1, 0\n0, 1, 0"), "x.csv");
  QVERIFY(!extra.ok());
  QVERIFY2(extra.error().rfind("x.csv:33: expected 31 landmark lines", 0) == 0,
           extra.error().c_str());
  auto wide =
      parse_body_calibration(lines("0.1, 1, 0", "0.04", std::string(5000, '1').c_str()), "w.csv");
  QVERIFY(!wide.ok());
  QCOMPARE(wide.error(), std::string("w.csv:32: line longer than 4 KiB (the limit for a body "
                                     "calibration)"));
  auto zero = read_body_calibration_file("/dev/zero");
  QVERIFY(!zero.ok());
  QVERIFY2(zero.error().rfind("/dev/zero:1: line longer than 4 KiB", 0) == 0, zero.error().c_str());
}

void TestBodyModel::calibrated_source_body_is_plausible() {
  EGOREACH_REQUIRE_MOCAP();
  const BvhMotion motion = load_motion("source_animation-boca.bvh");
  const BodyModel body = load_calibrated_body(motion, "source_surface.csv");
  QCOMPARE(body.triangles.size(), std::size_t(37));
  QCOMPARE(body.capsules.size(), std::size_t(8));
  const std::vector<RigidTransform> global = global_transforms_at(motion, 0);
  BodyState state(body);
  state.update(body, global);
  const glm::vec3 head = global[body.humanoid[HumanoidJoint::kHead]].translation_m;
  const glm::vec3 mouth = state.point_pos_world_m[point(body, "mouth")];
  const glm::vec3 back = state.point_pos_world_m[point(body, "backHead")];
  // The face is 5-15 cm from the head joint, the back of the head behind the mouth.
  QVERIFY(glm::distance(head, mouth) > 0.05f && glm::distance(head, mouth) < 0.15f);
  QVERIFY(glm::distance(mouth, back) > 0.12f && glm::distance(mouth, back) < 0.30f);
}

void TestBodyModel::triangles_face_outwards() {
  EGOREACH_REQUIRE_MOCAP();
  const BvhMotion motion = load_motion("source_animation-boca.bvh");
  const BodyModel body = load_calibrated_body(motion, "source_surface.csv");
  const std::vector<RigidTransform> global = global_transforms_at(motion, 0);
  BodyState state(body);
  state.update(body, global);
  const glm::vec3 head = global[body.humanoid[HumanoidJoint::kHead]].translation_m;
  const glm::vec3 mouth = state.point_pos_world_m[point(body, "mouth")];
  // Every face triangle touching the mouth has its normal pointing away from the head
  // joint (an independent notion of "inside" from the builder's centroid rule).
  int checked = 0;
  for (std::size_t t = 0; t < body.triangles.size(); ++t) {
    const auto& idx = body.triangles[t].points;
    if (idx[0] != point(body, "mouth") && idx[1] != point(body, "mouth") &&
        idx[2] != point(body, "mouth"))
      continue;
    const glm::vec3 normal = state.triangle_frames[t][2];
    QVERIFY(glm::dot(normal, mouth - head) > 0.0f);
    ++checked;
  }
  QVERIFY(checked >= 4);
}

namespace {

// Where the ray from `origin` along `direction` first crosses triangle (a, b, c), or
// infinity: its plane's crossing, inside the triangle by its barycentric weights.
double ray_hit_m(glm::dvec3 origin, glm::dvec3 direction, glm::dvec3 a, glm::dvec3 b,
                 glm::dvec3 c) {
  const Triangle triangle{a, b, c};
  const glm::dvec3 normal = glm::cross(b - a, c - a);
  const double along = glm::dot(normal, direction);
  if (std::abs(along) < 1e-14 * glm::length(normal))
    return INFINITY;
  const double distance = glm::dot(normal, a - origin) / along;
  const auto weights = projection_weights(triangle, origin + distance * direction);
  if (!weights || distance <= 1e-9 || weights->x < 0.0 || weights->y < 0.0 || weights->z < 0.0)
    return INFINITY;
  return distance;
}

// For every sampled point of every face: how far the body goes straight inwards (to the
// next triangle a ray meets) against the inside depth interpolated there: the smallest
// slack (thickness - inside depth), and how many samples allow 5 cm.
struct DepthCheck {
  double smallest_slack_m = INFINITY;
  int samples = 0, deep_samples = 0;
};
DepthCheck check_inside_depths(const BodyModel& body, const BodyState& state,
                               bool front_and_head_only = false) {
  DepthCheck check;
  constexpr int kGrid = 31;  // not the builder's grid
  for (std::size_t t = 0; t < body.triangles.size(); ++t) {
    const auto& idx = body.triangles[t].points;
    const auto at_the_back = [&](int p) { return body.points[p].name.rfind("loin", 0) == 0; };
    if (front_and_head_only && std::any_of(idx.begin(), idx.end(), at_the_back))
      continue;
    const glm::dvec3 a = state.point_pos_world_m[idx[0]];
    const glm::dvec3 b = state.point_pos_world_m[idx[1]];
    const glm::dvec3 c = state.point_pos_world_m[idx[2]];
    const glm::dvec3 inwards = -glm::normalize(glm::cross(b - a, c - a));
    const auto& depth = body.triangles[t].inside_depth_m;
    for (int i = 0; i <= kGrid; ++i) {
      for (int j = 0; i + j <= kGrid; ++j) {
        // Off the edges by a hair: a ray from an edge starts on the neighbour.
        const glm::dvec3 w = 0.999 * glm::dvec3(1.0 - (i + j) / double(kGrid), i / double(kGrid),
                                                j / double(kGrid)) +
                             0.001 / 3.0;
        const glm::dvec3 origin = w.x * a + w.y * b + w.z * c;
        double thickness = INFINITY;
        for (std::size_t o = 0; o < body.triangles.size(); ++o) {
          if (o == t)
            continue;
          const auto& other = body.triangles[o].points;
          thickness =
              std::min(thickness, ray_hit_m(origin, inwards, state.point_pos_world_m[other[0]],
                                            state.point_pos_world_m[other[1]],
                                            state.point_pos_world_m[other[2]]));
        }
        const double inside = w.x * depth[0] + w.y * depth[1] + w.z * depth[2];
        check.smallest_slack_m = std::min(check.smallest_slack_m, thickness - inside);
        ++check.samples;
        check.deep_samples += inside >= 0.05 ? 1 : 0;
      }
    }
  }
  return check;
}

}  // namespace

void TestBodyModel::the_depth_cap_stays_inside_the_body() {
  // A point beneath a trunk or head triangle counts as inside the body down to the
  // triangle's inside depth (triangle_batch.h): below every point of every face the body
  // must be at least that thick, or a hand just behind the back (under the jaw) would be
  // inside the chest (face). In the pose the body was built in, for every face; in the
  // recording's other poses, for the head (rigid) and the front of the trunk, where the
  // games' targets are (the crude trunk's back, whose points follow three different spine
  // joints, folds over itself at the lower back when the performer leans forward: there a
  // point just behind the back can count as inside, docs/architecture.md). The builder
  // samples its faces on another grid: between samples, within 1 mm. And the thick parts
  // must allow the 5 cm penetrations a crude body meets.
  const Skeleton skeleton = simulation::make_default_humanoid(1.7f);
  const Pose seated = simulation::make_seated_pose(skeleton);
  std::vector<RigidTransform> global(skeleton.joint_count());
  compute_global_transforms(skeleton, seated, global);
  auto proportions = build_body_from_proportions(skeleton, seated);
  QVERIFY(proportions.ok());
  BodyState state(proportions.value());
  state.update(proportions.value(), global);
  const DepthCheck seated_check = check_inside_depths(proportions.value(), state);
  qInfo("default body: smallest slack %.4f m, %d of %d samples allow 5 cm",
        seated_check.smallest_slack_m, seated_check.deep_samples, seated_check.samples);
  QVERIFY(seated_check.smallest_slack_m >= -1e-3);
  QVERIFY(seated_check.deep_samples > seated_check.samples / 4);
  if (!mocap_available())
    return;
  const BvhMotion motion = load_motion("source_animation-boca.bvh");
  const BodyModel calibrated = load_calibrated_body(motion, "source_surface.csv");
  BodyState calibrated_state(calibrated);
  double smallest_slack_m = INFINITY;
  for (int f = 0; f < motion.frame_count; f += 79) {
    calibrated_state.update(calibrated, global_transforms_at(motion, f));
    const DepthCheck check = check_inside_depths(calibrated, calibrated_state, f > 0);
    QVERIFY2(check.smallest_slack_m >= -1e-3,
             qPrintable(QString("frame %1: %2 m").arg(f).arg(check.smallest_slack_m)));
    QVERIFY(check.deep_samples > check.samples / 4);
    smallest_slack_m = std::min(smallest_slack_m, check.smallest_slack_m);
  }
  qInfo("calibrated performer, 12 poses: smallest slack %.4f m", smallest_slack_m);
}

void TestBodyModel::proportions_body_is_close_to_the_calibration() {
  EGOREACH_REQUIRE_MOCAP();
  const BvhMotion motion = load_motion("source_animation-boca.bvh");
  const BodyModel calibrated = load_calibrated_body(motion, "source_surface.csv");
  auto estimated = build_body_from_proportions(motion.skeleton, motion.pose_at(0));
  QVERIFY2(estimated.ok(), estimated.ok() ? "" : estimated.error().c_str());
  const std::vector<RigidTransform> global = global_transforms_at(motion, 0);
  BodyState a(calibrated), b(estimated.value());
  a.update(calibrated, global);
  b.update(estimated.value(), global);
  // Anthropometric ratios are no calibration: each landmark within 10 cm, on average 6 cm.
  double sum = 0.0;
  for (std::size_t i = 0; i < calibrated.points.size(); ++i) {
    const float d = glm::distance(a.point_pos_world_m[i], b.point_pos_world_m[i]);
    QVERIFY2(d < 0.10f,
             qPrintable(QString("%1 is %2 m off").arg(calibrated.points[i].name.c_str()).arg(d)));
    sum += d;
  }
  QVERIFY(sum / static_cast<double>(calibrated.points.size()) < 0.06);
}

void TestBodyModel::effectors_skip_their_own_limb() {
  EGOREACH_REQUIRE_MOCAP();
  const BvhMotion motion = load_motion("source_animation-boca.bvh");
  const BodyModel body = load_calibrated_body(motion, "source_surface.csv");
  const EffectorShape& right_hand = body.effector(Effector::kRightHand);
  QCOMPARE(int(right_hand.elements.size()), body.element_count() - 2);
  for (int element : right_hand.elements) {
    if (body.is_triangle(element))
      continue;
    const HumanoidJoint role = body.element_role(element);
    QVERIFY(role != HumanoidJoint::kRightUpperArm && role != HumanoidJoint::kRightLowerArm);
  }
}

void TestBodyModel::surface_state_matches_the_full_state() {
  // The per-frame pipeline's lean state (no stored frames) has the same surface as the
  // full one and computes the same capsule frames on demand; capsule frames are
  // right-handed orthonormal frames along the axis.
  EGOREACH_REQUIRE_MOCAP();
  const BvhMotion motion = load_motion("source_animation-boca.bvh");
  const BodyModel body = load_calibrated_body(motion, "source_surface.csv");
  const std::vector<RigidTransform> global = global_transforms_at(motion, 400);
  BodyState full(body);
  BodyState lean(body, BodyState::Detail::kSurface);
  full.update(body, global);
  lean.update(body, global);
  QVERIFY(full.has_frames());
  QVERIFY(!lean.has_frames());
  QVERIFY(lean.triangle_frames.empty());
  QCOMPARE(lean.point_pos_world_m, full.point_pos_world_m);
  for (int t = 0; t < static_cast<int>(body.triangles.size()); ++t) {
    QCOMPARE(lean.triangle_batch.normal(t), full.triangle_batch.normal(t));
    QVERIFY(glm::distance(full.triangle_frames[t][2], full.triangle_batch.normal(t)) < 1e-6f);
    const auto& idx = body.triangles[t].points;
    const glm::vec3 cross =
        glm::cross(full.point_pos_world_m[idx[1]] - full.point_pos_world_m[idx[0]],
                   full.point_pos_world_m[idx[2]] - full.point_pos_world_m[idx[0]]);
    QVERIFY(glm::distance(glm::normalize(cross), full.triangle_batch.normal(t)) < 1e-5f);
  }
  for (int c = 0; c < static_cast<int>(body.capsules.size()); ++c) {
    const glm::mat3 frame = lean.capsule_frame(c);
    QCOMPARE(frame, full.capsule_frame(c));
    const glm::vec3 axis =
        glm::normalize(lean.capsule_end_world_m[c] - lean.capsule_start_world_m[c]);
    QVERIFY(glm::distance(frame[1], axis) < 1e-5f);
    for (int i = 0; i < 3; ++i) {
      QVERIFY(std::abs(glm::length(frame[i]) - 1.0f) < 1e-5f);
      QVERIFY(std::abs(glm::dot(frame[i], frame[(i + 1) % 3])) < 1e-5f);
    }
    QVERIFY(glm::dot(glm::cross(frame[0], frame[1]), frame[2]) > 0.999f);
  }
}

QTEST_APPLESS_MAIN(TestBodyModel)
#include "test_body_model.moc"
