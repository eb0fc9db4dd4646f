#include "session/session_plan.h"

#include <algorithm>

#include "egoreach/db/calibrations.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/trials.h"

namespace egoreach::session {

Result<SessionPlan> plan_session(const db::Database& database, const db::Principal& who,
                                 std::int64_t patient_id, std::optional<int> trials,
                                 std::uint64_t seed) {
  auto patient = db::PatientRepository(database).get(who, patient_id);
  if (!patient)
    return Error{patient.error()};
  const db::PatientData& p = patient.value().data;
  SessionPlan plan;
  plan.profile.seed = seed;
  if (p.affected_side == "left" || p.affected_side == "right") {
    plan.profile.affected = p.affected_side == "left" ? simulation::AffectedSide::kLeft
                                                      : simulation::AffectedSide::kRight;
    plan.profile.handedness =
        p.affected_side == "left" ? task::Handedness::kLeft : task::Handedness::kRight;
  } else {
    plan.profile.handedness =
        p.handedness == "left" ? task::Handedness::kLeft : task::Handedness::kRight;
  }
  if (p.height_m)
    plan.height_m = static_cast<float>(*p.height_m);

  auto calibration = db::CalibrationRepository(database).latest(who, patient_id);
  if (!calibration)
    return Error{calibration.error()};
  if (calibration.value() && calibration.value()->data.jnd_db) {
    const double jnd = *calibration.value()->data.jnd_db;
    plan.prescription.gain_inputs.amplification_jnd_db = jnd;
    plan.prescription.gain_inputs.amplification_jnd_censoring =
        calibration.value()->data.jnd_censoring;
    plan.profile.amplification_detection.threshold_db = jnd;
  }

  games::Prescription& rx = plan.prescription;
  auto program = db::ProgramRepository(database).active_for_patient(who, patient_id);
  if (!program)
    return Error{program.error()};
  if (program.value()) {
    const db::ProgramData& d = program.value()->data;
    plan.program_id = program.value()->id;
    rx.trials = d.trials_per_session;
    rx.limits.max_amplification_db = std::max(0.0, d.max_gain_db);
    rx.limits.max_hindrance_db = std::max(0.0, -d.min_gain_db);
    rx.limits.max_change_db = 1.0;
    if (d.gain_policy == "below_jnd") {
      rx.policy = calibration::JndRelativeGainPolicy{calibration::DistortionSign::amplify, 0.8};
    } else if (d.gain_policy == "progressive") {
      calibration::PerformanceGainPolicy policy;
      policy.initial_gain_db = d.gain_db;
      rx.policy = policy;
    } else {
      rx.policy = calibration::FixedGainPolicy{d.gain_db};
    }
  }
  if (trials)
    rx.trials = *trials;

  auto history = db::TrialRepository(database).progress(who, patient_id);
  if (!history)
    return Error{history.error()};
  for (const db::SessionProgress& s : history.value()) {
    if (s.trial_count == 0)
      continue;
    calibration::SessionOutcome outcome;
    outcome.gain_db = s.mean_gain_db.value_or(0.0);
    outcome.trials = static_cast<int>(s.trial_count);
    outcome.successes =
        static_cast<int>(std::lround(s.success_rate * static_cast<double>(s.trial_count)));
    rx.gain_inputs.history.push_back(outcome);
  }
  return plan;
}

}  // namespace egoreach::session
