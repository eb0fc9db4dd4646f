#include "egoreach/db/program_gain.h"

#include <algorithm>
#include <cmath>

#include "egoreach/db/calibrations.h"
#include "egoreach/db/trials.h"

namespace egoreach::db {

calibration::GainPolicy program_gain_policy(const ProgramData& program) {
  if (program.gain_policy == "below_jnd")
    return calibration::JndRelativeGainPolicy{calibration::DistortionSign::amplify, 0.8};
  if (program.gain_policy == "progressive") {
    calibration::PerformanceGainPolicy policy;
    policy.initial_gain_db = program.gain_db;
    return policy;
  }
  return calibration::FixedGainPolicy{program.gain_db};
}

calibration::SafetyLimits program_safety_limits(const ProgramData& program) {
  calibration::SafetyLimits limits;
  limits.max_amplification_db = std::max(0.0, program.max_gain_db);
  limits.max_hindrance_db = std::max(0.0, -program.min_gain_db);
  limits.max_change_db = 1.0;
  return limits;
}

Result<std::optional<Distortion>> program_distortion(const ProgramData& program) {
  if (Status valid = validate_program(program); !valid)
    return Error{valid.error()};
  if (program.distortion == "uniform")
    return std::optional<Distortion>();
  auto shape = program.distortion == "cosine"
                   ? Distortion::cosine(program.strength, program.action_range_m)
                   : Distortion::exponential(program.strength, program.action_range_m);
  if (!shape)
    return Error{"program '" + program.name + "': " + shape.error()};
  return std::optional<Distortion>(shape.value());
}

Result<calibration::GainInputs> load_gain_inputs(const Database& db, const Principal& who,
                                                 std::int64_t patient_id) {
  calibration::GainInputs inputs;
  auto latest = CalibrationRepository(db).latest(who, patient_id);
  if (!latest)
    return Error{latest.error()};
  if (latest.value() && latest.value()->data.jnd_db) {
    inputs.amplification_jnd_db = *latest.value()->data.jnd_db;
    inputs.amplification_jnd_censoring = latest.value()->data.jnd_censoring;
  }
  auto history = TrialRepository(db).progress(who, patient_id);
  if (!history)
    return Error{history.error()};
  for (const SessionProgress& s : history.value()) {
    if (s.trial_count == 0)
      continue;
    calibration::SessionOutcome outcome;
    outcome.gain_db = s.mean_gain_db.value_or(0.0);
    outcome.trials = static_cast<int>(s.trial_count);
    outcome.successes =
        static_cast<int>(std::lround(s.success_rate * static_cast<double>(s.trial_count)));
    inputs.history.push_back(outcome);
  }
  return inputs;
}

Result<SessionPlanRequest> next_session_request(const Database& db, const Principal& who,
                                                std::int64_t patient_id, const std::string& game,
                                                bool procedure, std::optional<int> trials) {
  auto program = ProgramRepository(db).active_for_patient(who, patient_id);
  if (!program)
    return Error{program.error()};
  SessionPlanRequest request;
  request.patient_id = patient_id;
  request.game = game;
  request.trials = 10;
  if (program.value()) {
    request.program_id = program.value()->id;
    request.trials = program.value()->data.trials_per_session;
  }
  if (trials)
    request.trials = *trials;
  if (procedure) {
    request.gain_policy = "procedure";
    request.gain_reason = game +
                          ": each trial's level comes from its procedure, within the "
                          "safety limits";
    return request;
  }
  auto inputs = load_gain_inputs(db, who, patient_id);
  if (!inputs)
    return Error{inputs.error()};
  const ProgramData rules = program.value() ? program.value()->data : ProgramData{};
  calibration::GainPolicy policy = calibration::FixedGainPolicy{0.0};
  calibration::SafetyLimits limits;
  if (program.value()) {
    policy = program_gain_policy(rules);
    limits = program_safety_limits(rules);
  }
  auto decision = calibration::decide_session_gain(policy, limits, inputs.value());
  if (!decision)
    return make_error("the next session's gain: " + decision.error());
  request.gain_db = decision.value().gain_db;
  request.gain_policy = decision.value().policy;
  request.gain_reason = decision.value().reason;
  return request;
}

}  // namespace egoreach::db
