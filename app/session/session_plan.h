#pragma once
// What the database says a session of a patient should be: the prescription (trials, gain
// policy and safety limits from the patient's active program, the latest calibrated JND,
// the earlier sessions' outcomes for a performance policy) and the simulated patient that
// plays it headlessly (handedness, affected side, height, and a detection threshold equal
// to the calibrated JND, so that a simulated calibration has a known answer).
//
// Program gain policies: "fixed" -> FixedGainPolicy(gain_db); "below_jnd" -> 80 % of the
// amplification JND; "progressive" -> PerformanceGainPolicy starting at gain_db. Safety
// limits: max amplification = max(0, max_gain_db), max hindrance = max(0, -min_gain_db),
// max change between sessions 1 dB (the program has no such field yet). Without a program:
// a fixed 0 dB and the default limits. The playing hand is the affected one (the arm being
// trained), or the dominant one when no side is affected.

#include <cstdint>
#include <optional>
#include "egoreach/core/simulation/patient_profile.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"
#include "framework/prescription.h"

namespace egoreach::session {

struct SessionPlan {
  games::Prescription prescription;
  simulation::PatientProfile profile;
  float height_m = 1.70f;
  std::optional<std::int64_t> program_id;
};

// Errors: an unknown patient, a database error. `trials` overrides the program's count.
Result<SessionPlan> plan_session(const db::Database& database, const db::Principal& who,
                                 std::int64_t patient_id, std::optional<int> trials,
                                 std::uint64_t seed);

}  // namespace egoreach::session
