// The reachable-sphere fade law (reach_limit.h) and the clamp into the avatar's sphere.
#include <QtTest>

#include <random>

#include <glm/geometric.hpp>

#include "egoreach/core/distortion/reach_limit.h"

using namespace egoreach;

class TestReachLimit : public QObject {
  Q_OBJECT
 private slots:
  void weight_is_one_inside_and_zero_at_boundary();
  void weight_matches_smoothstep_by_hand();
  void weight_is_continuous_monotonic_and_c1();
  void band_fraction_is_honoured();
  void degenerate_arm_length_gives_identity();
  void goal_blends_by_weight();
  void clamped_goal_never_leaves_avatar_sphere();
  void retargeted_fade_follows_the_patient();
};

namespace {
constexpr float kArmM = 0.6f;
}

void TestReachLimit::weight_is_one_inside_and_zero_at_boundary() {
  const ReachLimit limit;  // band 15 %: r0 = 0.85 * 0.6 = 0.51 m
  QCOMPARE(reach_fade_weight(limit, 0.0f, kArmM), 1.0f);
  QCOMPARE(reach_fade_weight(limit, 0.3f, kArmM), 1.0f);
  QCOMPARE(reach_fade_weight(limit, 0.509f, kArmM), 1.0f);
  QCOMPARE(reach_fade_weight(limit, kArmM, kArmM), 0.0f);
  QCOMPARE(reach_fade_weight(limit, 0.7f, kArmM), 0.0f);
  QCOMPARE(reach_fade_weight(limit, 5.0f, kArmM), 0.0f);
}

void TestReachLimit::weight_matches_smoothstep_by_hand() {
  const ReachLimit limit;
  // Band [0.51, 0.6], width 0.09. Mid-band r = 0.555: t = 0.5, w = 0.25 * 2 = 0.5.
  QVERIFY(std::abs(reach_fade_weight(limit, 0.555f, kArmM) - 0.5f) < 1e-5f);
  // r = 0.5775 (t = 0.25): w = 0.0625 * 2.5 = 0.15625.
  QVERIFY(std::abs(reach_fade_weight(limit, 0.5775f, kArmM) - 0.15625f) < 1e-5f);
  // r = 0.5325 (t = 0.75): w = 0.5625 * 1.5 = 0.84375.
  QVERIFY(std::abs(reach_fade_weight(limit, 0.5325f, kArmM) - 0.84375f) < 1e-5f);
}

void TestReachLimit::weight_is_continuous_monotonic_and_c1() {
  const ReachLimit limit;
  const int n = 20000;
  float previous = reach_fade_weight(limit, 0.0f, kArmM);
  for (int i = 1; i <= n; ++i) {
    const float r = 0.8f * static_cast<float>(i) / n;  // 0 .. 0.8 m, step 40 um
    const float w = reach_fade_weight(limit, r, kArmM);
    QVERIFY(w >= 0.0f && w <= 1.0f);
    QVERIFY(w <= previous);  // monotonic (non-increasing)
    // Continuity: the largest slope of smoothstep is 1.5 / band = 16.7 per metre, so one
    // 40 um step changes w by at most 6.7e-4.
    QVERIFY(previous - w < 7e-4f);
    previous = w;
  }
  // C1 at the band edges: the one-sided numeric slopes on both sides converge to each
  // other as h shrinks. The smoothstep's one-sided slope h from an edge is about
  // 3 h / band^2 (0.37 per metre at h = 1 mm, 0.037 at 0.1 mm); a C0-only law such as a
  // linear ramp would show a jump of 1 / band = 11.1 per metre at every h.
  const auto slope_jump = [&](float edge, float step) {
    const float left =
        (reach_fade_weight(limit, edge, kArmM) - reach_fade_weight(limit, edge - step, kArmM)) /
        step;
    const float right =
        (reach_fade_weight(limit, edge + step, kArmM) - reach_fade_weight(limit, edge, kArmM)) /
        step;
    return std::abs(left - right);
  };
  for (float edge : {0.51f, kArmM}) {
    const float coarse = slope_jump(edge, 1e-3f);
    const float fine = slope_jump(edge, 1e-4f);
    QVERIFY2(std::abs(coarse - 0.37f) < 0.03f, qPrintable(QString::number(coarse)));
    QVERIFY2(fine < 0.06f, qPrintable(QString::number(fine)));
  }
  const float h = 1e-3f;
  // Inside the band the slope is the analytic one: w'(t) = 6 t (1 - t), dt/dr = -1 / band.
  const float r_mid = 0.555f;
  const float slope =
      (reach_fade_weight(limit, r_mid + h, kArmM) - reach_fade_weight(limit, r_mid - h, kArmM)) /
      (2.0f * h);
  QVERIFY(std::abs(slope - (-1.5f / 0.09f)) < 0.05f);
}

void TestReachLimit::band_fraction_is_honoured() {
  ReachLimit limit;
  limit.fade_band_fraction = 0.5f;  // band [0.3, 0.6]
  QCOMPARE(reach_fade_weight(limit, 0.3f, kArmM), 1.0f);
  QVERIFY(std::abs(reach_fade_weight(limit, 0.45f, kArmM) - 0.5f) < 1e-5f);
  QVERIFY(reach_fade_weight(limit, 0.35f, kArmM) < 1.0f);
}

void TestReachLimit::degenerate_arm_length_gives_identity() {
  const ReachLimit limit;
  QCOMPARE(reach_fade_weight(limit, 0.0f, 0.0f), 0.0f);
  QCOMPARE(reach_fade_weight(limit, 0.1f, -1.0f), 0.0f);
}

void TestReachLimit::goal_blends_by_weight() {
  const ReachLimit limit;
  const ReachSphere sphere{{0.0f, 1.4f, 0.0f}, kArmM};
  const glm::vec3 distorted(0.2f, 1.4f, -0.2f);
  // Real hand 0.3 m from the shoulder: w = 1, the distorted goal passes untouched.
  const glm::vec3 near_hand(0.0f, 1.4f, -0.3f);
  QVERIFY(glm::distance(limit_goal_to_reach(limit, sphere, near_hand, distorted), distorted) <
          1e-6f);
  // Real hand 0.555 m away: w = 0.5, the goal is the midpoint.
  const glm::vec3 mid_hand(0.0f, 1.4f, -0.555f);
  const glm::vec3 expected = 0.5f * (mid_hand + distorted);
  QVERIFY(glm::distance(limit_goal_to_reach(limit, sphere, mid_hand, distorted), expected) < 1e-5f);
  // Real hand at full extension: the virtual hand is the real one.
  const glm::vec3 far_hand(0.0f, 1.4f, -0.6f);
  QVERIFY(glm::distance(limit_goal_to_reach(limit, sphere, far_hand, glm::vec3(3.0f)), far_hand) <
          1e-6f);
}

void TestReachLimit::clamped_goal_never_leaves_avatar_sphere() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.5f, 1.5f);
  std::uniform_real_distribution<float> radius(0.3f, 0.9f);
  const ReachLimit limit;
  int clamped = 0;
  for (int i = 0; i < 5000; ++i) {
    ReachGoal goal;
    goal.patient = {{u(rng), u(rng), u(rng)}, radius(rng)};
    goal.patient_hand_world_m =
        goal.patient.centre_world_m + glm::vec3(u(rng), u(rng), u(rng)) * 0.4f;
    goal.avatar = {{u(rng), u(rng), u(rng)}, radius(rng)};
    goal.undistorted_goal_world_m = goal.avatar.centre_world_m + glm::vec3(u(rng), u(rng), u(rng));
    goal.distorted_goal_world_m = goal.avatar.centre_world_m + glm::vec3(u(rng), u(rng), u(rng));
    const glm::vec3 out = limit_goal_to_reach(limit, goal);
    const float from_centre = glm::distance(out, goal.avatar.centre_world_m);
    QVERIFY(from_centre <= goal.avatar.radius_m * (1.0f + 1e-6f));
    // A goal is moved only when it was outside; then it lands on the sphere, along the
    // same ray from the centre.
    const float w = reach_fade_weight(
        limit, glm::distance(goal.patient_hand_world_m, goal.patient.centre_world_m),
        goal.patient.radius_m);
    const glm::vec3 blended = goal.undistorted_goal_world_m +
                              w * (goal.distorted_goal_world_m - goal.undistorted_goal_world_m);
    const glm::vec3 blended_dir = blended - goal.avatar.centre_world_m;
    if (glm::length(blended_dir) > goal.avatar.radius_m) {
      ++clamped;
      QVERIFY(std::abs(from_centre - goal.avatar.radius_m) < 1e-5f);
      QVERIFY(glm::dot(glm::normalize(out - goal.avatar.centre_world_m),
                       glm::normalize(blended_dir)) > 1.0f - 1e-5f);
    } else {
      QVERIFY(glm::distance(out, blended) < 1e-6f);
    }
  }
  QVERIFY(clamped > 100);  // the sample exercised the clamp
}

void TestReachLimit::retargeted_fade_follows_the_patient() {
  // A patient with a 0.6 m arm drives a child avatar with a 0.4 m arm. The patient's hand
  // at full extension switches the distortion off even though the avatar's goals are
  // well inside the avatar's sphere.
  const ReachLimit limit;
  ReachGoal goal;
  goal.patient = {{0.0f, 1.4f, 0.0f}, 0.6f};
  goal.patient_hand_world_m = {0.0f, 1.4f, -0.6f};
  goal.avatar = {{5.0f, 1.0f, 0.0f}, 0.4f};
  goal.undistorted_goal_world_m = {5.0f, 1.0f, -0.2f};
  goal.distorted_goal_world_m = {5.0f, 1.0f, -0.3f};
  QVERIFY(glm::distance(limit_goal_to_reach(limit, goal), goal.undistorted_goal_world_m) < 1e-6f);
  // Patient hand relaxed: full distortion on the avatar.
  goal.patient_hand_world_m = {0.0f, 1.4f, -0.2f};
  QVERIFY(glm::distance(limit_goal_to_reach(limit, goal), goal.distorted_goal_world_m) < 1e-6f);
  // A distorted goal beyond the avatar's reach is pulled onto its sphere.
  goal.distorted_goal_world_m = {5.0f, 1.0f, -0.9f};
  QVERIFY(glm::distance(limit_goal_to_reach(limit, goal), glm::vec3(5.0f, 1.0f, -0.4f)) < 1e-6f);
}

QTEST_APPLESS_MAIN(TestReachLimit)
#include "test_reach_limit.moc"
