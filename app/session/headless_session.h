#pragma once
// A whole session played headlessly by a simulated patient, through the real game code and
// the real database writes: what `egoreach-play --headless` and `egoreach-cli
// simulate-session` run. The simulated patient is synthetic (the default humanoid at the
// patient's height) unless a BVH recording is given to replay.

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"
#include "framework/game_parameters.h"
#include "framework/trial_sink.h"
#include "session/calibration_result.h"

namespace egoreach::session {

// The most trials one session may be asked for (--trials): a clinical session has tens.
inline constexpr int kMaxSessionTrials = 1000;

struct HeadlessOptions {
  std::int64_t patient_id = 0;
  std::string game;
  std::optional<int> trials;  // default: the program's trials per session
  std::uint64_t seed = 1;
  std::optional<std::string> motion_bvh;  // replay this recording instead of the synthetic model
  std::optional<std::int64_t> session_start_ms;  // default: now
  games::GameParameters parameters;
  std::FILE* progress = stdout;  // "committed trial <n>" lines
};

struct HeadlessResult {
  std::int64_t session_id = 0;
  games::SessionReport report;
  std::uint64_t dropped_frames = 0;
  std::optional<StoredCalibration> calibration;  // after a calibration session
};

// Errors name the problem (unknown patient or game, a prescription the limits reject, a
// BVH file and line); a session already started ends aborted, its committed trials kept.
Result<HeadlessResult> run_headless_session(const db::Database& database, const db::Principal& who,
                                            const HeadlessOptions& options);

// After the "committed trial" lines: "session <id> <game>: <n> trials, <k> successes, gain
// <g> dB (<policy>)", then one "<name> <value> <unit>" line per summary value of the game.
void print_session_summary(std::FILE* out, const HeadlessResult& result);

}  // namespace egoreach::session
