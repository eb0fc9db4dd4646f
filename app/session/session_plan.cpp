#include "session/session_plan.h"

#include "egoreach/db/patients.h"
#include "egoreach/db/program_gain.h"
#include "egoreach/db/programs.h"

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
  if (Status active = db::require_active_patient(database, patient_id, "start a session"); !active)
    return Error{active.error()};
  if (p.height_m)
    plan.height_m = static_cast<float>(*p.height_m);
  if (const auto measured = db::measured_body(p)) {
    plan.body = *measured;
    plan.measured_body = true;
  } else {
    plan.body = simulation::proportional_body_dimensions(plan.height_m);
  }

  // The gain inputs and the program's policy as the dashboard reads them, so that the gain
  // it announces is the gain played.
  games::Prescription& rx = plan.prescription;
  auto inputs = db::load_gain_inputs(database, who, patient_id);
  if (!inputs)
    return Error{inputs.error()};
  rx.gain_inputs = inputs.value();
  if (rx.gain_inputs.amplification_jnd_db)
    plan.profile.amplification_detection.threshold_db = *rx.gain_inputs.amplification_jnd_db;

  auto program = db::ProgramRepository(database).active_for_patient(who, patient_id);
  if (!program)
    return Error{program.error()};
  if (program.value()) {
    const db::ProgramData& d = program.value()->data;
    plan.program_id = program.value()->id;
    rx.trials = d.trials_per_session;
    rx.limits = db::program_safety_limits(d);
    rx.policy = db::program_gain_policy(d);
    auto shape = db::program_distortion(d);
    if (!shape)
      return Error{shape.error()};
    rx.shape = shape.value();
  }
  if (trials)
    rx.trials = *trials;
  return plan;
}

}  // namespace egoreach::session
