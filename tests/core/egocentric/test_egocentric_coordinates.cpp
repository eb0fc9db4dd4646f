// Egocentric encoding and decoding on the real performer's calibrated body.
#include <QtTest>

#include <algorithm>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "../support/distance_reference.h"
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
  void every_gap_matches_the_brute_force_reference();
  void touches_stay_on_the_spot_at_every_angle_depth_and_gain();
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
    // The touching element holds all but a negligible share of the weight: the goal stays
    // on the spot even at x7.9.
    QVERIFY2(
        glm::distance(decoded, goal) < 1e-4f,
        qPrintable(
            QString("%1 dB moved a touch by %2 m").arg(gain_db).arg(glm::distance(decoded, goal))));
  }
}

void TestEgocentricCoordinates::every_gap_matches_the_brute_force_reference() {
  EGOREACH_REQUIRE_MOCAP();
  // Every effector against every element (its own limb's included: listed with weight 0),
  // on random arm and leg poses, against the double-precision definitions.
  std::mt19937 rng(77);
  BodyState state(*body_, BodyState::Detail::kSurface);
  std::vector<RigidTransform> global(motion_->skeleton.joint_count());
  EgocentricCoordinates coordinates;
  reserve_coordinates(*body_, coordinates);
  EgocentricParams params;
  params.local_parameters = false;
  const int triangle_count = static_cast<int>(body_->triangles.size());
  int near = 0, inside = 0;
  for (int trial = 0; trial < 60; ++trial) {
    compute_global_transforms(motion_->skeleton, random_pose(*motion_, *body_, rng), global);
    state.update(*body_, global);
    for (Effector e : kAllEffectors) {
      encode_effector(*body_, state, e, params, coordinates);
      const int i = static_cast<int>(e);
      const dvec3 base = state.effector_base_world_m[i];
      const dvec3 axis = state.effector_axis_world_m[i];
      const double radius = body_->effector(e).radius_m;
      for (int element = 0; element < body_->element_count(); ++element) {
        double reference;
        if (element < triangle_count) {
          const auto& corners = body_->triangles[element].points;
          const auto& depth = body_->triangles[element].inside_depth_m;
          const Triangle triangle{
              state.point_pos_world_m[corners[0]], state.point_pos_world_m[corners[1]],
              state.point_pos_world_m[corners[2]], dvec3(depth[0], depth[1], depth[2])};
          reference = reference_signed_distance(triangle, base, axis) - radius;
        } else {
          const int c = element - triangle_count;
          const dvec3 start = state.capsule_start_world_m[c];
          const dvec3 end = state.capsule_end_world_m[c];
          reference = segment_segment_distance(base, axis, start, end - start) -
                      body_->capsules[c].radius_m - radius;
        }
        near += reference < 0.03 ? 1 : 0;
        inside += reference < 0.0 ? 1 : 0;
        QVERIFY2(std::abs(coordinates.gap_m[element] - reference) < 1e-5,
                 qPrintable(QString("trial %1, %2, element %3: gap %4 m, reference %5 m")
                                .arg(trial)
                                .arg(effector_name(e))
                                .arg(element)
                                .arg(coordinates.gap_m[element])
                                .arg(reference)));
      }
    }
  }
  QVERIFY2(near > 200 && inside > 20,
           qPrintable(QString("%1 near pairs, %2 inside").arg(near).arg(inside)));
}

namespace {

// A spot on the body's surface that a game asks the hand to touch, with its outward normal
// and a tangent direction.
struct Spot {
  QString name;
  int element;
  glm::vec3 point_m, normal, tangent;
};

glm::vec3 any_perpendicular(glm::vec3 n) {
  const glm::vec3 other = std::abs(n.x) < 0.6f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(n, other));
}

// Inside every triangle at the named landmark, near it.
void add_landmark_spots(const BodyModel& body, const BodyState& state, const char* landmark,
                        std::vector<Spot>& spots) {
  for (int t = 0; t < static_cast<int>(body.triangles.size()); ++t) {
    const auto& corners = body.triangles[t].points;
    for (int k = 0; k < 3; ++k) {
      if (body.points[corners[k]].name != landmark)
        continue;
      const glm::vec3 point = 0.6f * state.point_pos_world_m[corners[k]] +
                              0.2f * state.point_pos_world_m[corners[(k + 1) % 3]] +
                              0.2f * state.point_pos_world_m[corners[(k + 2) % 3]];
      const glm::vec3 normal = state.triangle_batch.normal(t);
      spots.push_back({QString("%1 (triangle %2)").arg(landmark).arg(t), t, point, normal,
                       any_perpendicular(normal)});
    }
  }
}

// On a limb capsule's surface, at a fraction of its length, all around it.
void add_capsule_spots(const BodyModel& body, const BodyState& state, const char* capsule,
                       float axial_fraction, std::vector<Spot>& spots) {
  for (int c = 0; c < static_cast<int>(body.capsules.size()); ++c) {
    if (body.capsules[c].name != capsule)
      continue;
    const glm::vec3 start = state.capsule_start_world_m[c];
    const glm::vec3 axis = state.capsule_end_world_m[c] - start;
    const glm::vec3 along = glm::normalize(axis);
    const glm::vec3 across = any_perpendicular(along);
    for (int k = 0; k < 4; ++k) {
      const float angle = static_cast<float>(k) * 1.5707963f;
      const glm::vec3 normal =
          std::cos(angle) * across + std::sin(angle) * glm::cross(along, across);
      spots.push_back({QString("%1 at %2, side %3").arg(capsule).arg(axial_fraction).arg(k),
                       static_cast<int>(body.triangles.size()) + c,
                       start + axial_fraction * axis + body.capsules[c].radius_m * normal, normal,
                       along});
    }
  }
}

}  // namespace

void TestEgocentricCoordinates::touches_stay_on_the_spot_at_every_angle_depth_and_gain() {
  EGOREACH_REQUIRE_MOCAP();
  // Each hand touches every region the games use (both shoulders, the chest, both thighs,
  // the head, the other forearm) with its fingertip or its palm, tilted from 0 degrees
  // (pointing into the body) to 90 (lying along it) in four directions, on the surface or
  // pushed up to 5 cm in. At every gain from -9 to +9 dB, and with the cosine function,
  // the goal moves by less than 0.1 mm. (Not with the exponential function: its slope is
  // infinite at 0, so a neighbouring element 0.1 mm away, or a gap of float rounding, is
  // shown centimetres away; docs/architecture.md says so.)
  BodyState state(*body_);
  std::vector<RigidTransform> global(motion_->skeleton.joint_count());
  compute_global_transforms(motion_->skeleton, motion_->pose_at(0), global);
  state.update(*body_, global);
  std::vector<Distortion> distortions;
  for (const double gain_db : {-9.0, -6.0, -3.0, 3.0, 6.0, 9.0})
    distortions.push_back(Distortion::linear_gain(gain_db));
  distortions.push_back(Distortion::cosine(0.1, 0.4).value());
  EgocentricCoordinates coordinates;
  reserve_coordinates(*body_, coordinates);
  int cases = 0;
  float worst_m = 0.0f;
  for (const Effector hand : {Effector::kRightHand, Effector::kLeftHand}) {
    const bool right = hand == Effector::kRightHand;
    std::vector<Spot> spots;
    add_capsule_spots(*body_, state, right ? "LeftUpperArm" : "RightUpperArm", 0.15f, spots);
    add_landmark_spots(*body_, state, "chestLeft", spots);
    add_landmark_spots(*body_, state, "chestRight", spots);
    add_landmark_spots(*body_, state, "abdomenUp", spots);
    add_capsule_spots(*body_, state, "RightUpperLeg", 0.5f, spots);
    add_capsule_spots(*body_, state, "LeftUpperLeg", 0.5f, spots);
    add_landmark_spots(*body_, state, "foreHead", spots);
    add_landmark_spots(*body_, state, "cheekRight", spots);
    add_landmark_spots(*body_, state, "cheekLeft", spots);
    add_capsule_spots(*body_, state, right ? "LeftLowerArm" : "RightLowerArm", 0.5f, spots);
    const EffectorShape& shape = body_->effector(hand);
    const float length_m = glm::length(shape.axis_joint_m);
    const int h = static_cast<int>(hand);
    for (const Spot& spot : spots) {
      for (const float contact_param : {1.0f, shape.goal_fraction}) {  // fingertip, palm
        for (int tilt_deg = 0; tilt_deg <= 90; tilt_deg += 15) {
          for (int azimuth = 0; azimuth < 4; ++azimuth) {
            const glm::vec3 tangent =
                std::cos(static_cast<float>(azimuth) * 1.5707963f) * spot.tangent +
                std::sin(static_cast<float>(azimuth) * 1.5707963f) *
                    glm::cross(spot.normal, spot.tangent);
            const float tilt = glm::radians(static_cast<float>(tilt_deg));
            const glm::vec3 direction = -std::cos(tilt) * spot.normal + std::sin(tilt) * tangent;
            for (const float depth_m : {0.0f, 0.005f, 0.01f, 0.02f, 0.03f, 0.05f}) {
              const glm::vec3 contact = spot.point_m + (shape.radius_m - depth_m) * spot.normal;
              state.effector_axis_world_m[h] = length_m * direction;
              state.effector_base_world_m[h] = contact - contact_param * length_m * direction;
              encode_effector(*body_, state, hand, {}, coordinates);
              // It is a touch of the spot's element, and so a self-contact; pressed in, a
              // penetration of the body.
              QVERIFY2(coordinates.nearest_gap_m <= (depth_m > 0.0f ? 0.0f : 1e-5f),
                       qPrintable(QString("%1: nearest gap %2 m")
                                      .arg(spot.name)
                                      .arg(coordinates.nearest_gap_m)));
              if (depth_m == 0.0f)
                QVERIFY(coordinates.gap_m[spot.element] <= 1e-5f);
              const glm::vec3 goal = state.effector_goal_world_m(*body_, hand);
              for (const Distortion& d : distortions) {
                const float moved_m =
                    glm::length(goal_displacement_in_encoding_pose(coordinates, d));
                const float decoded_moved_m =
                    glm::distance(decode_effector(*body_, state, coordinates, d, {}), goal);
                worst_m = std::max({worst_m, moved_m, decoded_moved_m});
                QVERIFY2(moved_m < 1e-4f && decoded_moved_m < 1e-4f,
                         qPrintable(QString("%1 %2, %3 at %4 deg (direction %5), %6 m deep: "
                                            "moved %7 m (decoded %8 m) by distortion %9 %10")
                                        .arg(effector_name(hand))
                                        .arg(spot.name)
                                        .arg(contact_param == 1.0f ? "fingertip" : "palm")
                                        .arg(tilt_deg)
                                        .arg(azimuth)
                                        .arg(depth_m)
                                        .arg(moved_m)
                                        .arg(decoded_moved_m)
                                        .arg(static_cast<int>(d.kind))
                                        .arg(d.gain_db)));
              }
              ++cases;
            }
          }
        }
      }
    }
  }
  QVERIFY(cases > 10000);
  qInfo("%d touches, worst displacement %.3g m", cases, static_cast<double>(worst_m));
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
