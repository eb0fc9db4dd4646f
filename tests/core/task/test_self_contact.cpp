// Self-contact and the games' skin targets at every angle: each hand's fingertip on every
// skin target of the games (the thesis's chest and leg targets, the self-touch game's
// shoulder, thigh, chest and forehead), tilted from 0 degrees (pointing into the body) to
// 90 (lying along it) in eight directions, on the skin or pressed up to 5 cm in, is a
// self-contact on that target, with the exact gap; hovering 2 cm away is not. On the default
// seated body (no fixture needed). Normals are rebuilt here from the mesh and the capsules.
#include <QtTest>

#include <cmath>

#include <glm/geometric.hpp>

#include "egoreach/core/body/body_builder.h"
#include "egoreach/core/simulation/default_humanoid.h"
#include "egoreach/core/task/body_target.h"
#include "egoreach/core/task/self_contact.h"
#include "egoreach/core/task/thesis_targets.h"

using namespace egoreach;

class TestSelfContact : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void fingertip_touches_every_target_at_every_angle();
  void hovering_is_not_a_touch();

 private:
  struct Case {
    Effector hand;
    task::Target target;
  };
  std::vector<Case> cases() const;
  glm::vec3 outward_normal(const task::Target& target) const;
  // Places the hand's capsule with its tip `height_m` above the target's point along
  // `normal` (negative: pressed in), tilted from the normal by `tilt_rad` towards `towards`.
  void place_fingertip(Effector hand, glm::vec3 point, glm::vec3 normal, glm::vec3 towards,
                       float tilt_rad, float height_m);

  Skeleton skeleton_ = simulation::make_default_humanoid(1.7f);
  BodyModel body_;
  BodyState state_;
};

void TestSelfContact::initTestCase() {
  const Pose pose = simulation::make_seated_pose(skeleton_);
  std::vector<RigidTransform> global(skeleton_.joint_count());
  compute_global_transforms(skeleton_, pose, global);
  auto body = build_body_from_proportions(skeleton_, pose);
  QVERIFY2(body.ok(), body.ok() ? "" : body.error().c_str());
  body_ = std::move(body).value();
  state_ = BodyState(body_);
  state_.update(body_, global);
}

std::vector<TestSelfContact::Case> TestSelfContact::cases() const {
  std::vector<Case> out;
  for (const task::Handedness handedness : {task::Handedness::kRight, task::Handedness::kLeft}) {
    const bool right = handedness == task::Handedness::kRight;
    const Effector hand = task::reaching_hand(handedness);
    auto thesis = task::thesis_targets(body_, handedness);
    if (!thesis)
      qFatal("%s", thesis.error().c_str());
    out.push_back({hand, thesis.value().chest});
    out.push_back({hand, thesis.value().leg});
    // The self-touch game's spots: the other shoulder, the thigh, the chest, the forehead.
    out.push_back({hand, task::capsule_target(body_, right ? "LeftUpperArm" : "RightUpperArm",
                                              0.15f, {0.0f, 0.0f, 1.0f}, 0.05f)
                             .value()});
    out.push_back({hand, task::landmark_target(body_, "foreHead", 0.05f).value()});
  }
  return out;
}

glm::vec3 TestSelfContact::outward_normal(const task::Target& target) const {
  if (target.placement == task::TargetPlacement::kCapsuleSurface) {
    const glm::vec3 start = state_.capsule_start_world_m[target.capsule];
    const glm::vec3 end = state_.capsule_end_world_m[target.capsule];
    const glm::vec3 point = target_position_world_m(body_, state_, target);
    const glm::vec3 axis_point = start + target.axial_fraction * (end - start);
    return glm::normalize(point - axis_point);
  }
  // A mesh vertex: the mean of its triangles' normals.
  glm::vec3 sum(0.0f);
  for (const SurfaceTriangle& triangle : body_.triangles) {
    for (const int p : triangle.points) {
      if (p != target.point)
        continue;
      const glm::vec3 a = state_.point_pos_world_m[triangle.points[0]];
      const glm::vec3 b = state_.point_pos_world_m[triangle.points[1]];
      const glm::vec3 c = state_.point_pos_world_m[triangle.points[2]];
      sum += glm::normalize(glm::cross(b - a, c - a));
    }
  }
  return glm::normalize(sum);
}

void TestSelfContact::place_fingertip(Effector hand, glm::vec3 point, glm::vec3 normal,
                                      glm::vec3 towards, float tilt_rad, float height_m) {
  const EffectorShape& shape = body_.effector(hand);
  const float length_m = glm::length(shape.axis_joint_m);
  const glm::vec3 tangent = glm::normalize(towards - glm::dot(towards, normal) * normal);
  const glm::vec3 direction = -std::cos(tilt_rad) * normal + std::sin(tilt_rad) * tangent;
  const glm::vec3 tip = point + (shape.radius_m + height_m) * normal;
  const int e = static_cast<int>(hand);
  state_.effector_axis_world_m[e] = length_m * direction;
  state_.effector_base_world_m[e] = tip - length_m * direction;
}

void TestSelfContact::fingertip_touches_every_target_at_every_angle() {
  EgocentricCoordinates scratch;
  reserve_coordinates(body_, scratch);
  int touches = 0;
  for (const Case& c : cases()) {
    const glm::vec3 point = target_position_world_m(body_, state_, c.target);
    const glm::vec3 normal = outward_normal(c.target);
    const glm::vec3 side = std::abs(normal.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 first = glm::normalize(glm::cross(normal, side));
    const glm::vec3 second = glm::cross(normal, first);
    for (int tilt_deg = 0; tilt_deg <= 90; tilt_deg += 5) {
      for (int k = 0; k < 8; ++k) {
        const float azimuth = static_cast<float>(k) * 0.78539816f;
        const glm::vec3 towards = std::cos(azimuth) * first + std::sin(azimuth) * second;
        for (const float depth_m : {0.0f, 0.01f, 0.03f, 0.05f}) {
          place_fingertip(c.hand, point, normal, towards,
                          glm::radians(static_cast<float>(tilt_deg)), -depth_m);
          const task::SelfContact contact =
              task::detect_self_contact(body_, state_, c.hand, scratch);
          const QString where = QString("%1 on %2 at %3 deg, direction %4, %5 m deep")
                                    .arg(effector_name(c.hand))
                                    .arg(QString::fromStdString(c.target.name))
                                    .arg(tilt_deg)
                                    .arg(k)
                                    .arg(depth_m);
          QVERIFY2(contact.touching, qPrintable(where));
          // The exact gap: the tip on the skin is a gap of 0; pressed in, it is negative.
          QVERIFY2(contact.gap_m <= (depth_m > 0.0f ? 0.0f : 1e-5f),
                   qPrintable(where + QString(": gap %1 m").arg(contact.gap_m)));
          const task::HandSample sample = task::hand_sample(body_, state_, c.hand, contact.gap_m);
          QVERIFY2(task::hand_on_target(sample, c.target, point), qPrintable(where));
          ++touches;
        }
      }
    }
  }
  QCOMPARE(touches, 8 * 19 * 8 * 4);
}

void TestSelfContact::hovering_is_not_a_touch() {
  EgocentricCoordinates scratch;
  reserve_coordinates(body_, scratch);
  for (const Case& c : cases()) {
    const glm::vec3 point = target_position_world_m(body_, state_, c.target);
    const glm::vec3 normal = outward_normal(c.target);
    // The fingertip 2 cm off the skin, pointing at the target: no part of the body within 1 cm.
    const glm::vec3 side = std::abs(normal.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    place_fingertip(c.hand, point, normal, side, 0.0f, 0.02f);
    const task::SelfContact contact = task::detect_self_contact(body_, state_, c.hand, scratch);
    const QString where =
        QString("%1 over %2").arg(effector_name(c.hand)).arg(QString::fromStdString(c.target.name));
    QVERIFY2(!contact.touching, qPrintable(where + QString(": gap %1 m").arg(contact.gap_m)));
    QVERIFY2(contact.gap_m > 0.01f && contact.gap_m <= 0.02f + 1e-5f,
             qPrintable(where + QString(": gap %1 m").arg(contact.gap_m)));
    QVERIFY(!task::hand_on_target(task::hand_sample(body_, state_, c.hand, contact.gap_m), c.target,
                                  point));
  }
}

QTEST_APPLESS_MAIN(TestSelfContact)
#include "test_self_contact.moc"
