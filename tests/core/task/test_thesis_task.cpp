// The thesis task's state machine on a fake clock (10 ms frames) on the default seated body:
// the activation sequence and its dwells, the four target orders, the self-contact
// requirement, handedness mirroring, the timeout, the air target's failure case, and the
// per-reach metrics of the trial record. Expected target positions are rebuilt here from
// the joints and the body's radii, not read from the code under test.
#include <QtTest>

#include <cmath>

#include <glm/geometric.hpp>

#include "egoreach/core/body/body_builder.h"
#include "egoreach/core/simulation/default_humanoid.h"
#include "egoreach/core/task/thesis_task.h"

using namespace egoreach;
using calibration::TargetSequence;
using task::TaskPhase;

class TestThesisTask : public QObject {
  Q_OBJECT
 private slots:
  void activation_sequence_with_dwells();
  void all_four_target_orders();
  void skin_targets_need_a_self_contact();
  void left_handed_patients_mirror_the_task();
  void trial_times_out();
  void impossible_air_target_is_reported();
  void t1_dwell_is_seeded_and_in_range();
  void trial_record_metrics_per_reach();
};

namespace {

constexpr double kFrame = 0.01;

struct Seated {
  Skeleton skeleton = simulation::make_default_humanoid(1.7f);
  Pose pose = simulation::make_seated_pose(skeleton);
  std::vector<RigidTransform> global;
  BodyModel body;
  BodyState state;

  Seated() : global(static_cast<std::size_t>(skeleton.joint_count())) {
    compute_global_transforms(skeleton, pose, global);
    auto built = build_body_from_proportions(skeleton, pose);
    if (!built)
      qFatal("%s", built.error().c_str());
    body = std::move(built).value();
    state = BodyState(body);
    state.update(body, global);
  }
  glm::vec3 joint(const char* name) const { return global[skeleton.find(name)].translation_m; }
  float capsule_radius(const char* name) const {
    for (const auto& c : body.capsules)
      if (c.name == name)
        return c.radius_m;
    qFatal("no capsule %s", name);
  }
  // Top of the seated thigh halfway to the knee: the thigh points forward, so "top" is +Y.
  glm::vec3 thigh_top(const char* side) const {
    const std::string upper = std::string(side) + "UpperLeg",
                      lower = std::string(side) + "LowerLeg";
    return 0.5f * (joint(upper.c_str()) + joint(lower.c_str())) +
           glm::vec3(0.0f, capsule_radius(upper.c_str()), 0.0f);
  }
  glm::vec3 landmark(const char* name) const {
    for (std::size_t i = 0; i < body.points.size(); ++i)
      if (body.points[i].name == name)
        return global[body.points[i].joint].apply(body.points[i].offset_joint_m);
    qFatal("no landmark %s", name);
  }
  // Shoulder to palm centre, arm straight.
  float arm_length(const char* side) const {
    const std::string s(side);
    const auto& hand = body.effector(s == "Right" ? Effector::kRightHand : Effector::kLeftHand);
    return glm::distance(joint((s + "UpperArm").c_str()), joint((s + "LowerArm").c_str())) +
           glm::distance(joint((s + "LowerArm").c_str()), joint((s + "Hand").c_str())) +
           hand.goal_fraction * glm::length(hand.axis_joint_m);
  }
};

// The air target by the thesis's construction, written out here: midpoint of T1 T3 plus the
// circle radius along world up made perpendicular to T1 T3.
glm::vec3 expected_air(glm::vec3 t1, glm::vec3 t3, float d) {
  const glm::vec3 n = glm::normalize(t3 - t1);
  const glm::vec3 up(0, 1, 0);
  const float half = 0.5f * glm::distance(t1, t3);
  return 0.5f * (t1 + t3) +
         std::sqrt(d * d - half * half) * glm::normalize(up - glm::dot(up, n) * n);
}

task::TaskFrame touching(double t, glm::vec3 p, float gap = 0.0f) {
  task::TaskFrame frame;
  frame.time_s = t;
  frame.hand.palm_world_m = p;
  frame.hand.capsule_start_world_m = p;
  frame.hand.capsule_end_world_m = p + glm::vec3(0.0f, 0.0f, 0.05f);
  frame.hand.radius_m = 0.01f;
  frame.hand.body_gap_m = gap;
  frame.real_palm_world_m = frame.displayed_palm_world_m = p;
  return frame;
}

task::TaskFrame away(double t) {
  return touching(t, glm::vec3(0.0f, 2.0f, 2.0f), 0.5f);
}

task::ThesisTask make_task(const Seated& seated, task::ThesisTaskConfig config = {}) {
  auto created = task::ThesisTask::create(seated.body, config);
  if (!created)
    qFatal("%s", created.error().c_str());
  return std::move(created).value();
}

// Feeds frames from frame index i while `make(t)` holds the hand; returns the time at which
// the phase left `phase`, or -1 after max_frames.
double hold_until_phase_changes(task::ThesisTask& t, const Seated& s, int& i,
                                const std::function<task::TaskFrame(double)>& make,
                                int max_frames = 500) {
  const TaskPhase phase = t.phase();
  for (int n = 0; n < max_frames; ++n, ++i) {
    const double time = i * kFrame;
    if (t.update(s.state, make(time)) != phase) {
      ++i;
      return time;
    }
  }
  return -1.0;
}

}  // namespace

void TestThesisTask::activation_sequence_with_dwells() {
  const Seated s;
  task::ThesisTaskConfig config;
  config.seed = 7;
  auto t = make_task(s, config);
  QCOMPARE(t.phase(), TaskPhase::kIdle);
  QVERIFY(t.start_trial(TargetSequence::chest_air_chest, 1.5, s.state, 0.0).ok());
  QCOMPARE(t.phase(), TaskPhase::kTouchT1);
  const glm::vec3 chest = s.landmark("chestLeft");  // contralateral shoulder area
  QCOMPARE(t.shown_target()->role, task::TargetRole::kChest);
  QVERIFY(glm::distance(t.shown_target()->position_world_m, chest) < 1e-6f);

  int i = 0;
  for (; i < 50; ++i)  // hand elsewhere for 0.5 s
    QCOMPARE(t.update(s.state, away(i * kFrame)), TaskPhase::kTouchT1);
  QVERIFY(!t.shown_target()->held);
  const double dwell = t.record().t1_dwell_s;
  QVERIFY(dwell >= 0.2 && dwell <= 0.3);
  const double t1_on =
      hold_until_phase_changes(t, s, i, [&](double time) { return touching(time, chest); });
  QCOMPARE(t.phase(), TaskPhase::kReachT2);
  // Activated at the first frame at which the hold (from 0.5 s) has lasted the dwell.
  QVERIFY(t1_on - 0.5 >= dwell - 1e-9 && t1_on - 0.5 < dwell + kFrame);
  QCOMPARE(*t.record().targets[0].contact_s, 0.5);
  QCOMPARE(*t.record().targets[1].shown_s, t1_on);

  const glm::vec3 air = expected_air(chest, s.thigh_top("Right"), 0.75f * s.arm_length("Right"));
  QCOMPARE(t.shown_target()->role, task::TargetRole::kAir);
  QVERIFY2(glm::distance(t.shown_target()->position_world_m, air) < 1e-4f,
           qPrintable(QString("air %1 %2 %3")
                          .arg(t.shown_target()->position_world_m.x)
                          .arg(t.shown_target()->position_world_m.y)
                          .arg(t.shown_target()->position_world_m.z)));
  const double air_on =
      hold_until_phase_changes(t, s, i, [&](double time) { return touching(time, air, 0.3f); });
  QCOMPARE(t.phase(), TaskPhase::kReturnT1);
  QVERIFY(std::abs((air_on - *t.record().targets[1].contact_s) - 0.1) < 1e-9 + kFrame);
  QVERIFY(air_on - *t.record().targets[1].contact_s >= 0.1 - 1e-9);
  QCOMPARE(t.shown_target()->role, task::TargetRole::kChest);

  const double back =
      hold_until_phase_changes(t, s, i, [&](double time) { return touching(time, chest); });
  QCOMPARE(t.phase(), TaskPhase::kQuestion);
  QVERIFY(back - *t.record().targets[2].contact_s >= 0.1 - 1e-9);
  QVERIFY(!t.shown_target().has_value());
  QCOMPARE(*t.record().question_s, back);
  t.answer(calibration::Answer::no, back + 1.0);
  QCOMPARE(t.phase(), TaskPhase::kDone);
  const task::TrialRecord& r = t.record();
  QVERIFY(r.success);
  QVERIFY(!r.timed_out);
  QCOMPARE(*r.answer, calibration::Answer::no);
  QCOMPARE(r.gain_db, 1.5);
  QCOMPARE(static_cast<int>(r.real_hand.size()), i);
}

void TestThesisTask::all_four_target_orders() {
  const Seated s;
  const glm::vec3 chest = s.landmark("chestLeft"), leg = s.thigh_top("Right");
  const float d = 0.75f * s.arm_length("Right");
  using R = task::TargetRole;
  const struct {
    TargetSequence sequence;
    R t1, t2;
    glm::vec3 p1, p2;
  } cases[] = {
      {TargetSequence::chest_air_chest, R::kChest, R::kAir, chest, expected_air(chest, leg, d)},
      {TargetSequence::leg_air_leg, R::kLeg, R::kAir, leg, expected_air(leg, chest, d)},
      {TargetSequence::chest_leg_chest, R::kChest, R::kLeg, chest, leg},
      {TargetSequence::leg_chest_leg, R::kLeg, R::kChest, leg, chest},
  };
  for (const auto& c : cases) {
    auto t = make_task(s);
    QVERIFY(t.start_trial(c.sequence, 0.0, s.state, 0.0).ok());
    const float p2_gap = c.t2 == R::kAir ? 0.3f : 0.0f;
    QCOMPARE(t.shown_target()->role, c.t1);
    QVERIFY(glm::distance(t.shown_target()->position_world_m, c.p1) < 1e-4f);
    int i = 0;
    QVERIFY(hold_until_phase_changes(t, s, i, [&](double time) { return touching(time, c.p1); }) >
            0);
    QCOMPARE(t.shown_target()->role, c.t2);
    QVERIFY(glm::distance(t.shown_target()->position_world_m, c.p2) < 1e-4f);
    QVERIFY(hold_until_phase_changes(
                t, s, i, [&](double time) { return touching(time, c.p2, p2_gap); }) > 0);
    QCOMPARE(t.shown_target()->role, c.t1);
    QVERIFY(hold_until_phase_changes(t, s, i, [&](double time) { return touching(time, c.p1); }) >
            0);
    QCOMPARE(t.phase(), TaskPhase::kQuestion);
    const auto& targets = t.record().targets;
    QCOMPARE(targets.size(), std::size_t{3});
    QCOMPARE(targets[0].role, c.t1);
    QCOMPARE(targets[1].role, c.t2);
    QCOMPARE(targets[2].role, c.t1);
  }
  // The air target is the same distance d from T1 and from T3 in both air orders.
  const glm::vec3 a = expected_air(chest, leg, d);
  QVERIFY(std::abs(glm::distance(a, chest) - d) < 1e-5f &&
          std::abs(glm::distance(a, leg) - d) < 1e-5f);
}

void TestThesisTask::skin_targets_need_a_self_contact() {
  const Seated s;
  auto t = make_task(s);
  QVERIFY(t.start_trial(TargetSequence::chest_leg_chest, 0.0, s.state, 0.0).ok());
  const glm::vec3 chest = s.landmark("chestLeft");
  // Right over the spot, but 2 cm off the skin (above the 1 cm contact gap): never activates.
  for (int i = 0; i < 200; ++i)
    QCOMPARE(t.update(s.state, touching(i * kFrame, chest, 0.02f)), TaskPhase::kTouchT1);
  // Touching the body far from the spot (the other shoulder) does not count either.
  for (int i = 200; i < 400; ++i)
    QCOMPARE(t.update(s.state, touching(i * kFrame, s.landmark("chestRight"), 0.0f)),
             TaskPhase::kTouchT1);
  int i = 400;
  QVERIFY(hold_until_phase_changes(t, s, i,
                                   [&](double time) { return touching(time, chest, 0.005f); }) > 0);
}

void TestThesisTask::left_handed_patients_mirror_the_task() {
  const Seated s;
  task::ThesisTaskConfig right_config, left_config;
  left_config.handedness = task::Handedness::kLeft;
  auto right = make_task(s, right_config);
  auto left = make_task(s, left_config);
  QCOMPARE(QString::fromStdString(left.targets().chest.name), QString("chestRight"));
  QCOMPARE(QString::fromStdString(left.targets().leg.name), QString("LeftUpperLeg"));
  QCOMPARE(task::reaching_hand(task::Handedness::kLeft), Effector::kLeftHand);
  QVERIFY(left.start_trial(TargetSequence::chest_air_chest, 0.0, s.state, 0.0).ok());
  QVERIFY(right.start_trial(TargetSequence::chest_air_chest, 0.0, s.state, 0.0).ok());
  // The default body is symmetric about x = 0: every target is the mirror image.
  const auto mirror = [](glm::vec3 p) { return glm::vec3(-p.x, p.y, p.z); };
  QVERIFY(glm::distance(left.shown_target()->position_world_m,
                        mirror(right.shown_target()->position_world_m)) < 1e-5f);
  QVERIFY(glm::distance(left.shown_target()->position_world_m, s.landmark("chestRight")) < 1e-6f);
  int i = 0;
  const glm::vec3 lp = left.shown_target()->position_world_m,
                  rp = right.shown_target()->position_world_m;
  QVERIFY(hold_until_phase_changes(left, s, i, [&](double time) { return touching(time, lp); }) >
          0);
  i = 0;
  QVERIFY(hold_until_phase_changes(right, s, i, [&](double time) { return touching(time, rp); }) >
          0);
  QVERIFY(glm::distance(left.shown_target()->position_world_m,
                        mirror(right.shown_target()->position_world_m)) < 1e-4f);
  QVERIFY(glm::distance(left.shown_target()->position_world_m,
                        expected_air(s.landmark("chestRight"), s.thigh_top("Left"),
                                     0.75f * s.arm_length("Left"))) < 1e-4f);
}

void TestThesisTask::trial_times_out() {
  const Seated s;
  task::ThesisTaskConfig config;
  config.timeout_s = 5.0;
  auto t = make_task(s, config);
  QVERIFY(t.start_trial(TargetSequence::leg_chest_leg, 0.0, s.state, 10.0).ok());
  int frames = 0;
  while (t.update(s.state, away(10.0 + frames * kFrame)) != TaskPhase::kDone && frames < 1000)
    ++frames;
  QCOMPARE(t.phase(), TaskPhase::kDone);
  QVERIFY(t.record().timed_out);
  QVERIFY(!t.record().success);
  QVERIFY(!t.record().answer.has_value());
  QVERIFY(std::abs(frames * kFrame - 5.0) <= kFrame + 1e-9);
  // A new trial can start after a timed-out one; a running one cannot be restarted.
  QVERIFY(t.start_trial(TargetSequence::leg_chest_leg, 0.0, s.state, 20.0).ok());
  QVERIFY(!t.start_trial(TargetSequence::leg_chest_leg, 0.0, s.state, 20.0).ok());
}

void TestThesisTask::impossible_air_target_is_reported() {
  const Seated s;
  task::ThesisTaskConfig config;
  // d = 5 % of the arm (~4 cm): the chest and thigh targets are far more than 2 d apart.
  config.air_distance_fraction = 0.05f;
  auto t = make_task(s, config);
  const Status status = t.start_trial(TargetSequence::chest_air_chest, 0.0, s.state, 0.0);
  QVERIFY(!status.ok());
  QVERIFY2(QString::fromStdString(status.error()).contains("do not intersect"),
           status.error().c_str());
  QCOMPARE(t.phase(), TaskPhase::kIdle);
  QVERIFY(t.start_trial(TargetSequence::chest_leg_chest, 0.0, s.state, 0.0).ok());
  config.t1_dwell_min_s = 0.4;  // above the maximum
  QVERIFY(!task::ThesisTask::create(s.body, config).ok());
}

void TestThesisTask::t1_dwell_is_seeded_and_in_range() {
  const Seated s;
  task::ThesisTaskConfig config;
  config.seed = 3;
  auto a = make_task(s, config);
  auto b = make_task(s, config);
  config.seed = 4;
  auto c = make_task(s, config);
  double lo = 1.0, hi = 0.0;
  bool differs = false;
  for (int n = 0; n < 60; ++n) {
    for (auto* t : {&a, &b, &c}) {
      if (t->phase() != TaskPhase::kIdle && t->phase() != TaskPhase::kDone)
        t->answer(calibration::Answer::yes, n);
      QVERIFY(t->start_trial(TargetSequence::leg_chest_leg, 0.0, s.state, n).ok());
    }
    const double dwell = a.record().t1_dwell_s;
    QVERIFY(dwell >= 0.2 && dwell <= 0.3);
    QCOMPARE(b.record().t1_dwell_s, dwell);
    differs = differs || c.record().t1_dwell_s != dwell;
    lo = std::min(lo, dwell);
    hi = std::max(hi, dwell);
  }
  QVERIFY(differs);
  QVERIFY(lo < 0.22 && hi > 0.28);  // spread over the range, not a constant
}

void TestThesisTask::trial_record_metrics_per_reach() {
  const Seated s;
  auto t = make_task(s);
  QVERIFY(t.start_trial(TargetSequence::chest_leg_chest, 0.0, s.state, 0.0).ok());
  const glm::vec3 chest = s.landmark("chestLeft"), leg = s.thigh_top("Right");
  int i = 0;
  const double shown_leg =
      hold_until_phase_changes(t, s, i, [&](double time) { return touching(time, chest); });
  // Minimum-jerk reach chest -> leg in T = 0.8 s starting 0.3 s after the leg appears.
  const double D = glm::distance(chest, leg), T = 0.8, start = shown_leg + 0.3;
  const auto at = [&](double time, glm::vec3 from, glm::vec3 to, double t0) {
    const double u = std::clamp((time - t0) / T, 0.0, 1.0);
    const double x = u * u * u * (10 - 15 * u + 6 * u * u);
    return from + static_cast<float>(x) * (to - from);
  };
  const double shown_back = hold_until_phase_changes(t, s, i, [&](double time) {
    return touching(time, at(time, chest, leg, start), time >= start + T ? 0.0f : 0.2f);
  });
  QVERIFY(shown_back > start + T);
  const double start_back = shown_back + 0.25;
  QVERIFY(hold_until_phase_changes(t, s, i, [&](double time) {
            return touching(time, at(time, leg, chest, start_back),
                            time >= start_back + T ? 0.0f : 0.2f);
          }) > 0);
  task::TrialRecord record = t.take_record();
  task::compute_trial_metrics(record);
  QCOMPARE(record.reaches.size(), std::size_t{2});
  for (const task::ReachRecord& reach : record.reaches) {
    QVERIFY2(reach.real.has_value(), reach.real_error.c_str());
    QVERIFY(reach.displayed.has_value());
    QVERIFY(std::abs(reach.real->peak_speed_m_per_s - 1.875 * D / T) < 0.01 * D / T);
    QCOMPARE(reach.real->speed_peaks, 1);
    QVERIFY(*reach.real->end_point_error_m < 0.01);
    QCOMPARE(reach.real->options.movement.speed_threshold_fraction, 0.05);
  }
  // Reaction times: onset at start + u0 T with u0 = 0.0594 (the 5 % rule), minus the go time.
  const double u0 = (1.0 - std::sqrt(1.0 - std::sqrt(0.05))) / 2.0;
  QVERIFY(std::abs(*record.reaches[0].real->reaction_time_s - (0.3 + u0 * T)) < 2 * kFrame);
  QVERIFY(std::abs(*record.reaches[1].real->reaction_time_s - (0.25 + u0 * T)) < 2 * kFrame);
}

QTEST_APPLESS_MAIN(TestThesisTask)
#include "test_thesis_task.moc"
