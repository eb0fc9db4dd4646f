#pragma once
// The session runner: one session of one game, frame by frame on an injected clock.
// At the start it asks the gain policy for the session's gain (decide_session_gain with the
// therapist's safety limits). Each trial runs at that gain, or, for a procedure that sets
// its own stimulus (the calibration), at the stimulus clamped to the safety limits; a
// prescribed exponential or cosine shape replaces the uniform gain outside procedures. Every
// frame: the input observes the scene and gives the tracked pose; the motion pipeline
// distorts it at the trial's gain; the displayed body and the hand's self-contact are
// computed; the game updates; the sink receives the frame. Each finished trial gets its
// kinematic metrics (real and displayed hands) and goes to the sink.
// Units: seconds, metres, dB; frame: world.

#include <string>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/metrics/reach_metrics.h"
#include "egoreach/core/result.h"
#include "egoreach/core/skeleton/skeleton.h"
#include "framework/frame_clock.h"
#include "framework/frame_presenter.h"
#include "framework/game.h"
#include "framework/input_source.h"
#include "framework/prescription.h"
#include "framework/trial_sink.h"

namespace egoreach::games {

struct RunnerOptions {
  metrics::MetricsOptions metrics;      // the rules the trial metrics are computed with
  FramePresenter* presenter = nullptr;  // what shows each frame; none headless
};

class SessionRunner {
 public:
  // Everything must outlive the runner; `body` is built for input.skeleton().
  SessionRunner(const BodyModel& body, Game& game, InputSource& input, FrameClock& clock,
                TrialSink& sink, const RunnerOptions& options = {});

  // Runs the whole session. Errors: an invalid prescription or gain decision, a trial the
  // game cannot start, a trial the game never ends (max_trial_s), a sink failure, a clock
  // or presenter that can go no further (the headset's session ended); the trials already
  // handed to the sink stay there.
  Result<SessionReport> run(const Prescription& prescription, task::Handedness hand);

 private:
  const BodyModel& body_;
  Game& game_;
  InputSource& input_;
  FrameClock& clock_;
  TrialSink& sink_;
  RunnerOptions options_;
};

}  // namespace egoreach::games
