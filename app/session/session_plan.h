#pragma once
// What the database says a session of a patient should be: the prescription (trials, gain
// policy and safety limits from the patient's active program, the latest calibrated JND,
// the earlier sessions' outcomes for a performance policy) and the simulated patient that
// plays it headlessly (handedness, affected side, the body, and a detection threshold equal
// to the calibrated JND, so that a simulated calibration has a known answer). The body is
// the patient's measured one (tape or calibration recording) when the record has it, the
// default humanoid of the patient's height otherwise. An archived patient gets no session.
//
// Program gain policies: "fixed" -> FixedGainPolicy(gain_db); "below_jnd" -> 80 % of the
// amplification JND; "progressive" -> PerformanceGainPolicy starting at gain_db. Safety
// limits: max amplification = max(0, max_gain_db), max hindrance = max(0, -min_gain_db),
// max change between sessions 1 dB (the program has no such field yet); the program's
// exponential or cosine distortion, when it has one, replaces the gain. Without a program:
// a fixed 0 dB and the default limits. The playing hand is the affected one (the arm being
// trained), or the dominant one when no side is affected.

#include <cstdint>
#include <optional>

#include "egoreach/core/simulation/body_dimensions.h"
#include "egoreach/core/simulation/patient_profile.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"
#include "framework/prescription.h"

namespace egoreach::session {

struct SessionPlan {
  games::Prescription prescription;
  simulation::PatientProfile profile;
  float height_m = 1.70f;
  simulation::BodyDimensions body = simulation::proportional_body_dimensions(1.70);
  bool measured_body = false;  // body from the record's dimensions, not the proportions
  std::optional<std::int64_t> program_id;
};

// Errors: an unknown or archived patient, a database error. `trials` overrides the program's count.
Result<SessionPlan> plan_session(const db::Database& database, const db::Principal& who,
                                 std::int64_t patient_id, std::optional<int> trials,
                                 std::uint64_t seed);

}  // namespace egoreach::session
