// The analytic two-bone IK: exact reach and bone lengths, unreachable goals, a swivel
// without the flip of a fixed reference, hints, and the parallel transport it relies on.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "egoreach/core/ik/limb_ik.h"

using namespace egoreach;

class TestLimbIk : public QObject {
  Q_OBJECT
 private slots:
  void random_reachable_goals_are_met_exactly();
  void far_goal_extends_limb_towards_it();
  void near_goal_folds_limb_towards_it();
  void goal_on_root_is_handled();
  void sweep_over_shoulder_has_no_flip();
  void loop_rotates_reference_by_enclosed_solid_angle();
  void hint_sets_half_plane_and_is_remembered();
  void hint_on_axis_is_ignored();
  void reset_restarts_from_reference();
};

namespace {

std::mt19937 rng(2024);

glm::vec3 random_unit() {
  std::normal_distribution<float> n(0.0f, 1.0f);
  glm::vec3 v;
  do {
    v = {n(rng), n(rng), n(rng)};
  } while (glm::length(v) < 1e-3f);
  return glm::normalize(v);
}

float uniform(float lo, float hi) {
  return std::uniform_real_distribution<float>(lo, hi)(rng);
}

void verify_bone_lengths(const LimbIkGoal& goal, const LimbIkSolution& s) {
  QVERIFY(std::abs(glm::distance(s.mid_pos_m, goal.root_pos_m) - goal.upper_length_m) < 1e-5f);
  QVERIFY(std::abs(glm::distance(s.end_pos_m, s.mid_pos_m) - goal.lower_length_m) < 1e-5f);
}

// The unit component of v perpendicular to unit u (test-side reference).
glm::vec3 perpendicular_unit(glm::vec3 v, glm::vec3 u) {
  return glm::normalize(v - glm::dot(v, u) * u);
}

}  // namespace

void TestLimbIk::random_reachable_goals_are_met_exactly() {
  LimbIkSolver solver;
  for (int i = 0; i < 5000; ++i) {
    LimbIkGoal goal;
    goal.root_pos_m = {uniform(-1.0f, 1.0f), uniform(0.5f, 1.8f), uniform(-1.0f, 1.0f)};
    goal.upper_length_m = uniform(0.15f, 0.45f);
    goal.lower_length_m = uniform(0.15f, 0.45f);
    const float lo = std::abs(goal.upper_length_m - goal.lower_length_m) + 1e-4f;
    const float hi = goal.upper_length_m + goal.lower_length_m - 1e-4f;
    goal.goal_pos_m = goal.root_pos_m + random_unit() * uniform(lo, hi);
    if (i % 2 == 0) {
      goal.swivel_hint_pos_m = goal.root_pos_m + random_unit() * 0.3f;
    }
    const LimbIkSolution s = solver.solve(goal);
    QVERIFY(s.reached);
    QVERIFY(s.miss_distance_m < 1e-5f);
    QVERIFY(glm::distance(s.end_pos_m, goal.goal_pos_m) < 1e-5f);
    verify_bone_lengths(goal, s);
  }
  // The extreme shells themselves are reached (within the tolerance).
  LimbIkGoal straight{{0.0f, 0.0f, 0.0f}, 0.3f, 0.25f, {0.55f, 0.0f, 0.0f}, std::nullopt};
  QVERIFY(solver.solve(straight).reached);
}

void TestLimbIk::far_goal_extends_limb_towards_it() {
  LimbIkSolver solver;
  const glm::vec3 root(0.1f, 1.4f, 0.0f);
  const glm::vec3 dir = glm::normalize(glm::vec3(1.0f, -0.5f, -2.0f));
  // 0.3 + 0.25 = 0.55 m of arm for a goal 0.75 m away: 0.2 m short.
  const LimbIkGoal goal{root, 0.3f, 0.25f, root + 0.75f * dir, root + glm::vec3(0, -1, 0)};
  const LimbIkSolution s = solver.solve(goal);
  QVERIFY(!s.reached);
  QVERIFY(std::abs(s.miss_distance_m - 0.2f) < 1e-5f);
  QVERIFY(glm::distance(s.end_pos_m, root + 0.55f * dir) < 1e-5f);
  QVERIFY(glm::distance(s.mid_pos_m, root + 0.3f * dir) < 1e-5f);  // straight
  QVERIFY(std::abs(glm::distance(s.end_pos_m, goal.goal_pos_m) - s.miss_distance_m) < 1e-5f);
}

void TestLimbIk::near_goal_folds_limb_towards_it() {
  LimbIkSolver solver;
  const glm::vec3 root(0.0f, 1.0f, 0.0f);
  const glm::vec3 dir = glm::normalize(glm::vec3(0.0f, 1.0f, 1.0f));
  // Upper 0.3, lower 0.2: the wrist cannot come closer than 0.1 m. Goal at 0.04 m: the
  // limb folds along the axis, elbow beyond the goal, wrist 0.1 m out, 0.06 m short.
  LimbIkGoal goal{root, 0.3f, 0.2f, root + 0.04f * dir, std::nullopt};
  LimbIkSolution s = solver.solve(goal);
  QVERIFY(!s.reached);
  QVERIFY(std::abs(s.miss_distance_m - 0.06f) < 1e-5f);
  QVERIFY(glm::distance(s.end_pos_m, root + 0.1f * dir) < 1e-5f);
  QVERIFY(glm::distance(s.mid_pos_m, root + 0.3f * dir) < 1e-5f);
  verify_bone_lengths(goal, s);
  // Upper 0.2, lower 0.3: the elbow points away from the goal, the forearm folds back.
  goal.upper_length_m = 0.2f;
  goal.lower_length_m = 0.3f;
  s = solver.solve(goal);
  QVERIFY(!s.reached);
  QVERIFY(std::abs(s.miss_distance_m - 0.06f) < 1e-5f);
  QVERIFY(glm::distance(s.end_pos_m, root + 0.1f * dir) < 1e-5f);
  QVERIFY(glm::distance(s.mid_pos_m, root - 0.2f * dir) < 1e-5f);
  verify_bone_lengths(goal, s);
}

void TestLimbIk::goal_on_root_is_handled() {
  LimbIkSolver solver;
  const glm::vec3 root(0.2f, 1.3f, -0.1f);
  // Equal bones: the wrist can touch the shoulder; elbow at a right angle from the last
  // axis, in the swivel direction.
  solver.solve({root, 0.3f, 0.3f, root + glm::vec3(0.0f, -0.4f, 0.0f), std::nullopt});
  const LimbIkGoal on_root{root, 0.3f, 0.3f, root, std::nullopt};
  LimbIkSolution s = solver.solve(on_root);
  QVERIFY(s.reached);
  QVERIFY(glm::distance(s.end_pos_m, root) < 1e-6f);
  verify_bone_lengths(on_root, s);
  QVERIFY(std::isfinite(s.mid_pos_m.x) && std::isfinite(s.mid_pos_m.y));
  // Unequal bones on a fresh solver (no previous axis): not reached, by |0.3 - 0.2|.
  LimbIkSolver fresh;
  const LimbIkGoal unequal{root, 0.3f, 0.2f, root, std::nullopt};
  s = fresh.solve(unequal);
  QVERIFY(!s.reached);
  QVERIFY(std::abs(s.miss_distance_m - 0.1f) < 1e-6f);
  verify_bone_lengths(unequal, s);
  QVERIFY(std::isfinite(s.end_pos_m.x) && std::isfinite(s.mid_pos_m.z));
}

namespace {

// Goal directions on a circle of angular radius 40 degrees around (sin 40, cos 40, 0): it
// passes straight over the shoulder (through +Y, "up") at phi = pi. Sampled at half-step
// offsets so no sample is exactly up (where the fixed reference is undefined).
glm::vec3 sweep_dir(int k, int steps) {
  const float a = glm::radians(40.0f);
  const glm::vec3 centre(std::sin(a), std::cos(a), 0.0f);
  const glm::vec3 e1(std::cos(a), -std::sin(a), 0.0f);
  const glm::vec3 e2(0.0f, 0.0f, 1.0f);
  const float phi =
      2.0f * std::numbers::pi_v<float> * (static_cast<float>(k) + 0.5f) / static_cast<float>(steps);
  return glm::normalize(std::cos(a) * centre +
                        std::sin(a) * (std::cos(phi) * e1 + std::sin(phi) * e2));
}

}  // namespace

void TestLimbIk::sweep_over_shoulder_has_no_flip() {
  const glm::vec3 root(0.0f);
  const float upper = 0.3f;
  const float lower = 0.25f;
  const float reach = 0.45f;
  const int steps = 720;
  // The elbow's offset from the axis, by the law of cosines:
  // cos a = (0.09 + 0.2025 - 0.0625) / (2 * 0.3 * 0.45) = 0.85 -> sin a = 0.5268,
  // radius of the elbow circle 0.3 * 0.5268 = 0.158 m.
  const float elbow_circle_m = upper * std::sqrt(1.0f - 0.85f * 0.85f);

  LimbIkSolver solver({0.0f, 0.0f, -1.0f});
  glm::vec3 previous_solver(0.0f);
  glm::vec3 previous_fixed(0.0f);
  float max_step_solver = 0.0f;
  float max_step_fixed = 0.0f;
  float max_goal_step = 0.0f;
  glm::vec3 previous_goal(0.0f);
  for (int k = 0; k <= steps; ++k) {
    const glm::vec3 u = sweep_dir(k % steps, steps);
    const LimbIkGoal goal{root, upper, lower, root + reach * u, std::nullopt};
    const LimbIkSolution s = solver.solve(goal);
    QVERIFY(s.reached);
    verify_bone_lengths(goal, s);
    // What a fixed "up" reference would give, computed here independently:
    // elbow = root + upper (cos a u + sin a n), n = unit(up - (up . u) u).
    const glm::vec3 n_fixed = perpendicular_unit({0.0f, 1.0f, 0.0f}, u);
    const glm::vec3 fixed = root + upper * (0.85f * u + std::sqrt(1.0f - 0.85f * 0.85f) * n_fixed);
    if (k > 0) {
      max_step_solver = std::max(max_step_solver, glm::distance(s.mid_pos_m, previous_solver));
      max_step_fixed = std::max(max_step_fixed, glm::distance(fixed, previous_fixed));
      max_goal_step = std::max(max_goal_step, glm::distance(goal.goal_pos_m, previous_goal));
    }
    previous_solver = s.mid_pos_m;
    previous_fixed = fixed;
    previous_goal = goal.goal_pos_m;
  }
  // The goal moves ~2.5 mm per step (0.45 m * 2 pi sin 40 / 720). The fixed reference
  // flips the elbow to the other side of its circle when the axis passes up: a jump of
  // nearly the circle's diameter (0.316 m).
  QVERIFY2(max_step_fixed > 1.5f * elbow_circle_m, qPrintable(QString::number(max_step_fixed)));
  // The carried reference moves the elbow no more than a few goal steps per frame.
  QVERIFY2(max_step_solver < 4.0f * max_goal_step,
           qPrintable(QString("%1 vs goal %2").arg(max_step_solver).arg(max_goal_step)));
  QVERIFY(max_step_solver < 0.01f);
}

void TestLimbIk::loop_rotates_reference_by_enclosed_solid_angle() {
  // Parallel transport around a closed loop on the sphere of directions rotates a tangent
  // vector by the enclosed solid angle (Gauss-Bonnet): a cap of angular radius 40 degrees
  // encloses 2 pi (1 - cos 40) = 1.4702 rad. A solver that merely re-projected a fixed
  // vector would come back unrotated; one with a twisting frame would show another angle.
  LimbIkSolver solver({0.0f, 0.0f, -1.0f});
  const int steps = 3600;
  const LimbIkGoal start{glm::vec3(0.0f), 0.3f, 0.25f, 0.45f * sweep_dir(0, steps), std::nullopt};
  (void)solver.solve(start);
  const glm::vec3 ref_before = solver.reference_dir();
  for (int k = 1; k <= steps; ++k) {
    (void)solver.solve(
        {glm::vec3(0.0f), 0.3f, 0.25f, 0.45f * sweep_dir(k % steps, steps), std::nullopt});
  }
  const glm::vec3 ref_after = solver.reference_dir();
  QVERIFY(std::abs(glm::dot(ref_after, sweep_dir(0, steps))) < 1e-5f);
  const float angle = std::acos(std::clamp(glm::dot(ref_before, ref_after), -1.0f, 1.0f));
  const float expected = 2.0f * std::numbers::pi_v<float> * (1.0f - std::cos(glm::radians(40.0f)));
  QVERIFY2(std::abs(angle - expected) < 0.01f, qPrintable(QString::number(angle)));
}

void TestLimbIk::hint_sets_half_plane_and_is_remembered() {
  LimbIkSolver solver;
  for (int i = 0; i < 2000; ++i) {
    LimbIkGoal goal;
    goal.root_pos_m = {uniform(-0.5f, 0.5f), 1.4f, uniform(-0.5f, 0.5f)};
    goal.upper_length_m = 0.3f;
    goal.lower_length_m = 0.26f;
    const glm::vec3 u = random_unit();
    goal.goal_pos_m = goal.root_pos_m + u * uniform(0.1f, 0.5f);
    const glm::vec3 hint = goal.root_pos_m + random_unit() * uniform(0.05f, 0.4f);
    const glm::vec3 h = hint - goal.root_pos_m;
    if (glm::length(h - glm::dot(h, u) * u) < 0.01f) {
      continue;  // too close to the axis for a clear half-plane
    }
    goal.swivel_hint_pos_m = hint;
    const LimbIkSolution s = solver.solve(goal);
    // The elbow lies in the half-plane bounded by the axis that contains the hint: its
    // perpendicular offset points the same way as the hint's.
    const glm::vec3 hint_perp = perpendicular_unit(hint - goal.root_pos_m, u);
    const glm::vec3 elbow_perp = perpendicular_unit(s.mid_pos_m - goal.root_pos_m, u);
    QVERIFY2(glm::dot(hint_perp, elbow_perp) > 1.0f - 1e-4f, qPrintable(QString::number(i)));
    // Without the hint on the next frame, the elbow stays where the hint put it.
    goal.swivel_hint_pos_m.reset();
    const LimbIkSolution again = solver.solve(goal);
    QVERIFY(glm::distance(again.mid_pos_m, s.mid_pos_m) < 1e-5f);
  }
}

void TestLimbIk::hint_on_axis_is_ignored() {
  const glm::vec3 root(0.0f, 1.4f, 0.0f);
  const glm::vec3 goal_pos = root + glm::vec3(0.0f, -0.4f, 0.1f);
  LimbIkSolver with_hint;
  LimbIkSolver without_hint;
  // Half the threshold off the axis: no usable direction.
  const glm::vec3 on_axis = root + 0.5f * (goal_pos - root) +
                            glm::vec3(0.5f * LimbIkSolver::kHintMinPerpendicularM, 0.0f, 0.0f);
  const LimbIkSolution a = with_hint.solve({root, 0.3f, 0.25f, goal_pos, on_axis});
  const LimbIkSolution b = without_hint.solve({root, 0.3f, 0.25f, goal_pos, std::nullopt});
  QVERIFY(glm::distance(a.mid_pos_m, b.mid_pos_m) < 1e-6f);
}

void TestLimbIk::reset_restarts_from_reference() {
  const glm::vec3 root(0.0f);
  const glm::vec3 goal_pos(0.0f, -0.45f, 0.0f);  // arm hanging down
  LimbIkSolver solver({0.0f, 0.0f, -1.0f});
  LimbIkSolution s = solver.solve({root, 0.3f, 0.25f, goal_pos, std::nullopt});
  QVERIFY(s.mid_pos_m.z < -0.1f);  // elbow towards -Z
  solver.reset({1.0f, 0.0f, 0.0f});
  s = solver.solve({root, 0.3f, 0.25f, goal_pos, std::nullopt});
  QVERIFY(s.mid_pos_m.x > 0.1f);  // elbow towards +X
  QVERIFY(std::abs(s.mid_pos_m.z) < 1e-6f);
}

QTEST_APPLESS_MAIN(TestLimbIk)
#include "test_limb_ik.moc"
