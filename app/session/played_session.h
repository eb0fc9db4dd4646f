#pragma once
// One session of one game, whatever plays it: the plan from the database (session_plan.h),
// the game, the database-backed sink (database_trial_sink.h) and the session runner. A
// PlayMode brings what differs: the patient (the input, its skeleton and body model), the
// clock and what shows the frames: a simulated patient headless (headless_session.h), a
// headset or the desktop window (app/play).
//
// Nothing is written before the mode is ready: a mode that cannot start (no OpenXR runtime,
// no display) fails before the session exists (a planned session stays planned). A session
// the mode stops early (the runtime ended or lost it, the window was closed) keeps its
// committed trials and ends 'interrupted'; one a stop request ends (SessionOptions::stop)
// drops the trial under way, keeps the committed ones and ends 'stopped'; one that fails
// otherwise ends 'aborted'.
// A session planned ahead (SessionOptions::session_id, the dashboard's) must be planned, of
// this patient and this game; it is claimed (once: another process may not play it too)
// and played with its trials and its gain, with JSON progress lines (progress_lines.h).
// Questionnaires asked (SessionOptions::questionnaires) follow the last trial, before the
// mode finishes (questionnaire_phase.h); a session that did not complete asks none.

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/instruments/instrument.h"
#include "egoreach/core/tracking/headset_calibration.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"
#include "framework/frame_clock.h"
#include "framework/frame_presenter.h"
#include "framework/game_parameters.h"
#include "framework/input_source.h"
#include "framework/trial_sink.h"
#include "session/calibration_result.h"
#include "session/questionnaire_phase.h"
#include "session/session_plan.h"

namespace egoreach::session {

// The most trials one session may be asked for (--trials): a clinical session has tens.
inline constexpr int kMaxSessionTrials = 1000;

struct SessionOptions {
  std::int64_t patient_id = 0;
  std::string game;
  std::optional<int> trials;  // default: the program's trials per session
  std::uint64_t seed = 1;
  std::optional<std::int64_t> session_start_ms;  // default: now
  games::GameParameters parameters;
  std::FILE* progress = stdout;  // "committed trial <n>" lines, or JSON for a planned session
  std::optional<std::int64_t> session_id;   // a planned session to claim and play
  const std::atomic<bool>* stop = nullptr;  // once true, the session stops at the next frame
  // Asked after the last trial, in order (each one a QuestionnaireForm accepts), in
  // `language` (English where a text is untranslated).
  std::vector<instruments::Instrument> questionnaires;
  std::string language = "en";
};

struct SessionResult {
  std::int64_t session_id = 0;
  games::SessionReport report;
  std::uint64_t dropped_frames = 0;
  std::optional<StoredCalibration> calibration;  // after a calibration session
  bool stopped = false;  // a stop request ended it early (report: the committed trials)
  std::optional<QuestionnaireOutcome> questionnaires;  // when some were asked
};

class PlayMode {
 public:
  virtual ~PlayMode() = default;
  // Gets ready for this session (the patient's height and handedness are in the plan).
  // Errors here leave the database untouched.
  virtual Status prepare(const SessionPlan& plan) = 0;
  // After prepare(): the patient's body model (for input().skeleton()), the input, the clock
  // and what shows frames (none headless). They outlive the session.
  virtual const BodyModel& body() const = 0;
  virtual games::InputSource& input() = 0;
  virtual games::FrameClock& clock() = 0;
  virtual games::FramePresenter* presenter() { return nullptr; }
  // After prepare(): the patient's proportions when the mode measured them for this session
  // (the in-headset calibration); a calibration session stores them with its JND.
  virtual std::optional<tracking::BodyProportions> measured_body() const { return std::nullopt; }
  // Why the mode stopped the session before it completed (the runtime ended it, the window
  // was closed); empty when it did not.
  virtual std::optional<std::string> interruption() const { return std::nullopt; }
  // After the session, whatever its outcome (e.g. ends the headset's session cleanly).
  virtual void finish() {}
};

// Errors name the problem (unknown patient or game, a prescription the limits reject, the
// mode's own); a session already started ends aborted or interrupted, its committed trials
// kept.
Result<SessionResult> run_session(const db::Database& database, const db::Principal& who,
                                  const SessionOptions& options, PlayMode& mode);

// After the "committed trial" lines: "session <id> <game>: <n> trials, <k> successes, gain
// <g> dB (<policy>)", then one "<name> <value> <unit>" line per summary value of the game,
// then "stored questionnaire <instrument> response <id>" for each questionnaire answered.
void print_session_summary(std::FILE* out, const SessionResult& result);

}  // namespace egoreach::session
