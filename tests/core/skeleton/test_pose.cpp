// Forward kinematics of a small chain, checked against positions worked out by hand.
#include <QtTest>

#include <glm/gtc/constants.hpp>
#include <glm/gtx/norm.hpp>

#include "egoreach/core/skeleton/pose.h"

using namespace egoreach;

class TestPose : public QObject {
  Q_OBJECT
 private slots:
  void rest_pose_sums_offsets();
  void rotation_of_parent_moves_children();
  void set_global_rotation_round_trips();
};

namespace {
Skeleton make_chain() {
  Skeleton s;
  const JointIndex root = s.add_joint("root", kNoJoint, {0.0f, 1.0f, 0.0f});
  const JointIndex a = s.add_joint("a", root, {1.0f, 0.0f, 0.0f});
  s.add_joint("b", a, {1.0f, 0.0f, 0.0f});
  return s;
}
}  // namespace

void TestPose::rest_pose_sums_offsets() {
  const Skeleton s = make_chain();
  const Pose pose = make_rest_pose(s);
  std::vector<RigidTransform> global(s.joint_count());
  compute_global_transforms(s, pose, global);
  QVERIFY(glm::distance(global[2].translation_m, glm::vec3(2.0f, 1.0f, 0.0f)) < 1e-6f);
}

void TestPose::rotation_of_parent_moves_children() {
  const Skeleton s = make_chain();
  Pose pose = make_rest_pose(s);
  // 90 degrees about +Y takes +X to -Z (right-handed).
  pose.local_rotations[1] = glm::angleAxis(glm::half_pi<float>(), glm::vec3(0, 1, 0));
  std::vector<RigidTransform> global(s.joint_count());
  compute_global_transforms(s, pose, global);
  QVERIFY(glm::distance(global[1].translation_m, glm::vec3(1.0f, 1.0f, 0.0f)) < 1e-6f);
  QVERIFY(glm::distance(global[2].translation_m, glm::vec3(1.0f, 1.0f, -1.0f)) < 1e-6f);
}

void TestPose::set_global_rotation_round_trips() {
  const Skeleton s = make_chain();
  Pose pose = make_rest_pose(s);
  pose.local_rotations[0] = glm::angleAxis(0.3f, glm::normalize(glm::vec3(1, 2, 3)));
  std::vector<RigidTransform> global(s.joint_count());
  compute_global_transforms(s, pose, global);
  const glm::quat wanted = glm::angleAxis(-1.1f, glm::normalize(glm::vec3(0, 1, 1)));
  set_global_rotation(s, global, 2, wanted, pose);
  compute_global_transforms(s, pose, global);
  QVERIFY(std::abs(glm::dot(global[2].rotation, wanted)) > 1.0f - 1e-6f);
}

QTEST_APPLESS_MAIN(TestPose)
#include "test_pose.moc"
