// Egocentric encoding and decoding on the real performer's calibrated body.
#include <QtTest>

#include <algorithm>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "../support/mocap_fixtures.h"
#include "egoreach/core/body/body_state.h"
#include "egoreach/core/egocentric/egocentric_coordinates.h"

using namespace egoreach;
using namespace egoreach::test;

class TestEgocentricCoordinates : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void decode_of_encode_is_identity_on_random_poses();
  void weights_are_normalised_and_favour_near_elements();
  void a_touch_is_never_moved();
  void linear_gain_scales_an_isolated_gap();
  void path_normalisation_cancels_on_the_same_body();
  void displacement_in_encoding_pose_matches_the_full_decode();

 private:
  std::optional<BvhMotion> motion_;
  std::optional<BodyModel> body_;
};

namespace {

// A real frame with every arm and leg joint turned by a random rotation of up to 60 degrees.
Pose random_pose(const BvhMotion& motion, const BodyModel& body, std::mt19937& rng) {
  std::uniform_int_distribution<int> frame(0, motion.frame_count - 1);
  Pose pose = motion.pose_at(frame(rng));
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (const EffectorShape& shape : body.effectors) {
    for (JointIndex j : {shape.limb_root, shape.limb_mid, shape.joint}) {
      const glm::vec3 axis = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(1e-3f));
      pose.local_rotations[j] =
          glm::angleAxis(u(rng) * glm::radians(60.0f), axis) * pose.local_rotations[j];
    }
  }
  return pose;
}

}  // namespace

void TestEgocentricCoordinates::initTestCase() {
  if (!mocap_available())
    return;
  motion_ = load_motion("source_animation-boca.bvh");
  body_ = load_calibrated_body(*motion_, "source_surface.csv");
}

void TestEgocentricCoordinates::decode_of_encode_is_identity_on_random_poses() {
  EGOREACH_REQUIRE_MOCAP();
  std::mt19937 rng(2024);
  BodyState state(*body_);
  std::vector<RigidTransform> global(motion_->skeleton.joint_count());
  EgocentricCoordinates coordinates;
  reserve_coordinates(*body_, coordinates);
  for (const float k : {1.0f, 2.0f, 3.0f}) {
    EgocentricParams params;
    params.proximity_exponent = k;
    float worst = 0.0f;
    for (int trial = 0; trial < 300; ++trial) {
      compute_global_transforms(motion_->skeleton, random_pose(*motion_, *body_, rng), global);
      state.update(*body_, global);
      for (Effector e : kAllEffectors) {
        encode_effector(*body_, state, e, params, coordinates);
        const glm::vec3 decoded =
            decode_effector(*body_, state, coordinates, Distortion::identity(), params);
        worst = std::max(worst, glm::distance(decoded, state.effector_goal_world_m(*body_, e)));
      }
    }
    QVERIFY2(worst < 1e-6f, qPrintable(QString("k=%1: worst %2 m").arg(k).arg(worst)));
  }
}

void TestEgocentricCoordinates::weights_are_normalised_and_favour_near_elements() {
  EGOREACH_REQUIRE_MOCAP();
  BodyState state(*body_);
  std::vector<RigidTransform> global(motion_->skeleton.joint_count());
  compute_global_transforms(motion_->skeleton, motion_->pose_at(400), global);  // hand at the face
  state.update(*body_, global);
  EgocentricCoordinates k1, k2;
  EgocentricParams p1, p2;
  p1.proximity_exponent = 1.0f;
  encode_effector(*body_, state, Effector::kRightHand, p1, k1);
  encode_effector(*body_, state, Effector::kRightHand, p2, k2);
  double sum = 0.0;
  float nearest_weight_1 = 0.0f, nearest_weight_2 = 0.0f;
  for (const int e : k2.elements) {
    sum += k2.weight[e];
    if (e == k2.nearest_element) {
      nearest_weight_1 = k1.weight[e];
      nearest_weight_2 = k2.weight[e];
    }
  }
  // The effector's own limb is not encoded against: it has no weight.
  for (int e = 0; e < body_->element_count(); ++e) {
    if (std::find(k2.elements.begin(), k2.elements.end(), e) == k2.elements.end())
      QCOMPARE(k2.weight[e], 0.0f);
  }
  QVERIFY(std::abs(sum - 1.0) < 1e-5);
  // The thesis's k = 2 gives nearby parts more importance than Molla's k = 1.
  QVERIFY(nearest_weight_2 > nearest_weight_1);
  // The hand at the mouth is nearest to a head triangle.
  QVERIFY(body_->is_triangle(k2.nearest_element));
  QCOMPARE(body_->element_role(k2.nearest_element), HumanoidJoint::kHead);
}

void TestEgocentricCoordinates::a_touch_is_never_moved() {
  EGOREACH_REQUIRE_MOCAP();
  // Move the real hand onto the face along its gap direction, then decode with strong gains.
  BodyState state(*body_);
  std::vector<RigidTransform> global(motion_->skeleton.joint_count());
  compute_global_transforms(motion_->skeleton, motion_->pose_at(400), global);
  state.update(*body_, global);
  EgocentricCoordinates coordinates;
  encode_effector(*body_, state, Effector::kRightHand, {}, coordinates);
  QVERIFY(body_->is_triangle(coordinates.nearest_element));
  const ElementCoordinate nearest = coordinates.at(coordinates.nearest_element);
  const glm::vec3 direction = state.triangle_frames[nearest.element] * nearest.direction_local;
  const JointIndex hand = body_->effector(Effector::kRightHand).joint;
  global[hand].translation_m -= direction * nearest.gap_m;  // now touching
  state.update(*body_, global);
  encode_effector(*body_, state, Effector::kRightHand, {}, coordinates);
  QVERIFY2(std::abs(coordinates.nearest_gap_m) < 2e-3f,
           qPrintable(QString::number(coordinates.nearest_gap_m)));
  const glm::vec3 goal = state.effector_goal_world_m(*body_, Effector::kRightHand);
  for (const double gain_db : {-9.0, -6.0, 3.0, 6.0, 9.0}) {
    const glm::vec3 decoded =
        decode_effector(*body_, state, coordinates, Distortion::linear_gain(gain_db), {});
    // With k = 2 the touching element holds nearly all the weight: the goal moves by at
    // most a few millimetres even at x7.9.
    QVERIFY2(
        glm::distance(decoded, goal) < 5e-3f,
        qPrintable(
            QString("%1 dB moved a touch by %2 m").arg(gain_db).arg(glm::distance(decoded, goal))));
  }
}

void TestEgocentricCoordinates::linear_gain_scales_an_isolated_gap() {
  EGOREACH_REQUIRE_MOCAP();
  // With a single element, decoding is exact: the gap is multiplied by 10^(g/10).
  BodyModel one = *body_;
  EffectorShape& hand = one.effectors[static_cast<int>(Effector::kRightHand)];
  hand.elements = {hand.elements.front()};
  BodyState state(one);
  std::vector<RigidTransform> global(motion_->skeleton.joint_count());
  compute_global_transforms(motion_->skeleton, motion_->pose_at(0), global);
  state.update(one, global);
  EgocentricCoordinates coordinates;
  encode_effector(one, state, Effector::kRightHand, {}, coordinates);
  QCOMPARE(int(coordinates.elements.size()), 1);
  const ElementCoordinate c = coordinates.at(coordinates.elements[0]);
  QVERIFY(c.gap_m > 0.05f);
  const glm::vec3 goal = state.effector_goal_world_m(one, Effector::kRightHand);
  const glm::vec3 decoded =
      decode_effector(one, state, coordinates, Distortion::linear_gain(3.0), {});
  const glm::vec3 direction = state.triangle_frames[c.element] * c.direction_local;
  // The goal moves along the gap direction by (10^0.3 - 1) times the gap.
  const float expected_shift = (1.9952623f - 1.0f) * c.gap_m;
  QVERIFY(glm::distance(decoded, goal + direction * expected_shift) < 1e-5f);
}

void TestEgocentricCoordinates::path_normalisation_cancels_on_the_same_body() {
  EGOREACH_REQUIRE_MOCAP();
  BodyState state(*body_);
  std::vector<RigidTransform> global(motion_->skeleton.joint_count());
  compute_global_transforms(motion_->skeleton, motion_->pose_at(300), global);
  state.update(*body_, global);
  EgocentricParams params;
  params.normalise_by_path = true;
  EgocentricCoordinates coordinates;
  encode_effector(*body_, state, Effector::kRightHand, params, coordinates);
  for (const int e : coordinates.elements)
    QVERIFY(coordinates.path_length_m[e] > 0.0f);
  const glm::vec3 goal = state.effector_goal_world_m(*body_, Effector::kRightHand);
  QVERIFY(glm::distance(decode_effector(*body_, state, coordinates, Distortion::identity(), params),
                        goal) < 1e-5f);
}

void TestEgocentricCoordinates::displacement_in_encoding_pose_matches_the_full_decode() {
  EGOREACH_REQUIRE_MOCAP();
  std::mt19937 rng(99);
  BodyState state(*body_);
  std::vector<RigidTransform> global(motion_->skeleton.joint_count());
  EgocentricCoordinates coordinates, lean_coordinates;
  const Distortion distortions[] = {Distortion::linear_gain(3.0), Distortion::linear_gain(-6.0),
                                    Distortion::exponential(1.0, 0.3).value(),
                                    Distortion::cosine(0.05, 0.4).value()};
  for (int trial = 0; trial < 100; ++trial) {
    compute_global_transforms(motion_->skeleton, random_pose(*motion_, *body_, rng), global);
    state.update(*body_, global);
    for (Effector e : kAllEffectors) {
      encode_effector(*body_, state, e, {}, coordinates);
      EgocentricParams lean;
      lean.local_parameters = false;  // what the per-frame pipeline encodes
      encode_effector(*body_, state, e, lean, lean_coordinates);
      const glm::vec3 goal = state.effector_goal_world_m(*body_, e);
      for (const Distortion& d : distortions) {
        QVERIFY(glm::distance(goal_displacement_in_encoding_pose(coordinates, d),
                              goal_displacement_in_encoding_pose(lean_coordinates, d)) < 1e-7f);
        const glm::vec3 full = decode_effector(*body_, state, coordinates, d, {}) - goal;
        const glm::vec3 fast = goal_displacement_in_encoding_pose(coordinates, d);
        QVERIFY2(
            glm::distance(full, fast) < 2e-6f,
            qPrintable(QString("trial %1: %2 m apart").arg(trial).arg(glm::distance(full, fast))));
      }
    }
  }
}

QTEST_APPLESS_MAIN(TestEgocentricCoordinates)
#include "test_egocentric_coordinates.moc"
