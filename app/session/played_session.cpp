#include "session/played_session.h"

#include <chrono>
#include <cmath>

#include "framework/session_runner.h"
#include "game_registry.h"
#include "session/database_trial_sink.h"

namespace egoreach::session {

Result<SessionResult> run_session(const db::Database& database, const db::Principal& who,
                                  const SessionOptions& options, PlayMode& mode) {
  auto plan = plan_session(database, who, options.patient_id, options.trials, options.seed);
  if (!plan)
    return Error{plan.error()};
  const SessionPlan& p = plan.value();
  if (Status ready = mode.prepare(p); !ready)
    return Error{ready.error()};
  const Skeleton& skeleton = mode.input().skeleton();

  games::GameSetup setup;
  setup.body = &mode.body();
  setup.hand = p.profile.handedness;
  setup.parameters = options.parameters;
  setup.limits = p.prescription.limits;
  setup.seed = options.seed;
  auto game = games::make_game(options.game, setup);
  if (!game)
    return Error{game.error()};

  SinkOptions sink_options;
  sink_options.patient_id = options.patient_id;
  sink_options.program_id = p.program_id;
  sink_options.game = options.game;
  sink_options.session_start_ms =
      options.session_start_ms.value_or(std::chrono::duration_cast<std::chrono::milliseconds>(
                                            std::chrono::system_clock::now().time_since_epoch())
                                            .count());
  sink_options.joint_count = static_cast<std::uint16_t>(skeleton.joint_count());
  sink_options.skeleton = skeleton;
  sink_options.progress = options.progress;
  auto sink = DatabaseTrialSink::start(database, who, sink_options);
  if (!sink)
    return Error{sink.error()};

  games::RunnerOptions runner_options;
  runner_options.presenter = mode.presenter();
  games::SessionRunner runner(mode.body(), *game.value(), mode.input(), mode.clock(), *sink.value(),
                              runner_options);
  auto report = runner.run(p.prescription, setup.hand);
  if (!report) {
    const std::optional<std::string> interruption = mode.interruption();
    const Status ended = interruption ? sink.value()->interrupt() : sink.value()->abort();
    mode.finish();
    std::string message = report.error();
    if (interruption) {
      message += "; the session is marked interrupted after " +
                 std::to_string(sink.value()->committed()) + " committed trial(s)";
    }
    if (!ended)
      message += "; " + ended.error();
    return make_error(message);
  }
  mode.finish();
  SessionResult result;
  result.session_id = sink.value()->session_id();
  result.report = std::move(report).value();
  result.dropped_frames = sink.value()->dropped_frames();
  if (options.game == "calibration") {
    // The body the session played (measured, or Drillis & Contini's ratios of the height);
    // the eye height in their proportion of the stature.
    db::CalibrationData body;
    body.shoulder_width_m = p.body.shoulder_width_m;
    body.left_arm_length_m = body.right_arm_length_m = p.body.upper_arm_m + p.body.forearm_m;
    body.eye_height_m = 0.936 * p.body.stature_m;
    auto stored = store_calibration_result(database, who, options.patient_id, result.session_id,
                                           result.report, body);
    if (!stored)
      return Error{stored.error()};
    result.calibration = stored.value();  // empty after familiarisation only
  }
  return result;
}

void print_session_summary(std::FILE* out, const SessionResult& result) {
  const games::SessionReport& r = result.report;
  std::fprintf(out, "session %lld %s: %d trials, %d successes, gain %.2f dB (%s)\n",
               static_cast<long long>(result.session_id), r.game.c_str(), r.trials, r.successes,
               r.gain.gain_db, r.gain.policy.c_str());
  for (const calibration::NamedValue& v : r.summary)
    std::fprintf(out, "%s %.4g %s\n", v.name.c_str(), v.value, v.unit.c_str());
  if (result.calibration) {
    const calibration::Censoring censoring = result.calibration->censoring;
    std::fprintf(out, "stored calibration %lld: jnd %.3g dB (x%.2f) se %.2g dB%s%s\n",
                 static_cast<long long>(result.calibration->calibration_id),
                 result.calibration->jnd_db, std::pow(10.0, result.calibration->jnd_db / 10.0),
                 result.calibration->se_db,
                 censoring == calibration::Censoring::none ? "" : " censored ",
                 calibration::to_string(censoring));
  }
  std::fflush(out);
}

}  // namespace egoreach::session
