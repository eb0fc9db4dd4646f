#include "session/played_session.h"

#include <chrono>
#include <cmath>

#include "egoreach/db/sessions.h"
#include "framework/session_runner.h"
#include "game_registry.h"
#include "session/announcing_input.h"
#include "session/database_trial_sink.h"
#include "session/progress_lines.h"
#include "session/stoppable_clock.h"

namespace egoreach::session {

namespace {

// A planned session this process may play, or why not (naming the session).
Result<db::Session> planned_session(const db::Database& database, const db::Principal& who,
                                    const SessionOptions& options) {
  const std::string name = "session " + std::to_string(*options.session_id);
  auto found = db::SessionRepository(database).get(who, *options.session_id);
  if (!found)
    return make_error(name + ": " + found.error());
  const db::Session& s = found.value();
  if (s.patient_id != options.patient_id) {
    return make_error(name + " is a session of patient " + std::to_string(s.patient_id) +
                      ", not of patient " + std::to_string(options.patient_id) + " (--patient)");
  }
  if (s.game != options.game) {
    return make_error(name + " is a session of game '" + s.game + "', not of '" + options.game +
                      "' (--game)");
  }
  if (s.status != db::SessionStatus::kPlanned || !s.planned_trials || !s.gain_db) {
    return make_error(
        name + " is not planned (it is " + std::string(db::session_status_name(s.status)) +
        "): only a session the dashboard planned and nobody played yet can be played");
  }
  return found;
}

}  // namespace

Result<SessionResult> run_session(const db::Database& database, const db::Principal& who,
                                  const SessionOptions& options, PlayMode& mode) {
  std::optional<db::Session> planned;
  if (options.session_id) {
    auto found = planned_session(database, who, options);
    if (!found)
      return Error{found.error()};
    planned = std::move(found).value();
  }
  auto plan = plan_session(database, who, options.patient_id, options.trials, options.seed);
  if (!plan)
    return Error{plan.error()};
  SessionPlan& p = plan.value();
  calibration::GainDecision planned_gain;
  if (planned) {
    // What the session was planned with, not what the program says now. The planned gain
    // was decided from these same inputs and limits, so the fixed policy keeps it (unless
    // the limits were tightened since: they win).
    p.program_id = planned->program_id;
    p.prescription.trials = *planned->planned_trials;
    p.prescription.policy = calibration::FixedGainPolicy{*planned->gain_db};
    planned_gain.gain_db = *planned->gain_db;
    planned_gain.policy = planned->gain_policy;
    planned_gain.reason = planned->gain_reason;
  }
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
  sink_options.planned_session_id = options.session_id;
  sink_options.trials = p.prescription.trials;
  auto sink = DatabaseTrialSink::start(database, who, sink_options);
  if (!sink)
    return Error{sink.error()};
  if (planned && options.progress != nullptr) {
    print_session_line(options.progress, sink.value()->session_id(), options.game,
                       p.prescription.trials, planned_gain);
  }

  games::RunnerOptions runner_options;
  runner_options.presenter = mode.presenter();
  StoppableClock clock(mode.clock(), options.stop);
  DatabaseTrialSink* announcer = sink.value().get();
  AnnouncingInput input(mode.input(), [announcer](const games::SceneTarget& target) {
    announcer->announce_target(target);
  });
  games::SessionRunner runner(mode.body(), *game.value(), input, clock, *sink.value(),
                              runner_options);
  auto report = runner.run(p.prescription, setup.hand);
  if (!report && clock.stopped()) {
    // A stop request is a normal end: the committed trials are the session.
    const Status ended = sink.value()->stop();
    mode.finish();
    if (!ended)
      return make_error(report.error() + "; " + ended.error());
    SessionResult result;
    result.session_id = sink.value()->session_id();
    result.stopped = true;
    result.report.game = options.game;
    result.report.trials = sink.value()->committed();
    result.report.gain = planned_gain;
    result.dropped_frames = sink.value()->dropped_frames();
    return result;
  }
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
  SessionResult result;
  result.session_id = sink.value()->session_id();
  result.report = std::move(report).value();
  result.dropped_frames = sink.value()->dropped_frames();
  if (!options.questionnaires.empty()) {
    auto asked = run_questionnaires(database, who, options.patient_id, result.session_id,
                                    options.questionnaires, options.language, mode, options.stop);
    if (!asked) {
      mode.finish();
      return Error{asked.error()};
    }
    result.questionnaires = std::move(asked).value();
  }
  mode.finish();
  if (options.game == "calibration") {
    // The body the session played: measured for it by the mode, or the record's.
    std::optional<db::CalibrationData> measured;
    if (const std::optional<tracking::BodyProportions> proportions = mode.measured_body())
      measured = calibration_body(*proportions);
    auto stored = store_calibration_result(database, who, options.patient_id, result.session_id,
                                           result.report, measured, calibration_body(p.body));
    if (!stored)
      return Error{stored.error()};
    result.calibration = stored.value();  // empty after familiarisation only
  }
  return result;
}

void print_session_summary(std::FILE* out, const SessionResult& result) {
  const games::SessionReport& r = result.report;
  if (result.stopped) {
    std::fprintf(out, "session %lld %s: stopped on request after %d committed trial(s)\n",
                 static_cast<long long>(result.session_id), r.game.c_str(), r.trials);
    std::fflush(out);
    return;
  }
  std::fprintf(out, "session %lld %s: %d trials, %d successes, gain %.2f dB (%s)\n",
               static_cast<long long>(result.session_id), r.game.c_str(), r.trials, r.successes,
               r.gain.gain_db, r.gain.policy.c_str());
  for (const calibration::NamedValue& v : r.summary)
    std::fprintf(out, "%s %.4g %s\n", v.name.c_str(), v.value, v.unit.c_str());
  if (result.questionnaires) {
    for (const StoredQuestionnaire& q : result.questionnaires->stored)
      std::fprintf(out, "stored questionnaire %s response %lld\n", q.instrument.c_str(),
                   static_cast<long long>(q.response_id));
  }
  if (result.calibration) {
    const calibration::Censoring censoring = result.calibration->censoring;
    // A fit the answers cannot bound on both sides has no standard error (not finite).
    char se[32] = "se not estimated";
    if (std::isfinite(result.calibration->se_db))
      std::snprintf(se, sizeof se, "se %.2g dB", result.calibration->se_db);
    std::fprintf(out, "stored calibration %lld: jnd %.3g dB (x%.2f) %s%s%s\n",
                 static_cast<long long>(result.calibration->calibration_id),
                 result.calibration->jnd_db, std::pow(10.0, result.calibration->jnd_db / 10.0), se,
                 censoring == calibration::Censoring::none ? "" : " censored ",
                 calibration::to_string(censoring));
  }
  std::fflush(out);
}

}  // namespace egoreach::session
