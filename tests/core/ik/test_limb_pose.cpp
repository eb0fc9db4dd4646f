// apply_limb_solution on a MakeHuman-like arm with twist joints between shoulder and
// elbow and between elbow and wrist: the goal is reached by forward kinematics, bone
// lengths and twist joints are untouched, and the hand keeps its orientation.
#include <QtTest>

#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "egoreach/core/ik/limb_pose.h"

using namespace egoreach;

class TestLimbPose : public QObject {
  Q_OBJECT
 private slots:
  void solution_is_met_by_forward_kinematics();
  void unreachable_goal_straightens_the_real_chain();
};

namespace {

struct Arm {
  Skeleton skeleton;
  LimbChain chain;
  JointIndex upper_twist = kNoJoint;
  JointIndex lower_twist = kNoJoint;
};

// Offsets in the manner of MakeHuman's default rig (metres, right arm along -X), with
// twist joints slightly off the straight line as on real rigs, a branch off the upper
// twist joint and a finger below the wrist.
Arm make_arm() {
  Arm arm;
  Skeleton& s = arm.skeleton;
  const JointIndex hips = s.add_joint("root", kNoJoint, {0.0f, 0.95f, 0.0f});
  const JointIndex spine = s.add_joint("spine03", hips, {0.0f, 0.22f, 0.01f});
  const JointIndex chest = s.add_joint("spine01", spine, {0.0f, 0.2f, -0.02f});
  const JointIndex clavicle = s.add_joint("clavicle.R", chest, {-0.03f, 0.12f, 0.03f});
  arm.chain.root = s.add_joint("upperarm01.R", clavicle, {-0.15f, 0.01f, -0.03f});
  arm.upper_twist = s.add_joint("upperarm02.R", arm.chain.root, {-0.13f, -0.006f, 0.004f});
  s.add_joint("deltoid_helper.R", arm.upper_twist, {0.0f, 0.03f, 0.0f});
  arm.chain.mid = s.add_joint("lowerarm01.R", arm.upper_twist, {-0.145f, 0.004f, -0.007f});
  arm.lower_twist = s.add_joint("lowerarm02.R", arm.chain.mid, {-0.125f, 0.002f, 0.005f});
  arm.chain.end = s.add_joint("wrist.R", arm.lower_twist, {-0.12f, -0.005f, 0.002f});
  s.add_joint("finger3-1.R", arm.chain.end, {-0.09f, 0.0f, 0.01f});
  return arm;
}

glm::quat random_rotation(std::mt19937& rng, float max_angle) {
  std::normal_distribution<float> n(0.0f, 1.0f);
  std::uniform_real_distribution<float> a(-max_angle, max_angle);
  return glm::angleAxis(a(rng), glm::normalize(glm::vec3(n(rng), n(rng), n(rng)) + 1e-3f));
}

// Random local rotations; the twist joints turn about their child's offset, as twist
// bones do, plus a small bend so the chain is not straight.
Pose random_pose(const Arm& arm, std::mt19937& rng) {
  const Skeleton& s = arm.skeleton;
  Pose pose = make_rest_pose(s);
  std::uniform_real_distribution<float> twist(-1.5f, 1.5f);
  for (JointIndex j = 0; j < s.joint_count(); ++j) {
    pose.local_rotations[j] = random_rotation(rng, 1.2f);
  }
  for (auto [twist_joint, child] :
       {std::pair{arm.upper_twist, arm.chain.mid}, std::pair{arm.lower_twist, arm.chain.end}}) {
    const glm::vec3 bone_axis = glm::normalize(s.rest_offset_m(child));
    pose.local_rotations[twist_joint] =
        random_rotation(rng, 0.1f) * glm::angleAxis(twist(rng), bone_axis);
  }
  return pose;
}

}  // namespace

void TestLimbPose::solution_is_met_by_forward_kinematics() {
  const Arm arm = make_arm();
  const Skeleton& s = arm.skeleton;
  std::mt19937 rng(99);
  std::vector<RigidTransform> global(s.joint_count());
  std::vector<RigidTransform> before(s.joint_count());
  std::vector<RigidTransform> after(s.joint_count());
  LimbIkSolver solver;
  for (int trial = 0; trial < 300; ++trial) {
    Pose pose = random_pose(arm, rng);
    const Pose original = pose;
    compute_global_transforms(s, pose, global);
    before = global;

    const LimbLengths lengths = measure_limb(global, arm.chain);
    // True distances through the twist joints: |offset(twist) + R_twist offset(child)|,
    // not the sum of the offsets' lengths.
    const auto through_twist = [&](JointIndex twist_joint, JointIndex child) {
      return glm::length(s.rest_offset_m(twist_joint) +
                         pose.local_rotations[twist_joint] * s.rest_offset_m(child));
    };
    QVERIFY(std::abs(lengths.upper_m - through_twist(arm.upper_twist, arm.chain.mid)) < 1e-6f);
    QVERIFY(std::abs(lengths.lower_m - through_twist(arm.lower_twist, arm.chain.end)) < 1e-6f);
    const glm::vec3 shoulder = global[arm.chain.root].translation_m;
    const float lo = std::abs(lengths.upper_m - lengths.lower_m) + 0.01f;
    const float hi = lengths.upper_m + lengths.lower_m - 0.01f;
    std::uniform_real_distribution<float> reach(lo, hi);
    std::normal_distribution<float> n(0.0f, 1.0f);
    const glm::vec3 dir = glm::normalize(glm::vec3(n(rng), n(rng), n(rng)) + 1e-3f);
    LimbIkGoal goal{shoulder, lengths.upper_m, lengths.lower_m, shoulder + reach(rng) * dir,
                    global[arm.chain.mid].translation_m};
    const LimbIkSolution solution = solver.solve(goal);
    QVERIFY(solution.reached);
    const glm::quat hand = random_rotation(rng, 3.0f);

    apply_limb_solution(s, arm.chain, solution, hand, pose, global);
    compute_global_transforms(s, pose, after);

    // Reached by forward kinematics.
    QVERIFY2(glm::distance(after[arm.chain.end].translation_m, goal.goal_pos_m) < 1e-5f,
             qPrintable(QString::number(
                 glm::distance(after[arm.chain.end].translation_m, goal.goal_pos_m))));
    QVERIFY(glm::distance(after[arm.chain.mid].translation_m, solution.mid_pos_m) < 1e-5f);
    QVERIFY(std::abs(glm::dot(after[arm.chain.end].rotation, hand)) > 1.0f - 1e-5f);
    // Every bone keeps its length; translations are never written.
    for (JointIndex j = 1; j < s.joint_count(); ++j) {
      const JointIndex p = s.parent(j);
      const float len_before = glm::distance(before[j].translation_m, before[p].translation_m);
      const float len_after = glm::distance(after[j].translation_m, after[p].translation_m);
      QVERIFY(std::abs(len_before - len_after) < 1e-6f);
      QCOMPARE(pose.local_translations_m[j], original.local_translations_m[j]);
    }
    // Only the three chain joints rotate: twist joints, ancestors and the finger keep
    // their local rotations.
    for (JointIndex j = 0; j < s.joint_count(); ++j) {
      if (j == arm.chain.root || j == arm.chain.mid || j == arm.chain.end) {
        continue;
      }
      QCOMPARE(pose.local_rotations[j], original.local_rotations[j]);
    }
    // The documented part of `global` is up to date: the chain root and the path to the
    // end (including the twist joints).
    for (JointIndex j :
         {arm.chain.root, arm.upper_twist, arm.chain.mid, arm.lower_twist, arm.chain.end}) {
      QVERIFY(glm::distance(global[j].translation_m, after[j].translation_m) < 1e-6f);
      QVERIFY(std::abs(glm::dot(global[j].rotation, after[j].rotation)) > 1.0f - 1e-6f);
    }
    // Minimal rotation at the shoulder: the change of the upper arm's global rotation
    // turns about an axis perpendicular to the old shoulder->elbow direction (no added
    // twist about the bone).
    const glm::quat delta =
        after[arm.chain.root].rotation * glm::conjugate(before[arm.chain.root].rotation);
    const glm::vec3 axis(delta.x, delta.y, delta.z);
    if (glm::length(axis) > 1e-2f) {
      const glm::vec3 old_bone = glm::normalize(before[arm.chain.mid].translation_m -
                                                before[arm.chain.root].translation_m);
      QVERIFY(std::abs(glm::dot(glm::normalize(axis), old_bone)) < 1e-3f);
    }
  }
}

void TestLimbPose::unreachable_goal_straightens_the_real_chain() {
  // A goal 2 m away: the IK straightens the limb between the true joint positions, so by
  // forward kinematics shoulder, elbow and wrist are collinear towards the goal.
  const Arm arm = make_arm();
  const Skeleton& s = arm.skeleton;
  std::mt19937 rng(5);
  Pose pose = random_pose(arm, rng);
  std::vector<RigidTransform> global(s.joint_count());
  compute_global_transforms(s, pose, global);
  const LimbLengths lengths = measure_limb(global, arm.chain);
  const glm::vec3 shoulder = global[arm.chain.root].translation_m;
  const glm::vec3 dir = glm::normalize(glm::vec3(-1.0f, 0.2f, -0.5f));
  LimbIkSolver solver;
  const LimbIkSolution solution = solver.solve(
      {shoulder, lengths.upper_m, lengths.lower_m, shoulder + 2.0f * dir, std::nullopt});
  QVERIFY(!solution.reached);
  apply_limb_solution(s, arm.chain, solution, glm::quat(1.0f, 0.0f, 0.0f, 0.0f), pose, global);
  std::vector<RigidTransform> after(s.joint_count());
  compute_global_transforms(s, pose, after);
  const glm::vec3 wrist = after[arm.chain.end].translation_m;
  const glm::vec3 elbow = after[arm.chain.mid].translation_m;
  QVERIFY(glm::distance(wrist, shoulder + (lengths.upper_m + lengths.lower_m) * dir) < 1e-5f);
  QVERIFY(glm::distance(elbow, shoulder + lengths.upper_m * dir) < 1e-5f);
}

QTEST_APPLESS_MAIN(TestLimbPose)
#include "test_limb_pose.moc"
