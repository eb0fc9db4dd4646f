// Each game played end to end by the synthetic simulated patient through the real session
// runner, motion pipeline and game code, into an in-memory sink (the database path is
// tested by tests/app/test_cli_simulate_session.cpp): every trial arrives with both hand
// trajectories and per-reach metrics, the gain of every frame is the trial's and inside the
// safety limits, and the calibration game finds the patient's threshold.
#include <QtTest>

#include <cmath>
#include <memory>

#include "framework/frame_clock.h"
#include "framework/session_runner.h"
#include "framework/simulated_input.h"
#include "framework/simulated_subject.h"
#include "game_registry.h"
#include "memory_sink.h"

using namespace egoreach;
using namespace egoreach::games;

namespace {

struct Played {
  std::unique_ptr<SimulatedSubject> subject;
  testing::MemorySink sink;
  Result<SessionReport> report = make_error("not run");
};

// Plays one session of `game` by a patient with this profile.
std::unique_ptr<Played> play(const char* game, const simulation::PatientProfile& profile,
                             const Prescription& prescription, const GameParameters& parameters) {
  auto played = std::make_unique<Played>();
  auto subject = SimulatedSubject::synthetic(1.7f, profile);
  if (!subject) {
    played->report = Error{subject.error()};
    return played;
  }
  played->subject = std::move(subject).value();
  GameSetup setup;
  setup.body = &played->subject->body();
  setup.hand = profile.handedness;
  setup.parameters = parameters;
  setup.limits = prescription.limits;
  setup.seed = profile.seed;
  auto made = make_game(game, setup);
  if (!made) {
    played->report = Error{made.error()};
    return played;
  }
  SimulatedPatientInput input(played->subject->patient());
  FixedStepClock clock(90.0);
  SessionRunner runner(played->subject->body(), *made.value(), input, clock, played->sink);
  played->report = runner.run(prescription, profile.handedness);
  return played;
}

double summary_value(const SessionReport& report, const std::string& name) {
  for (const calibration::NamedValue& v : report.summary)
    if (v.name == name)
      return v.value;
  return std::nan("");
}

}  // namespace

class TestGamesPlay : public QObject {
  Q_OBJECT
 private slots:
  void each_game_end_to_end_data();
  void each_game_end_to_end();
  void gain_in_every_frame_stays_inside_the_limits_data();
  void gain_in_every_frame_stays_inside_the_limits();
  void calibration_finds_the_patients_threshold();
  void unknown_game_and_bad_parameters_are_refused();
};

void TestGamesPlay::each_game_end_to_end_data() {
  QTest::addColumn<QString>("game");
  QTest::addColumn<int>("hand");  // 0 right, 1 left (mirrored)
  for (const char* g : {"reaching", "self-touch", "calibration"}) {
    QTest::newRow((std::string(g) + " right").c_str()) << QString::fromUtf8(g) << 0;
    QTest::newRow((std::string(g) + " left").c_str()) << QString::fromUtf8(g) << 1;
  }
}

void TestGamesPlay::each_game_end_to_end() {
  QFETCH(QString, game);
  QFETCH(int, hand);
  simulation::PatientProfile profile;
  profile.seed = 11;
  profile.handedness = hand == 0 ? task::Handedness::kRight : task::Handedness::kLeft;
  profile.affected = hand == 0 ? simulation::AffectedSide::kRight : simulation::AffectedSide::kLeft;
  Prescription rx;
  rx.trials = 8;
  rx.policy = calibration::FixedGainPolicy{1.0};
  GameParameters parameters;
  if (game == QStringLiteral("calibration"))
    parameters = {{"hinder", 0.0}, {"sequences", 1.0}, {"familiarisation_trials", 1.0}};
  auto played = play(game.toStdString().c_str(), profile, rx, parameters);
  QVERIFY2(played->report.ok(), played->report.ok() ? "" : played->report.error().c_str());
  const SessionReport& report = played->report.value();
  QCOMPARE(report.trials, rx.trials);
  QCOMPARE(played->sink.trials.size(), std::size_t{8});
  QVERIFY(played->sink.ended);
  // The synthetic patient (affected arm, slower, shorter) still succeeds most trials at this
  // easy setting; a total failure would mean the game cannot be played.
  QVERIFY2(report.successes >= 6, qPrintable(QString::number(report.successes)));
  const std::size_t joints = static_cast<std::size_t>(played->subject->skeleton().joint_count());
  for (std::size_t i = 0; i < played->sink.trials.size(); ++i) {
    const TrialResult& t = played->sink.trials[i];
    QCOMPARE(t.index, static_cast<int>(i));
    QCOMPARE(t.record.handedness, profile.handedness);
    QVERIFY(!t.record.real_hand.empty());
    QCOMPARE(t.record.real_hand.size(), t.record.displayed_hand.size());
    QCOMPARE(t.record.trunk.size(), t.record.real_hand.size());
    if (!t.record.success)
      continue;
    QCOMPARE(t.record.reaches.size(), std::size_t{2});  // out to the target and back
    for (const task::ReachRecord& reach : t.record.reaches) {
      QVERIFY2(reach.real.has_value(), reach.real_error.c_str());
      QVERIFY2(reach.displayed.has_value(), reach.displayed_error.c_str());
      QVERIFY(reach.real->peak_speed_m_per_s > 0.05);
      QVERIFY(reach.real->path_length_ratio >= 1.0);
      QVERIFY(reach.real->sparc < 0.0);
    }
    // The reach's onset is at or after the target's appearance (the go signal).
    QVERIFY(*t.record.reaches[0].real->reaction_time_s >= 0.0);
    if (game == QStringLiteral("calibration"))
      QVERIFY(t.record.answer.has_value());
  }
  // Every frame carries the whole tracked and displayed skeleton, in time order.
  QVERIFY(!played->sink.frames.empty());
  for (std::size_t i = 0; i < played->sink.frames.size(); ++i) {
    QCOMPARE(played->sink.frames[i].tracked_joints, joints);
    QCOMPARE(played->sink.frames[i].avatar_joints, joints);
    if (i > 0)
      QVERIFY(played->sink.frames[i].time_s > played->sink.frames[i - 1].time_s);
  }
}

void TestGamesPlay::gain_in_every_frame_stays_inside_the_limits_data() {
  QTest::addColumn<QString>("game");
  QTest::addColumn<double>("proposed_db");
  QTest::addColumn<double>("previous_db");
  QTest::addColumn<double>("expected_db");
  // Limits: +2 dB amplification, 1 dB hindrance, 1.5 dB change from the previous session.
  // A fixed 5 dB after a 1 dB session: the change limit gives 1 + 1.5 = 2.5, the absolute
  // limit 2 dB wins. A fixed -4 dB after 0 dB: change gives -1.5, absolute -1 wins. A fixed
  // +1.5 after 1 dB: allowed as is.
  for (const char* g : {"reaching", "self-touch"}) {
    QTest::newRow((std::string(g) + " above").c_str()) << QString::fromUtf8(g) << 5.0 << 1.0 << 2.0;
    QTest::newRow((std::string(g) + " below").c_str())
        << QString::fromUtf8(g) << -4.0 << 0.0 << -1.0;
    QTest::newRow((std::string(g) + " inside").c_str())
        << QString::fromUtf8(g) << 1.5 << 1.0 << 1.5;
  }
  // The calibration's staircases start at 0 and 9 dB: every level above +2 is clamped.
  QTest::newRow("calibration") << QStringLiteral("calibration") << 0.0 << 0.0 << -99.0;
}

void TestGamesPlay::gain_in_every_frame_stays_inside_the_limits() {
  QFETCH(QString, game);
  QFETCH(double, proposed_db);
  QFETCH(double, previous_db);
  QFETCH(double, expected_db);
  simulation::PatientProfile profile;
  profile.seed = 4;
  Prescription rx;
  rx.trials = 6;
  rx.limits = {2.0, 1.0, 1.5};
  rx.policy = calibration::FixedGainPolicy{proposed_db};
  rx.gain_inputs.history = {{previous_db, 10, 7}};
  GameParameters parameters;
  if (game == QStringLiteral("calibration"))
    parameters = {{"sequences", 1.0}, {"familiarisation_trials", 2.0}};
  auto played = play(game.toStdString().c_str(), profile, rx, parameters);
  QVERIFY2(played->report.ok(), played->report.ok() ? "" : played->report.error().c_str());
  const auto& frames = played->sink.frames;
  QVERIFY(frames.size() > 100);
  bool at_ceiling = false;
  for (const testing::RecordedFrame& f : frames) {
    QVERIFY2(f.gain_db <= 2.0 + 1e-12 && f.gain_db >= -1.0 - 1e-12,
             qPrintable(QString::number(f.gain_db)));
    // The frame's gain is the gain its trial recorded.
    QCOMPARE(f.gain_db, played->sink.trials[static_cast<std::size_t>(f.trial)].record.gain_db);
    if (expected_db != -99.0)
      QCOMPARE(f.gain_db, expected_db);
    at_ceiling = at_ceiling || f.gain_db == 2.0;
  }
  if (expected_db != -99.0) {
    QCOMPARE(played->report.value().gain.gain_db, expected_db);
    QCOMPARE(played->report.value().gain.limited, expected_db != proposed_db);
  } else {
    // The second familiarisation trial asks for the large gain: it is shown at the ceiling.
    QVERIFY(at_ceiling);
  }
}

void TestGamesPlay::calibration_finds_the_patients_threshold() {
  // A patient whose "no" rate crosses 50 % at 3 dB of amplification (spread 1 dB, 2 % guess
  // and lapse), calibrated with the thesis staircases of two target orders from 0 and 9 dB
  // (4 staircases, at most 80 trials). The maximum-likelihood fit on the ~80 answered trials
  // has a standard error of about 0.25 dB at this spread: the bound 1 dB is four of them.
  // The thesis's reversal mean is only checked to be in the patient's range: with 20 trials
  // per staircase, those starting at 9 dB spend most of them descending, so their last
  // reversals sit above the threshold (the reason the product fits all trials).
  simulation::PatientProfile profile;
  profile.seed = 21;
  profile.amplification_detection = {3.0, 1.0, 0.02, 0.02};
  Prescription rx;
  rx.trials = 200;  // the run ends first
  rx.limits = {12.0, 3.0, 1.0};
  GameParameters parameters = {{"hinder", 0.0}, {"sequences", 2.0}};
  auto played = play("calibration", profile, rx, parameters);
  QVERIFY2(played->report.ok(), played->report.ok() ? "" : played->report.error().c_str());
  const SessionReport& report = played->report.value();
  QVERIFY2(report.trials < rx.trials, "the calibration run must end by itself");
  const double fit = summary_value(report, "amplification_jnd_fit_db");
  const double reversals = summary_value(report, "amplification_jnd_reversals_db");
  qInfo("fit %.3f dB, reversals %.3f dB, %d trials", fit, reversals, report.trials);
  QVERIFY2(std::abs(fit - 3.0) < 1.0, qPrintable(QString::number(fit)));
  QVERIFY2(reversals > 1.0 && reversals < 6.0, qPrintable(QString::number(reversals)));
  QVERIFY(summary_value(report, "amplification_jnd_fit_se_db") < 0.6);
  // Every trial's gain was a level of the amplification sign, inside its 12 dB limit.
  for (const TrialResult& t : played->sink.trials)
    QVERIFY(t.record.gain_db >= 0.0 && t.record.gain_db <= 12.0);
}

void TestGamesPlay::unknown_game_and_bad_parameters_are_refused() {
  simulation::PatientProfile profile;
  auto subject = SimulatedSubject::synthetic(1.7f, profile);
  QVERIFY(subject.ok());
  GameSetup setup;
  setup.body = &subject.value()->body();
  auto unknown = make_game("tetris", setup);
  QVERIFY(!unknown.ok());
  QVERIFY(QString::fromStdString(unknown.error()).contains(QStringLiteral("self-touch")));
  setup.parameters = {{"time_limit_s", -1.0}};
  auto bad = make_game("reaching", setup);
  QVERIFY(!bad.ok());
  QVERIFY(QString::fromStdString(bad.error()).contains(QStringLiteral("time_limit_s")));
  setup.parameters = {{"no_such_parameter", 1.0}};
  QVERIFY(!make_game("self-touch", setup).ok());
  setup.parameters = {{"amplify", 0.0}, {"hinder", 0.0}};
  QVERIFY(!make_game("calibration", setup).ok());
  QVERIFY(!SimulatedSubject::synthetic(0.1f, profile).ok());
  // A session with no trials is refused before anything is played.
  setup.parameters = {};
  auto game = make_game("reaching", setup);
  QVERIFY(game.ok());
  SimulatedPatientInput input(subject.value()->patient());
  FixedStepClock clock;
  testing::MemorySink sink;
  SessionRunner runner(subject.value()->body(), *game.value(), input, clock, sink);
  Prescription rx;
  rx.trials = 0;
  QVERIFY(!runner.run(rx, task::Handedness::kRight).ok());
  QVERIFY(sink.frames.empty());
}

QTEST_APPLESS_MAIN(TestGamesPlay)
#include "test_games_play.moc"
