// The session runner's seams for shown sessions: every frame the clock gives is presented
// once, after the game's update, in order; a question the input answers only after some
// frames keeps the frames (and the recording) going until then, and the answer lands at the
// frame it was given; a clock that can go no further stops the session with its reason, the
// trials finished before it kept and the session not ended.
#include <QtTest>

#include <memory>
#include <optional>
#include <vector>

#include "framework/frame_clock.h"
#include "framework/frame_presenter.h"
#include "framework/session_runner.h"
#include "framework/simulated_input.h"
#include "framework/simulated_subject.h"
#include "game_registry.h"
#include "memory_sink.h"

using namespace egoreach;
using namespace egoreach::games;

namespace {

struct Presented {
  double time_s = 0.0;
  bool question = false;
  int active = -1;
  std::size_t avatar_joints = 0;
};

class RecordingPresenter final : public FramePresenter {
 public:
  Status present(const PresentedFrame& frame) override {
    frames.push_back({frame.time_s, !frame.scene->question.empty(), frame.scene->active,
                      frame.avatar_global.size()});
    return {};
  }
  std::vector<Presented> frames;
};

// The fixed clock, remembering every time it gave; after `frames` frames, no more.
class CountingClock final : public FrameClock {
 public:
  explicit CountingClock(int frames = 1 << 30) : left_(frames) {}
  Result<double> next_frame_s() override {
    if (left_-- <= 0)
      return make_error("the display went away");
    auto t = inner_.next_frame_s();
    given.push_back(t.value());
    return t;
  }
  std::vector<double> given;

 private:
  FixedStepClock inner_{90.0};
  int left_;
};

// The simulated patient, answering each question only at its `delay`-th poll.
class SlowAnswers final : public InputSource {
 public:
  SlowAnswers(SimulatedPatientInput& inner, int delay) : inner_(inner), delay_(delay) {}
  const Skeleton& skeleton() const override { return inner_.skeleton(); }
  void observe(const Scene& scene, const task::HandSample& hand, double time_s) override {
    inner_.observe(scene, hand, time_s);
  }
  void pose_at(double time_s, Pose& pose) override { inner_.pose_at(time_s, pose); }
  std::optional<calibration::Answer> answer_question(double gain_db, double time_s) override {
    if (polls_.empty() || polls_.back().size() == static_cast<std::size_t>(delay_))
      polls_.emplace_back();
    polls_.back().push_back(time_s);
    if (polls_.back().size() < static_cast<std::size_t>(delay_))
      return std::nullopt;
    return inner_.answer_question(gain_db, time_s);
  }
  std::vector<std::vector<double>> polls_;  // per question, the times it was asked

 private:
  SimulatedPatientInput& inner_;
  int delay_;
};

struct Session {
  std::unique_ptr<SimulatedSubject> subject;
  std::unique_ptr<Game> game;
  testing::MemorySink sink;
};

std::unique_ptr<Session> make_session(const char* name) {
  auto s = std::make_unique<Session>();
  simulation::PatientProfile profile;
  s->subject = std::move(SimulatedSubject::synthetic(1.7f, profile)).value();
  GameSetup setup;
  setup.body = &s->subject->body();
  setup.hand = profile.handedness;
  GameParameters parameters;
  if (std::string(name) == "calibration")
    parameters = {{"familiarisation_trials", 0.0}, {"sequences", 1.0}, {"hinder", 0.0}};
  setup.parameters = parameters;
  s->game = std::move(make_game(name, setup)).value();
  return s;
}

}  // namespace

class TestSessionRunner : public QObject {
  Q_OBJECT
 private slots:
  void every_frame_is_presented_once_after_the_update();
  void a_slow_answer_keeps_the_frames_going();
  void a_clock_that_stops_ends_the_session_with_its_trials();
};

void TestSessionRunner::every_frame_is_presented_once_after_the_update() {
  auto s = make_session("reaching");
  SimulatedPatientInput input(s->subject->patient());
  CountingClock clock;
  RecordingPresenter presenter;
  RunnerOptions options;
  options.presenter = &presenter;
  SessionRunner runner(s->subject->body(), *s->game, input, clock, s->sink, options);
  Prescription prescription;
  prescription.trials = 3;
  auto report = runner.run(prescription, task::Handedness::kRight);
  QVERIFY2(report.ok(), report.ok() ? "" : report.error().c_str());
  QCOMPARE(report.value().trials, 3);
  QCOMPARE(presenter.frames.size(), clock.given.size());
  QCOMPARE(s->sink.frames.size(), clock.given.size());
  for (std::size_t i = 0; i < clock.given.size(); ++i) {
    QCOMPARE(presenter.frames[i].time_s, clock.given[i]);
    QCOMPARE(s->sink.frames[i].time_s, clock.given[i]);
    QCOMPARE(presenter.frames[i].avatar_joints,
             static_cast<std::size_t>(s->subject->skeleton().joint_count()));
  }
  // After the update: the first frame of each trial already shows its first target.
  int shown_first = 0;
  for (std::size_t i = 0; i < clock.given.size(); ++i) {
    if (i == 0 || s->sink.frames[i].trial != s->sink.frames[i - 1].trial)
      shown_first += presenter.frames[i].active == 0 ? 1 : 0;
  }
  QCOMPARE(shown_first, 3);
}

void TestSessionRunner::a_slow_answer_keeps_the_frames_going() {
  constexpr int kDelay = 45;  // half a second of frames
  Prescription prescription;
  prescription.trials = 3;
  auto s = make_session("calibration");
  SimulatedPatientInput inner(s->subject->patient());
  SlowAnswers input(inner, kDelay);
  CountingClock clock;
  RecordingPresenter presenter;
  RunnerOptions options;
  options.presenter = &presenter;
  SessionRunner runner(s->subject->body(), *s->game, input, clock, s->sink, options);
  auto report = runner.run(prescription, task::Handedness::kRight);
  QVERIFY2(report.ok(), report.ok() ? "" : report.error().c_str());
  QVERIFY(report.value().trials >= 1);
  QCOMPARE(static_cast<int>(input.polls_.size()), report.value().trials);
  QCOMPARE(s->sink.trials.size(), input.polls_.size());
  for (std::size_t i = 0; i < input.polls_.size(); ++i) {
    const std::vector<double>& polls = input.polls_[i];
    // One poll per frame, frame after frame...
    QCOMPARE(static_cast<int>(polls.size()), kDelay);
    for (std::size_t k = 1; k < polls.size(); ++k)
      QVERIFY(std::abs(polls[k] - polls[k - 1] - 1.0 / 90.0) < 1e-9);
    // ...each of them shown with the question and recorded...
    int shown = 0, recorded = 0;
    for (const Presented& p : presenter.frames) {
      if (p.time_s >= polls.front() && p.time_s <= polls.back()) {
        QVERIFY(p.question);
        ++shown;
      }
    }
    for (const testing::RecordedFrame& f : s->sink.frames)
      recorded += f.time_s >= polls.front() && f.time_s <= polls.back() ? 1 : 0;
    QCOMPARE(shown, kDelay);
    QCOMPARE(recorded, kDelay);
    // ...without updating the game (its hand samples stop when the question comes), and the
    // answer lands at the frame it was given.
    const task::TrialRecord& r = s->sink.trials[i].record;
    QVERIFY(r.answer.has_value() && r.answered_s.has_value());
    QCOMPARE(*r.answered_s, polls.back());
    QVERIFY(!r.real_hand.empty());
    QVERIFY(r.real_hand.back().time_s <= polls.front());
  }
}

void TestSessionRunner::a_clock_that_stops_ends_the_session_with_its_trials() {
  auto s = make_session("reaching");
  SimulatedPatientInput input(s->subject->patient());
  // Enough frames for some trials, not for all.
  CountingClock probe;
  {
    auto reference = make_session("reaching");
    SimulatedPatientInput reference_input(reference->subject->patient());
    SessionRunner runner(reference->subject->body(), *reference->game, reference_input, probe,
                         reference->sink);
    Prescription two;
    two.trials = 2;
    QVERIFY(runner.run(two, task::Handedness::kRight).ok());
  }
  CountingClock clock(static_cast<int>(probe.given.size()) + 5);
  SessionRunner runner(s->subject->body(), *s->game, input, clock, s->sink);
  Prescription prescription;
  prescription.trials = 10;
  auto report = runner.run(prescription, task::Handedness::kRight);
  QVERIFY(!report.ok());
  QVERIFY2(report.error().find("the display went away") != std::string::npos,
           report.error().c_str());
  QCOMPARE(s->sink.trials.size(), std::size_t{2});
  QVERIFY(!s->sink.ended);
}

QTEST_APPLESS_MAIN(TestSessionRunner)
#include "test_session_runner.moc"
