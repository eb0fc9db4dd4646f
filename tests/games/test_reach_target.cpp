// The reaching game's air targets against an independent construction on the default
// humanoid (faces +Z, its left is +X, Y up), for both hands.
#include <QtTest>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "egoreach/core/body/body_builder.h"
#include "egoreach/core/simulation/default_humanoid.h"
#include "egoreach/core/task/body_target.h"
#include "reaching/reach_target.h"

using namespace egoreach;
using namespace egoreach::games;

class TestReachTarget : public QObject {
  Q_OBJECT
 private slots:
  void distance_and_direction();
};

void TestReachTarget::distance_and_direction() {
  const Skeleton skeleton = simulation::make_default_humanoid(1.7f);
  const Pose seated = simulation::make_seated_pose(skeleton);
  auto built = build_body_from_proportions(skeleton, seated);
  QVERIFY(built.ok());
  const BodyModel& body = built.value();
  BodyState state(body);
  std::vector<RigidTransform> global(static_cast<std::size_t>(skeleton.joint_count()));
  compute_global_transforms(skeleton, seated, global);
  state.update(body, global);
  const double deg = std::numbers::pi / 180.0;
  for (const task::Handedness hand : {task::Handedness::kRight, task::Handedness::kLeft}) {
    const bool right = hand == task::Handedness::kRight;
    const glm::vec3 shoulder = state.humanoid_pos_world_m[static_cast<int>(
        right ? HumanoidJoint::kRightUpperArm : HumanoidJoint::kLeftUpperArm)];
    const float arm = task::arm_length_m(body, state, task::reaching_hand(hand));
    // Straight ahead: +Z, at 0.6 arm lengths.
    glm::vec3 t = reach_target_world_m(body, state, hand, 0.6, {0.0, 0.0});
    glm::vec3 expected = shoulder + 0.6f * arm * glm::vec3(0, 0, 1);
    QVERIFY2(glm::distance(t, expected) < 1e-4f, right ? "right ahead" : "left ahead");
    // 90 degrees toward the hand's side: the patient's right is -X, its left +X.
    t = reach_target_world_m(body, state, hand, 0.5, {90.0 * deg, 0.0});
    expected = shoulder + 0.5f * arm * glm::vec3(right ? -1.0f : 1.0f, 0, 0);
    QVERIFY(glm::distance(t, expected) < 1e-4f);
    // 30 degrees up, straight ahead: (0, sin 30, cos 30) = (0, 0.5, 0.866).
    t = reach_target_world_m(body, state, hand, 0.8, {0.0, 30.0 * deg});
    expected = shoulder + 0.8f * arm * glm::vec3(0.0f, 0.5f, std::sqrt(3.0f) / 2.0f);
    QVERIFY(glm::distance(t, expected) < 1e-4f);
    // Any direction: the distance from the shoulder is the fraction of the arm's length.
    t = reach_target_world_m(body, state, hand, 0.7, {25.0 * deg, 15.0 * deg});
    QVERIFY(std::abs(glm::distance(t, shoulder) - 0.7f * arm) < 1e-4f);
  }
}

QTEST_APPLESS_MAIN(TestReachTarget)
#include "test_reach_target.moc"
