#include "framework/session_runner.h"

#include <algorithm>
#include <vector>

#include "egoreach/core/pipeline/motion_pipeline.h"
#include "egoreach/core/task/self_contact.h"

namespace egoreach::games {

double clamp_to_limits(double gain_db, const calibration::SafetyLimits& limits) {
  return std::clamp(gain_db, -limits.max_hindrance_db, limits.max_amplification_db);
}

SessionRunner::SessionRunner(const BodyModel& body, Game& game, InputSource& input,
                             FrameClock& clock, TrialSink& sink, const RunnerOptions& options)
    : body_(body), game_(game), input_(input), clock_(clock), sink_(sink), options_(options) {}

Result<SessionReport> SessionRunner::run(const Prescription& prescription, task::Handedness hand) {
  if (prescription.trials < 1)
    return make_error("session: the prescription has no trials");
  if (!(prescription.max_trial_s > 0.0))
    return make_error("session: max_trial_s must be positive");
  SessionReport report;
  report.game = std::string(game_.name());
  if (game_.stimulus_gain_db()) {
    // A procedure (the calibration's staircases) sets every trial's level itself, inside the
    // safety limits: the session's gain policy has nothing to decide (and a JND-relative
    // policy could not, before the first calibration).
    report.gain.policy = "procedure";
    report.gain.reason = std::string(game_.name()) +
                         ": each trial's level comes from its procedure, within the safety limits";
  } else {
    auto decision = calibration::decide_session_gain(prescription.policy, prescription.limits,
                                                     prescription.gain_inputs);
    if (!decision)
      return Error{"session: " + decision.error()};
    report.gain = decision.value();
  }

  const Skeleton& skeleton = input_.skeleton();
  PipelineSettings settings;
  MotionPipeline pipeline(skeleton, body_, settings);
  Pose tracked = make_rest_pose(skeleton);
  Pose avatar = make_rest_pose(skeleton);
  BodyState displayed(body_);
  EgocentricCoordinates scratch;
  reserve_coordinates(body_, scratch);
  const Effector effector = task::reaching_hand(hand);
  const int e = static_cast<int>(effector);
  const int chest = static_cast<int>(HumanoidJoint::kChest);
  task::HandSample last_hand;

  // One frame of the loop, up to the game: input, pipeline, displayed body, contact.
  const auto step = [&](double time_s, int trial) {
    input_.observe(game_.scene(), last_hand, time_s);
    input_.pose_at(time_s, tracked);
    const FrameReport& frame_report =
        pipeline.run(tracked, time_s, avatar, input_.tracking_valid(time_s));
    displayed.update(body_, pipeline.avatar_global());
    const task::SelfContact contact =
        task::detect_self_contact(body_, displayed, effector, scratch);
    GameFrame frame;
    frame.time_s = time_s;
    frame.tracked = &pipeline.tracked_body();
    frame.displayed = &displayed;
    frame.hand = task::hand_sample(body_, displayed, effector, contact.gap_m);
    frame.real_palm_world_m = frame_report.effectors[e].real_goal_world_m;
    frame.displayed_palm_world_m = frame_report.effectors[e].avatar_goal_world_m;
    frame.trunk_world_m = pipeline.tracked_body().humanoid_pos_world_m[chest];
    frame.gain_db = pipeline.settings().distortion.gain_db;
    last_hand = frame.hand;
    sink_.on_frame(
        {time_s, frame.gain_db, trial, pipeline.tracked_global(), pipeline.avatar_global()});
    return frame;
  };

  // Shows the frame the game just updated, when something shows frames.
  const auto present = [&](const GameFrame& frame) -> Status {
    if (options_.presenter == nullptr)
      return {};
    PresentedFrame shown;
    shown.time_s = frame.time_s;
    shown.scene = &game_.scene();
    shown.body = &body_;
    shown.tracked = frame.tracked;
    shown.displayed = frame.displayed;
    shown.avatar_global = pipeline.avatar_global();
    shown.tracked_global = pipeline.tracked_global();
    shown.gain_db = frame.gain_db;
    return options_.presenter->present(shown);
  };

  for (int index = 0; index < prescription.trials && !game_.finished(); ++index) {
    const std::optional<double> stimulus = game_.stimulus_gain_db();
    const double gain_db =
        stimulus ? clamp_to_limits(*stimulus, prescription.limits) : report.gain.gain_db;
    pipeline.set_distortion(!stimulus && prescription.shape ? *prescription.shape
                                                            : Distortion::linear_gain(gain_db));
    const Result<double> start = clock_.next_frame_s();
    if (!start)
      return Error{"session: " + start.error()};
    const double start_s = start.value();
    const GameFrame first = step(start_s, index);
    if (Status started = game_.start_trial({index, gain_db, start_s, &pipeline.tracked_body()});
        !started)
      return Error{"session: trial " + std::to_string(index + 1) + ": " + started.error()};
    if (Status shown = present(first); !shown)
      return Error{"session: " + shown.error()};
    // Once the game asks its question, frames go on (the patient sees the panel and points
    // at an answer) without updating the game until the input answers.
    bool asking = false;
    for (;;) {
      const Result<double> next = clock_.next_frame_s();
      if (!next)
        return Error{"session: " + next.error()};
      const double time_s = next.value();
      if (time_s - start_s > prescription.max_trial_s)
        return make_error("session: trial " + std::to_string(index + 1) + " of " + report.game +
                          " did not end within " + std::to_string(prescription.max_trial_s) + " s");
      const GameFrame frame = step(time_s, index);
      TrialPhase phase = asking ? TrialPhase::kQuestion : game_.update(frame);
      if (Status shown = present(frame); !shown)
        return Error{"session: " + shown.error()};
      if (phase == TrialPhase::kQuestion) {
        asking = true;
        if (const auto answer = input_.answer_question(gain_db, time_s)) {
          game_.answer(*answer, time_s);
          phase = TrialPhase::kOver;
        }
      }
      if (phase == TrialPhase::kOver) {
        report.end_time_s = time_s;
        break;
      }
    }
    TrialResult result;
    result.index = index;
    result.game = report.game;
    result.record = game_.end_trial();
    task::compute_trial_metrics(result.record, options_.metrics);
    ++report.trials;
    if (result.record.success)
      ++report.successes;
    if (Status sunk = sink_.on_trial(result); !sunk)
      return Error{"session: trial " + std::to_string(index + 1) + ": " + sunk.error()};
  }
  report.summary = game_.summary();
  if (Status ended = sink_.on_session_end(report); !ended)
    return Error{"session: " + ended.error()};
  return report;
}

}  // namespace egoreach::games
