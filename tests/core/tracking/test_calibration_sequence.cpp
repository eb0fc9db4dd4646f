// The calibration run frame by frame (calibration_sequence.h) by a seated patient who follows
// the fixed schedule at 90 Hz (the default humanoid, the controllers held off the default):
// calibrated at the end of the sixth window with the hold measured, under a millimetre of
// tracking jitter too; a patient who never keeps still fails every attempt, naming the
// posture, and the sequence ends after the last one's outcome window; a patient who is
// restless in the first attempt only is calibrated in the second; a movement too small to
// measure the offset fails its attempt with the movement's name.
#include <QtTest>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "egoreach/core/simulation/default_humanoid.h"
#include "egoreach/core/tracking/calibration_sequence.h"

using namespace egoreach;
using namespace egoreach::tracking;

class TestCalibrationSequence : public QObject {
  Q_OBJECT
 private slots:
  void a_patient_following_the_schedule_is_calibrated();
  void a_restless_patient_fails_every_attempt();
  void a_second_attempt_succeeds();
  void a_movement_too_small_fails_its_attempt();
};

namespace {

constexpr double kRateHz = 90.0;
constexpr float kDeg = 3.14159265f / 180.0f;

struct Patient {
  Skeleton skeleton = simulation::make_default_humanoid(1.7f);
  Pose seated = simulation::make_seated_pose(skeleton);
  HeadsetModel worn;
  std::optional<PosturePerformer> performer;

  explicit Patient(const GripHold& hold, const PostureMotion& motion = {}) {
    worn = make_headset_model(skeleton, seated).value();
    hold_grips(hold, worn);
    performer.emplace(PosturePerformer::create(skeleton, seated, worn, motion).value());
  }
};

// Runs the sequence up to end_s; restless(t): the patient swings both arms instead.
struct Run {
  CalibrationSequence::State state = CalibrationSequence::State::kAsking;
  double ended_s = 0.0;
  std::string message;
  std::vector<std::pair<double, std::string>> failures;  // each attempt's failure
};

Run run(Patient& p, CalibrationSequence& sequence, double end_s,
        const std::function<bool(double)>& restless = {}, float jitter_m = 0.0f) {
  Run r;
  Pose pose = p.seated;
  std::mt19937 rng(3);
  std::normal_distribution<float> n(0.0f, 1.0f);
  CalibrationSequence::State last = sequence.state();
  for (int frame = 0; frame / kRateHz < end_s; ++frame) {
    const double t = frame / kRateHz;
    if (restless && restless(t)) {
      // Both arms swing forward and back at the shoulders, 1.5 times a second.
      (void)p.performer->pose_at(CalibrationPosture::kUpright, 0.0, pose);
      const float swing = 0.6f * static_cast<float>(std::sin(9.4 * t));
      for (const char* arm : {"LeftUpperArm", "RightUpperArm"}) {
        pose.local_rotations[p.skeleton.find(arm)] =
            glm::angleAxis(swing, glm::vec3(1, 0, 0)) * pose.local_rotations[p.skeleton.find(arm)];
      }
    } else {
      (void)follow_calibration_schedule(*p.performer, sequence.timing(), t, pose);
    }
    TrackedDevices devices = p.performer->devices_of(pose);
    for (DevicePose* d : {&devices.head, &devices.grip[kLeft], &devices.grip[kRight]})
      d->position_m += jitter_m * glm::vec3(n(rng), n(rng), n(rng));
    const CalibrationSequence::State state = sequence.update(t, devices);
    if (state == CalibrationSequence::State::kRetrying && last != state)
      r.failures.emplace_back(t, sequence.message());
    last = state;
    if (state == CalibrationSequence::State::kCalibrated ||
        state == CalibrationSequence::State::kFailed) {
      r.state = state;
      r.ended_s = t;
      r.message = sequence.message();
      return r;
    }
  }
  r.state = last;
  r.ended_s = end_s;
  return r;
}

}  // namespace

void TestCalibrationSequence::a_patient_following_the_schedule_is_calibrated() {
  const GripHold hold{0.015f, -0.01f, 15.0f * kDeg, -10.0f * kDeg, 20.0f * kDeg};
  for (const float jitter_m : {0.0f, 0.001f}) {
    Patient p(hold);
    CalibrationSequence sequence;
    const Run r = run(p, sequence, 200.0, {}, jitter_m);
    QVERIFY2(r.state == CalibrationSequence::State::kCalibrated,
             qPrintable(QString::fromStdString(r.message)));
    QVERIFY(r.failures.empty());
    // At the end of the sixth window of the first attempt.
    const double expected_s = kCalibrationPostureCount * sequence.timing().posture_s;
    QVERIFY2(std::abs(r.ended_s - expected_s) <= 1.0 / kRateHz + 1e-9,
             qPrintable(QString::number(r.ended_s)));
    const HeadsetCalibration& c = sequence.calibration();
    for (const int side : {kLeft, kRight}) {
      const GripOffset truth = held_grip_offset(nominal_grip_offset({}, side), hold);
      const float wrist_m = glm::distance(c.grips[side].wrist_in_grip_m, truth.wrist_in_grip_m);
      const float distal_deg =
          glm::degrees(std::acos(std::min(1.0f, glm::dot(c.grips[side].distal, truth.distal))));
      qInfo("jitter %.3f m, side %d: wrist off by %.4f m, forearm by %.2f degrees",
            double(jitter_m), side, double(wrist_m), double(distal_deg));
      QVERIFY(wrist_m < 0.003f && distal_deg < 1.5f);
    }
    // The proportions as from the postures performed all at once (calibration_postures.h).
    const HeadsetCalibration direct =
        calibrate_in_headset(p.performer->perform_all(200, kRateHz).value()).value();
    QVERIFY(std::abs(c.proportions.stature_m - direct.proportions.stature_m) < 0.005f);
    QVERIFY(std::abs(c.proportions.shoulder_width_m - direct.proportions.shoulder_width_m) <
            0.002f);
    QVERIFY(std::abs(c.proportions.upper_arm_m - direct.proportions.upper_arm_m) < 0.002f);
  }
}

void TestCalibrationSequence::a_restless_patient_fails_every_attempt() {
  Patient p({});
  CalibrationSequence sequence;
  const Run r = run(p, sequence, 200.0, [](double) { return true; });
  QVERIFY(r.state == CalibrationSequence::State::kFailed);
  const SequenceTiming& timing = sequence.timing();
  QCOMPARE(int(r.failures.size()), timing.max_attempts);
  for (int a = 0; a < timing.max_attempts; ++a) {
    // The first posture fails as its window closes.
    QVERIFY(std::abs(r.failures[a].first - (a * timing.attempt_s() + timing.posture_s)) <
            1.0 / kRateHz + 1e-9);
    QCOMPARE(QString::fromStdString(r.failures[a].second),
             QString("calibration, upright: not held still (under 5 cm/s for 30 frames): hold "
                     "it until the next instruction"));
  }
  // Ended once the last attempt's outcome was shown: after max_attempts attempts.
  QVERIFY(std::abs(r.ended_s - timing.max_attempts * timing.attempt_s()) < 1.0 / kRateHz + 1e-9);
  QCOMPARE(QString::fromStdString(r.message), QString::fromStdString(r.failures.back().second));
}

void TestCalibrationSequence::a_second_attempt_succeeds() {
  Patient p({0.01f, 0.0f, 0.0f, 10.0f * kDeg, 0.0f});
  CalibrationSequence sequence;
  const double attempt_s = sequence.timing().attempt_s();
  // Still in the first attempt's upright and arms out, restless in its touches.
  const Run r = run(p, sequence, 200.0, [&](double t) { return t >= 8.0 && t < attempt_s; });
  QVERIFY2(r.state == CalibrationSequence::State::kCalibrated,
           qPrintable(QString::fromStdString(r.message)));
  QCOMPARE(int(r.failures.size()), 1);
  QVERIFY2(
      r.failures[0].second.find("touch the left shoulder: not held still") != std::string::npos,
      r.failures[0].second.c_str());
  QCOMPARE(sequence.attempt(), 1);
  QVERIFY(std::abs(r.ended_s - (attempt_s + kCalibrationPostureCount * 4.0)) <
          1.0 / kRateHz + 1e-9);
}

void TestCalibrationSequence::a_movement_too_small_fails_its_attempt() {
  PostureMotion stiff;
  stiff.wrist_flexion_rad = 1.0f * kDeg;
  stiff.wrist_deviation_rad = 1.0f * kDeg;
  Patient p({}, stiff);
  SequenceTiming timing;
  timing.max_attempts = 1;
  CalibrationSequence sequence(timing);
  const Run r = run(p, sequence, 100.0);
  QVERIFY(r.state == CalibrationSequence::State::kFailed);
  QCOMPARE(int(r.failures.size()), 1);
  QVERIFY2(r.message.find("calibration, turn the wrists: the left hand turned") == 0,
           r.message.c_str());
}

QTEST_APPLESS_MAIN(TestCalibrationSequence)
#include "test_calibration_sequence.moc"
