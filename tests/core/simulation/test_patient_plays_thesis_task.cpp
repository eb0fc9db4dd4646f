// End to end in core: the synthetic simulated patient plays the thesis task through the
// motion pipeline, the way a game drives them: the patient reaches for each target as it
// appears and corrects when the displayed hand missed it; the displayed hand (after the
// distortion) activates the targets; the patient answers the detection question. Every
// order completes, the record carries both trajectories with per-reach metrics, and the
// gain in force stays the one the trial was started with.
#include <QtTest>

#include <glm/geometric.hpp>

#include "egoreach/core/body/body_builder.h"
#include "egoreach/core/pipeline/motion_pipeline.h"
#include "egoreach/core/simulation/default_humanoid.h"
#include "egoreach/core/simulation/simulated_patient.h"
#include "egoreach/core/task/thesis_task.h"

using namespace egoreach;
using calibration::TargetSequence;
using task::TaskPhase;

class TestPatientPlaysThesisTask : public QObject {
  Q_OBJECT
 private slots:
  void every_order_completes();
  void every_order_completes_data();
};

void TestPatientPlaysThesisTask::every_order_completes_data() {
  QTest::addColumn<int>("sequence");
  QTest::addColumn<double>("gain_db");
  QTest::addColumn<int>("affected");
  for (const auto& [name, sequence] :
       {std::pair{"chest-air-chest", TargetSequence::chest_air_chest},
        std::pair{"leg-air-leg", TargetSequence::leg_air_leg},
        std::pair{"chest-leg-chest", TargetSequence::chest_leg_chest},
        std::pair{"leg-chest-leg", TargetSequence::leg_chest_leg}}) {
    QTest::newRow((std::string(name) + " 0 dB").c_str()) << static_cast<int>(sequence) << 0.0 << 0;
    QTest::newRow((std::string(name) + " +2 dB affected").c_str())
        << static_cast<int>(sequence) << 2.0 << 1;
  }
}

void TestPatientPlaysThesisTask::every_order_completes() {
  QFETCH(int, sequence);
  QFETCH(double, gain_db);
  QFETCH(int, affected);
  const Skeleton skeleton = simulation::make_default_humanoid(1.7f);
  const Pose seated = simulation::make_seated_pose(skeleton);
  auto built = build_body_from_proportions(skeleton, seated);
  QVERIFY(built.ok());
  const BodyModel body = std::move(built).value();

  simulation::PatientProfile profile;
  profile.seed = 5 + static_cast<std::uint64_t>(sequence);
  if (affected)
    profile.affected = simulation::AffectedSide::kRight;
  auto made = simulation::SimulatedPatient::synthetic(skeleton, seated, body, profile);
  QVERIFY(made.ok());
  simulation::SimulatedPatient patient = std::move(made).value();

  PipelineSettings settings;
  settings.distortion = Distortion::linear_gain(gain_db);
  MotionPipeline pipeline(skeleton, body, settings);
  auto created = task::ThesisTask::create(body, {});
  QVERIFY(created.ok());
  task::ThesisTask task = std::move(created).value();

  Pose tracked = make_rest_pose(skeleton), avatar = make_rest_pose(skeleton);
  BodyState displayed(body);
  EgocentricCoordinates scratch;
  reserve_coordinates(body, scratch);
  const Effector hand = patient.hand();
  const int h = static_cast<int>(hand);
  const double dt = 1.0 / 90.0;

  patient.pose_at(0.0, tracked);
  pipeline.run(tracked, 0.0, avatar);
  const Status started = task.start_trial(static_cast<TargetSequence>(sequence), gain_db,
                                          pipeline.tracked_body(), 0.0);
  QVERIFY2(started.ok(), started.ok() ? "" : started.error().c_str());

  std::optional<task::TargetRole> chased;
  int chased_phase = -1;
  double last_command_s = 0.0;
  int frame = 0;
  for (;
       frame < 90 * 30 && task.phase() != TaskPhase::kQuestion && task.phase() != TaskPhase::kDone;
       ++frame) {
    const double t = frame * dt;
    const auto shown = task.shown_target();
    QVERIFY(shown.has_value());
    if (static_cast<int>(task.phase()) != chased_phase) {
      // A new target: reach for it.
      QVERIFY(patient.reach_to(shown->position_world_m, t).ok());
      chased = shown->role;
      chased_phase = static_cast<int>(task.phase());
      last_command_s = t;
    }
    patient.pose_at(t, tracked);
    const FrameReport& report = pipeline.run(tracked, t, avatar);
    QCOMPARE(pipeline.settings().distortion.gain_db, gain_db);
    displayed.update(body, pipeline.avatar_global());
    const task::SelfContact contact = task::detect_self_contact(body, displayed, hand, scratch);
    task::TaskFrame input;
    input.time_s = t;
    input.hand = task::hand_sample(body, displayed, hand, contact.gap_m);
    input.real_palm_world_m = report.effectors[h].real_goal_world_m;
    input.displayed_palm_world_m = report.effectors[h].avatar_goal_world_m;
    input.trunk_world_m =
        pipeline.tracked_body().humanoid_pos_world_m[static_cast<int>(HumanoidJoint::kChest)];
    task.update(pipeline.tracked_body(), input);
    // Visual feedback: once the hand has settled off the target, a correction.
    if (!patient.moving(t) && t - last_command_s > 0.3 && task.shown_target() &&
        !task.shown_target()->held) {
      const glm::vec3 miss = task.shown_target()->position_world_m - input.hand.palm_world_m;
      QVERIFY(patient.correct_by(0.8f * miss, t).ok());
      last_command_s = t;
    }
  }
  QCOMPARE(task.phase(), TaskPhase::kQuestion);
  task.answer(patient.answer_detection(gain_db), frame * dt + 1.0);
  task::TrialRecord record = task.take_record();
  QVERIFY(record.success);
  QVERIFY(!record.timed_out);
  QVERIFY(record.answer.has_value());
  QCOMPARE(record.gain_db, gain_db);
  QCOMPARE(record.real_hand.size(), record.displayed_hand.size());
  task::compute_trial_metrics(record);
  QCOMPARE(record.reaches.size(), std::size_t{2});
  for (const task::ReachRecord& reach : record.reaches) {
    QVERIFY2(reach.real.has_value(), reach.real_error.c_str());
    QVERIFY2(reach.displayed.has_value(), reach.displayed_error.c_str());
    QVERIFY(reach.real->speed_peaks >= 1);
    QVERIFY(*reach.real->reaction_time_s > 0.2);
    QVERIFY(reach.real->sparc < 0.0 && reach.real->ldlj < 0.0);
  }
  // Without distortion the displayed hand is the real one.
  if (gain_db == 0.0) {
    for (std::size_t i = 0; i < record.real_hand.size(); ++i)
      QVERIFY(glm::distance(record.real_hand[i].position_m, record.displayed_hand[i].position_m) <
              1e-5);
  }
}

QTEST_APPLESS_MAIN(TestPatientPlaysThesisTask)
#include "test_patient_plays_thesis_task.moc"
