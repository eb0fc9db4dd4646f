// The simulated patient: the default seated humanoid, reaches that end on their target,
// self-contact on a skin target, seeding, the affected side (slower, later, shorter, with
// trunk compensation), detection answers against the psychometric function, the per-frame
// API allocating nothing, and BVH replay on the real motion capture.
#include <QtTest>

#include <cmath>

#include <glm/geometric.hpp>

#include "../support/allocation_counter.h"
#include "../support/mocap_fixtures.h"
#include "egoreach/core/body/body_builder.h"
#include "egoreach/core/metrics/reach_metrics.h"
#include "egoreach/core/simulation/default_humanoid.h"
#include "egoreach/core/simulation/simulated_patient.h"
#include "egoreach/core/task/body_target.h"
#include "egoreach/core/task/self_contact.h"

using namespace egoreach;

class TestSimulatedPatient : public QObject {
  Q_OBJECT
 private slots:
  void default_humanoid_sits();
  void reach_ends_on_the_target_with_bones_intact();
  void reaching_the_chest_is_a_self_contact();
  void same_seed_same_motion();
  void affected_side_is_slower_shorter_and_leans();
  void detection_follows_the_psychometric_function();
  void pose_at_allocates_nothing();
  void replays_a_bvh_recording();
  void bad_profile_is_an_error();
};

namespace {

struct Seated {
  Skeleton skeleton = simulation::make_default_humanoid(1.7f);
  Pose pose = simulation::make_seated_pose(skeleton);
  BodyModel body;
  Seated() {
    auto built = build_body_from_proportions(skeleton, pose);
    if (!built)
      qFatal("%s", built.error().c_str());
    body = std::move(built).value();
  }
};

// Forward kinematics and body state of a pose: the palm centre of `hand`, joint positions.
struct Frame {
  std::vector<RigidTransform> global;
  BodyState state;
  Frame(const Seated& s, const Pose& pose)
      : global(static_cast<std::size_t>(s.skeleton.joint_count())), state(s.body) {
    compute_global_transforms(s.skeleton, pose, global);
    state.update(s.body, global);
  }
  glm::vec3 joint(const Seated& s, const char* name) const {
    return global[s.skeleton.find(name)].translation_m;
  }
};

simulation::PatientProfile quiet_profile() {
  simulation::PatientProfile p;
  p.endpoint_noise_m = 0.0;
  p.tracking_noise_m = 0.0;
  return p;
}

simulation::SimulatedPatient make(const Seated& s, const simulation::PatientProfile& profile) {
  auto patient = simulation::SimulatedPatient::synthetic(s.skeleton, s.pose, s.body, profile);
  if (!patient)
    qFatal("%s", patient.error().c_str());
  return std::move(patient).value();
}

// Palm trajectory of the reaching hand sampled at 90 Hz over [0, end].
metrics::Trajectory palm_trajectory(const Seated& s, simulation::SimulatedPatient& patient,
                                    double end, std::vector<glm::vec3>* chest = nullptr) {
  metrics::Trajectory out;
  Pose pose = make_rest_pose(s.skeleton);
  for (int i = 0; i * (1.0 / 90.0) <= end; ++i) {
    const double t = i / 90.0;
    patient.pose_at(t, pose);
    const Frame f(s, pose);
    out.push_back({t, glm::dvec3(f.state.effector_goal_world_m(s.body, patient.hand()))});
    if (chest)
      chest->push_back(f.joint(s, "Chest"));
  }
  return out;
}

}  // namespace

void TestSimulatedPatient::default_humanoid_sits() {
  const Seated s;
  QVERIFY(map_humanoid(s.skeleton).ok());
  const Frame f(s, s.pose);
  // Thighs forward (+Z) and level, shins down, ankles 0.039 H above the floor.
  const glm::vec3 hip = f.joint(s, "LeftUpperLeg"), knee = f.joint(s, "LeftLowerLeg"),
                  ankle = f.joint(s, "LeftFoot");
  QVERIFY(std::abs(knee.z - hip.z - 0.245f * 1.7f) < 1e-5f && std::abs(knee.y - hip.y) < 1e-5f);
  QVERIFY(std::abs(knee.y - ankle.y - 0.246f * 1.7f) < 1e-5f);
  QVERIFY(std::abs(ankle.y - 0.039f * 1.7f) < 1e-5f);
  QVERIFY(f.joint(s, "LeftUpperArm").x > 0.0f);  // the patient's left is +X
  // At rest the hands are not on the body.
  EgocentricCoordinates scratch;
  reserve_coordinates(s.body, scratch);
  QVERIFY(!task::detect_self_contact(s.body, f.state, Effector::kRightHand, scratch).touching);
}

void TestSimulatedPatient::reach_ends_on_the_target_with_bones_intact() {
  const Seated s;
  auto patient = make(s, quiet_profile());
  const Frame rest(s, s.pose);
  const glm::vec3 shoulder = rest.joint(s, "RightUpperArm");
  const glm::vec3 target = shoulder + glm::vec3(0.1f, -0.15f, 0.4f);
  QVERIFY(patient.reach_to(target, 0.2).ok());
  Pose pose = make_rest_pose(s.skeleton);
  patient.pose_at(0.3, pose);  // within the reaction time: still at rest
  QVERIFY(glm::distance(Frame(s, pose).joint(s, "RightHand"), rest.joint(s, "RightHand")) < 1e-5f);
  QVERIFY(patient.moving(0.8));
  patient.pose_at(0.8, pose);
  patient.pose_at(3.0, pose);
  QVERIFY(!patient.moving(3.0));
  const Frame end(s, pose);
  const glm::vec3 palm = end.state.effector_goal_world_m(s.body, Effector::kRightHand);
  QVERIFY2(glm::distance(palm, target) < 1e-3f,
           qPrintable(QString::number(glm::distance(palm, target))));
  // Only rotations changed: every bone keeps its rest length.
  for (JointIndex j = 1; j < s.skeleton.joint_count(); ++j) {
    const float before = glm::distance(rest.global[j].translation_m,
                                       rest.global[s.skeleton.parent(j)].translation_m);
    const float after =
        glm::distance(end.global[j].translation_m, end.global[s.skeleton.parent(j)].translation_m);
    QVERIFY(std::abs(before - after) < 1e-5f);
  }
  // The other arm stays at the side.
  QVERIFY(glm::distance(end.joint(s, "LeftHand"), rest.joint(s, "LeftHand")) < 1e-5f);
}

void TestSimulatedPatient::reaching_the_chest_is_a_self_contact() {
  const Seated s;
  auto patient = make(s, quiet_profile());
  const Frame rest(s, s.pose);
  auto chest = task::landmark_target(s.body, "chestLeft", 0.06f);
  QVERIFY(chest.ok());
  const glm::vec3 spot = task::target_position_world_m(s.body, rest.state, chest.value());
  QVERIFY(patient.reach_to(spot, 0.0).ok());
  Pose pose = make_rest_pose(s.skeleton);
  patient.pose_at(3.0, pose);
  const Frame end(s, pose);
  EgocentricCoordinates scratch;
  reserve_coordinates(s.body, scratch);
  const task::SelfContact contact =
      task::detect_self_contact(s.body, end.state, Effector::kRightHand, scratch);
  QVERIFY2(contact.touching, qPrintable(QString::number(contact.gap_m)));
  const task::HandSample hand =
      task::hand_sample(s.body, end.state, Effector::kRightHand, contact.gap_m);
  QVERIFY(task::hand_on_target(hand, chest.value(),
                               task::target_position_world_m(s.body, end.state, chest.value())));
}

void TestSimulatedPatient::same_seed_same_motion() {
  const Seated s;
  simulation::PatientProfile profile;  // with end-point noise
  profile.tracking_noise_m = 0.001;
  profile.seed = 11;
  auto a = make(s, profile);
  auto b = make(s, profile);
  profile.seed = 12;
  auto c = make(s, profile);
  const glm::vec3 target =
      Frame(s, s.pose).joint(s, "RightUpperArm") + glm::vec3(0.0f, -0.1f, 0.45f);
  for (auto* p : {&a, &b, &c})
    QVERIFY(p->reach_to(target, 0.0).ok());
  const auto ta = palm_trajectory(s, a, 2.0), tb = palm_trajectory(s, b, 2.0),
             tc = palm_trajectory(s, c, 2.0);
  bool differs = false;
  for (std::size_t i = 0; i < ta.size(); ++i) {
    QCOMPARE(ta[i].position_m, tb[i].position_m);
    differs = differs || glm::distance(ta[i].position_m, tc[i].position_m) > 1e-4;
  }
  QVERIFY(differs);
}

void TestSimulatedPatient::affected_side_is_slower_shorter_and_leans() {
  const Seated s;
  simulation::PatientProfile healthy = quiet_profile();
  simulation::PatientProfile affected = healthy;
  affected.affected = simulation::AffectedSide::kRight;
  auto h = make(s, healthy);
  auto a = make(s, affected);
  QVERIFY(!h.hand_is_affected() && a.hand_is_affected());
  QVERIFY(std::abs(a.reach_limit_m() - 0.75f * a.arm_length_m()) < 1e-6f);
  // A target straight ahead of the shoulder at 90 % of the arm: within the healthy reach,
  // beyond the affected one (75 %).
  const Frame rest(s, s.pose);
  const glm::vec3 shoulder = rest.joint(s, "RightUpperArm");
  const glm::vec3 target = shoulder + glm::vec3(0.0f, 0.0f, 0.9f * h.arm_length_m());
  QVERIFY(h.reach_to(target, 0.0).ok());
  QVERIFY(a.reach_to(target, 0.0).ok());
  std::vector<glm::vec3> chest_h, chest_a;
  const auto th = palm_trajectory(s, h, 4.0, &chest_h), ta = palm_trajectory(s, a, 4.0, &chest_a);
  // Healthy: on target, trunk still.
  QVERIFY(glm::distance(glm::vec3(th.back().position_m), target) < 2e-3f);
  QVERIFY(glm::distance(chest_h.back(), chest_h.front()) < 1e-5f);
  // Affected: the trunk leans forward, and the palm never exceeds the reduced reach from the
  // (moving) shoulder; leaning brings it nearer the target than the arm alone could.
  QVERIFY(chest_a.back().z - chest_a.front().z > 0.03f);
  const float arm_only = glm::distance(target, shoulder) - a.reach_limit_m();
  QVERIFY(glm::distance(glm::vec3(ta.back().position_m), target) < arm_only - 0.02f);
  // Slower and later: metrics of both reaches (5 % onset rule).
  metrics::ReachContext context;
  context.go_time_s = 0.0;
  const auto mh = metrics::compute_reach_metrics(th, context);
  const auto ma = metrics::compute_reach_metrics(ta, context);
  QVERIFY(mh.ok() && ma.ok());
  QVERIFY(ma.value().peak_speed_m_per_s < 0.75 * mh.value().peak_speed_m_per_s);
  QVERIFY(ma.value().movement_time_s > 1.3 * mh.value().movement_time_s);
  QVERIFY(*ma.value().reaction_time_s > *mh.value().reaction_time_s);
  // Healthy reaction: 0.3 s +- 0.05 s jitter, plus the 5 % onset's delay into the movement.
  QVERIFY(*mh.value().reaction_time_s > 0.25 && *mh.value().reaction_time_s < 0.45);
}

void TestSimulatedPatient::detection_follows_the_psychometric_function() {
  const Seated s;
  simulation::PatientProfile profile = quiet_profile();
  profile.amplification_detection = {2.0, 0.8, 0.02, 0.02};
  profile.hindrance_detection = {1.0, 0.5, 0.02, 0.02};
  auto patient = make(s, profile);
  QVERIFY(std::abs(patient.probability_no(2.0) - 0.5) < 1e-9);
  QVERIFY(std::abs(patient.probability_no(-1.0) - 0.5) < 1e-9);
  const auto share_no = [&](double gain_db) {
    int no = 0;
    for (int i = 0; i < 4000; ++i)
      no += patient.answer_detection(gain_db) == calibration::Answer::no ? 1 : 0;
    return no / 4000.0;
  };
  // Binomial standard error at p = 0.5 over 4000 answers: 0.0079; 4 sigma below.
  QVERIFY(std::abs(share_no(2.0) - 0.5) < 0.032);
  QVERIFY(std::abs(share_no(-1.0) - 0.5) < 0.032);
  QVERIFY(share_no(8.0) > 0.93);
  QVERIFY(share_no(0.0) < 0.07);
  QVERIFY(share_no(-3.0) > 0.93);
}

void TestSimulatedPatient::pose_at_allocates_nothing() {
  const Seated s;
  simulation::PatientProfile profile;
  profile.tracking_noise_m = 0.001;
  profile.affected = simulation::AffectedSide::kRight;
  auto patient = make(s, profile);
  Pose pose = make_rest_pose(s.skeleton);
  const glm::vec3 target = Frame(s, s.pose).joint(s, "RightUpperArm") + glm::vec3(0.0f, 0.0f, 0.7f);
  QVERIFY(patient.reach_to(target, 0.0).ok());
  patient.pose_at(0.0, pose);
  const long before = test::allocation_count();
  for (int i = 0; i < 300; ++i)
    patient.pose_at(i / 90.0, pose);
  QCOMPARE(test::allocation_count() - before, 0L);
}

void TestSimulatedPatient::replays_a_bvh_recording() {
  EGOREACH_REQUIRE_MOCAP();
  const BvhMotion motion = test::load_motion("source_animation-boca.bvh");
  auto created = simulation::SimulatedPatient::replay(motion, {});
  QVERIFY(created.ok());
  auto patient = std::move(created).value();
  QVERIFY(patient.is_replay());
  QCOMPARE(patient.skeleton().joint_count(), motion.skeleton.joint_count());
  Pose pose = motion.pose_at(0);
  for (int frame : {0, 1, 100, 947}) {
    patient.pose_at(frame * motion.frame_time_s, pose);
    const Pose expected = motion.pose_at(frame);
    for (int j = 0; j < pose.joint_count(); ++j) {
      QCOMPARE(pose.local_rotations[j], expected.local_rotations[j]);
      QCOMPARE(pose.local_translations_m[j], expected.local_translations_m[j]);
    }
  }
  // Past the end: the last frame is held.
  patient.pose_at(1000.0, pose);
  QCOMPARE(pose.local_rotations[5], motion.pose_at(motion.frame_count - 1).local_rotations[5]);
  QVERIFY(!patient.reach_to(glm::vec3(0.0f), 0.0).ok());
  QVERIFY(patient.answer_detection(50.0) == calibration::Answer::no ||
          patient.probability_no(50.0) < 0.999);
}

void TestSimulatedPatient::bad_profile_is_an_error() {
  const Seated s;
  simulation::PatientProfile profile;
  profile.affected_range_fraction = 1.5;
  QVERIFY(!simulation::SimulatedPatient::synthetic(s.skeleton, s.pose, s.body, profile).ok());
  profile = {};
  profile.primary_fraction_min = 0.99;
  profile.primary_fraction_max = 0.9;
  QVERIFY(!simulation::SimulatedPatient::synthetic(s.skeleton, s.pose, s.body, profile).ok());
  profile = {};
  profile.amplification_detection.spread_db = 0.0;
  const auto bad = simulation::SimulatedPatient::synthetic(s.skeleton, s.pose, s.body, profile);
  QVERIFY(!bad.ok());
  QVERIFY(QString::fromStdString(bad.error()).contains("amplification_detection"));
}

QTEST_APPLESS_MAIN(TestSimulatedPatient)
#include "test_simulated_patient.moc"
