#pragma once
// How a program's gain fields become the gain policy of core/calibration, and what the
// database knows that the policy needs (the latest calibrated JND, the earlier sessions'
// outcomes). Shared by whatever shows or plays the next session, so that the gain the
// dashboard announces is the gain the game uses.
//
// Program gain policies: "fixed" -> FixedGainPolicy(gain_db); "below_jnd" -> 80 % of the
// amplification JND; "progressive" -> PerformanceGainPolicy starting at gain_db. Safety
// limits: max amplification = max(0, max_gain_db), max hindrance = max(0, -min_gain_db),
// max change between sessions 1 dB (the program has no such field yet). Distortion:
// "uniform" plays the policy's gain; "exponential" and "cosine" play
// Distortion::exponential / Distortion::cosine(strength, action_range_m) instead.

#include <cstdint>
#include <optional>
#include <string>

#include "egoreach/core/calibration/gain_policy.h"
#include "egoreach/core/distortion/distortion.h"
#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/sessions.h"

namespace egoreach::db {

calibration::GainPolicy program_gain_policy(const ProgramData& program);
calibration::SafetyLimits program_safety_limits(const ProgramData& program);
// The program's exponential or cosine distortion; empty for a uniform gain (the policy's).
// Errors: a stored program whose fields validate_program refuses, naming the program.
Result<std::optional<Distortion>> program_distortion(const ProgramData& program);

// The latest calibration's JND (as the amplification JND) and every earlier session with
// trials, oldest first. Staff, or the kiosk of that patient.
Result<calibration::GainInputs> load_gain_inputs(const Database& db, const Principal& who,
                                                 std::int64_t patient_id);

// What the patient's next session of `game` will play, for SessionRepository::plan: the
// active program's trials (10 without a program) unless `trials` is given, and the gain
// its policy decides now from these inputs; without a program a fixed 0 dB within the
// default limits. A game whose procedure sets each trial's level itself (the calibration:
// `procedure`) has no session gain: 0 dB, policy "procedure". Errors: a policy that cannot
// decide (a JND-relative policy before any calibration), a database error.
Result<SessionPlanRequest> next_session_request(const Database& db, const Principal& who,
                                                std::int64_t patient_id, const std::string& game,
                                                bool procedure,
                                                std::optional<int> trials = std::nullopt);

}  // namespace egoreach::db
