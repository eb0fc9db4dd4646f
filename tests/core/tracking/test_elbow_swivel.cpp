// The elbow's swivel rule: the chosen elbow lies on the circle the bones allow and its cost
// is the circle's minimum (against a brute-force sweep of 36,000 directions over random arms,
// hands and previous directions); a hand in line with a known forearm gives that forearm's
// elbow back; a wrist bent towards the palm is preferred to one bent sideways; the medial
// limit keeps the elbow out of the trunk; the continuity term holds a tie.
#include <QtTest>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "egoreach/core/tracking/elbow_swivel.h"

using namespace egoreach::tracking;

class TestElbowSwivel : public QObject {
  Q_OBJECT
 private slots:
  void choice_is_the_minimum_on_the_circle();
  void hand_in_line_gives_its_forearm_back();
  void flexion_is_cheaper_than_deviation();
  void medial_limit_keeps_the_elbow_out();
  void continuity_breaks_ties();
  void out_of_reach_wrist_uses_the_straight_arm();
};

namespace {

glm::vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<float> n(0.0f, 1.0f);
  return glm::normalize(glm::vec3(n(rng), n(rng), n(rng)) + 1e-4f);
}

// A right arm: shoulder at the origin, the body's left +X (medial), down -Y.
SwivelInput arm_towards(glm::vec3 wrist_m) {
  SwivelInput in;
  in.shoulder_m = glm::vec3(0.0f);
  in.wrist_m = wrist_m;
  in.upper_m = 0.29f;
  in.lower_m = 0.25f;
  in.down = {0.0f, -1.0f, 0.0f};
  in.medial = {1.0f, 0.0f, 0.0f};
  return in;
}

// The hand's axes with distal along `forearm` and radial as close to `radial_hint` as allows,
// as a right hand (palmar = radial x distal).
void set_hand(SwivelInput& in, glm::vec3 distal, glm::vec3 radial_hint) {
  in.hand_distal = glm::normalize(distal);
  in.hand_radial =
      glm::normalize(radial_hint - glm::dot(radial_hint, in.hand_distal) * in.hand_distal);
  in.hand_palmar = glm::cross(in.hand_radial, in.hand_distal);
}

// The circle as the rule defines it, in double, independently of the code under test.
struct Circle {
  glm::dvec3 centre, axis, a, b;
  double radius;
};
Circle circle_of(const SwivelInput& in) {
  const glm::dvec3 span = glm::dvec3(in.wrist_m) - glm::dvec3(in.shoulder_m);
  const double d = std::clamp(glm::length(span), std::abs(double(in.upper_m) - in.lower_m),
                              double(in.upper_m) + in.lower_m);
  Circle c;
  c.axis = glm::normalize(span);
  const double cos_root =
      (in.upper_m * double(in.upper_m) + d * d - in.lower_m * double(in.lower_m)) /
      (2.0 * in.upper_m * d);
  c.centre = glm::dvec3(in.shoulder_m) + in.upper_m * cos_root * c.axis;
  c.radius = in.upper_m * std::sqrt(std::max(0.0, 1.0 - cos_root * cos_root));
  const glm::dvec3 helper = std::abs(c.axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  c.a = glm::normalize(glm::cross(c.axis, helper));
  c.b = glm::cross(c.axis, c.a);
  return c;
}

float brute_force_minimum(const SwivelInput& in, const SwivelParams& params, int steps) {
  const Circle c = circle_of(in);
  float best = INFINITY;
  for (int i = 0; i < steps; ++i) {
    const double angle = 2.0 * M_PI * i / steps;
    const glm::vec3 direction(std::cos(angle) * c.a + std::sin(angle) * c.b);
    best = std::min(best, elbow_swivel_cost(in, params, direction));
  }
  return best;
}

}  // namespace

void TestElbowSwivel::choice_is_the_minimum_on_the_circle() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> reach(0.1f, 0.6f);
  for (int trial = 0; trial < 300; ++trial) {
    SwivelInput in = arm_towards(random_unit(rng) * reach(rng));
    set_hand(in, random_unit(rng), random_unit(rng));
    if (trial % 2 == 0)
      in.previous_direction =
          glm::normalize(glm::cross(glm::normalize(in.wrist_m), random_unit(rng)));
    const SwivelParams params;
    const SwivelChoice choice = choose_elbow_swivel(in, params);
    // On the circle: the bone lengths from the shoulder and the (reachable) wrist.
    const Circle c = circle_of(in);
    const glm::dvec3 elbow(choice.elbow_m);
    QVERIFY(std::abs(glm::length(elbow - glm::dvec3(in.shoulder_m)) - in.upper_m) < 2e-6);
    QVERIFY(std::abs(glm::dot(glm::dvec3(choice.direction), c.axis)) < 1e-5);
    QVERIFY(std::abs(glm::length(choice.direction) - 1.0f) < 1e-5f);
    const double off_m = glm::length(elbow - (c.centre + c.radius * glm::dvec3(choice.direction)));
    QVERIFY2(off_m < 2e-6,
             qPrintable(QString("trial %1: %2 m off the circle").arg(trial).arg(off_m)));
    // Its cost is the circle's minimum, found by sweeping 36,000 directions.
    QCOMPARE(choice.cost, elbow_swivel_cost(in, params, choice.direction));
    const float reference = brute_force_minimum(in, params, 36000);
    QVERIFY2(choice.cost <= reference + 1e-5f * (1.0f + reference),
             qPrintable(QString("trial %1: %2 > %3").arg(trial).arg(choice.cost).arg(reference)));
  }
}

void TestElbowSwivel::hand_in_line_gives_its_forearm_back() {
  // Elbows placed anywhere allowed (not medial, not above the limit): a hand aligned with the
  // forearm, with only the wrist terms, recovers the elbow within 0.1 mm.
  SwivelParams wrist_only;
  wrist_only.gravity_weight = 0.0f;
  wrist_only.continuity_weight = 0.0f;
  std::mt19937 rng(8);
  int checked = 0;
  for (int trial = 0; trial < 400 && checked < 150; ++trial) {
    const glm::vec3 upper_dir = random_unit(rng);
    const glm::vec3 elbow_m = 0.29f * upper_dir;
    const glm::vec3 forearm_dir = random_unit(rng);
    const glm::vec3 wrist_m = elbow_m + 0.25f * forearm_dir;
    SwivelInput in = arm_towards(wrist_m);
    set_hand(in, forearm_dir, random_unit(rng));
    const Circle c = circle_of(in);
    const glm::dvec3 true_dir = glm::normalize(glm::dvec3(elbow_m) - c.centre);
    if (c.radius < 0.03 || glm::dot(glm::vec3(true_dir), in.medial) > 0.3f ||
        -glm::dot(glm::vec3(true_dir), in.down) > 0.45f) {
      continue;
    }
    ++checked;
    const SwivelChoice choice = choose_elbow_swivel(in, wrist_only);
    QVERIFY2(glm::distance(choice.elbow_m, elbow_m) < 1e-4f,
             qPrintable(
                 QString("trial %1: %2 m").arg(trial).arg(glm::distance(choice.elbow_m, elbow_m))));
  }
  QVERIFY(checked == 150);
}

void TestElbowSwivel::flexion_is_cheaper_than_deviation() {
  // Two elbows at the same angle from the hand's axis: towards the palm and towards the
  // thumb. The palm side (flexion) costs less.
  SwivelInput in = arm_towards({0.0f, -0.2f, 0.4f});
  const glm::vec3 axis = glm::normalize(in.wrist_m);
  set_hand(in, {0.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 0.0f});
  const glm::vec3 to_palm = glm::normalize(in.hand_palmar - glm::dot(in.hand_palmar, axis) * axis);
  const glm::vec3 to_thumb = glm::normalize(in.hand_radial - glm::dot(in.hand_radial, axis) * axis);
  SwivelParams params;
  params.medial_weight = params.up_weight = params.gravity_weight = 0.0f;
  // An elbow on the palm's side puts the forearm on the back of the hand's axis: the wrist
  // is flexed (or extended), not deviated.
  QVERIFY(elbow_swivel_cost(in, params, -to_palm) < elbow_swivel_cost(in, params, -to_thumb));
}

void TestElbowSwivel::medial_limit_keeps_the_elbow_out() {
  // A hand whose comfortable forearm would need the elbow pointing into the trunk: the
  // rule keeps the swivel within the medial limit.
  std::mt19937 rng(21);
  const SwivelParams params;
  for (int trial = 0; trial < 200; ++trial) {
    SwivelInput in = arm_towards(glm::vec3(0.05f, -0.15f, 0.35f) + 0.05f * random_unit(rng));
    const glm::vec3 axis = glm::normalize(in.wrist_m);
    const glm::vec3 medial_perp = glm::normalize(in.medial - glm::dot(in.medial, axis) * axis);
    // The forearm of a medial elbow, and a hand along it.
    const Circle c = circle_of(in);
    const glm::vec3 medial_elbow(c.centre + c.radius * glm::dvec3(medial_perp));
    set_hand(in, in.wrist_m - medial_elbow, random_unit(rng));
    const SwivelChoice choice = choose_elbow_swivel(in, params);
    QVERIFY2(
        glm::dot(choice.direction, in.medial) < std::sin(params.medial_limit_rad) + 0.08f,
        qPrintable(QString("trial %1: %2").arg(trial).arg(glm::dot(choice.direction, in.medial))));
  }
}

void TestElbowSwivel::continuity_breaks_ties() {
  // The arm straight ahead and the hand pointing along the axis: every swivel gives the same
  // forearm direction to first order, and only gravity and continuity differ. Without a
  // previous direction the elbow hangs; with one, it stays near it.
  SwivelInput in = arm_towards({0.0f, 0.0f, 0.53f});
  set_hand(in, {0.0f, 0.0f, 1.0f}, {0.0f, 1.0f, 0.0f});
  SwivelParams params;
  params.sigma_deviation_rad = params.sigma_flexion_rad = 1.5f;
  const SwivelChoice hanging = choose_elbow_swivel(in, params);
  QVERIFY(glm::dot(hanging.direction, glm::vec3(0, -1, 0)) > 0.99f);
  in.previous_direction = glm::normalize(glm::vec3(-1.0f, -0.2f, 0.0f));
  const SwivelChoice held = choose_elbow_swivel(in, params);
  QVERIFY(glm::dot(held.direction, in.previous_direction) > 0.9f);
}

void TestElbowSwivel::out_of_reach_wrist_uses_the_straight_arm() {
  SwivelInput in = arm_towards({0.0f, -0.3f, 0.9f});
  set_hand(in, in.wrist_m, {1.0f, 0.0f, 0.0f});
  const SwivelChoice choice = choose_elbow_swivel(in, {});
  const glm::vec3 axis = glm::normalize(in.wrist_m);
  QVERIFY(glm::distance(choice.elbow_m, 0.29f * axis) < 1e-5f);
}

QTEST_APPLESS_MAIN(TestElbowSwivel)
#include "test_elbow_swivel.moc"
