#include "session/calibration_result.h"

#include <cmath>
#include <optional>
#include <string>

#include "egoreach/db/calibrations.h"
#include "egoreach/db/staircase_runs.h"
#include "egoreach/db/trials.h"

namespace egoreach::session {
namespace {

// Drillis & Contini's eye height standing, a fraction of the stature.
constexpr double kEyeHeightPerStature = 0.936;

std::optional<double> summary_value(const games::SessionReport& report, const std::string& name) {
  for (const calibration::NamedValue& v : report.summary) {
    if (v.name == name)
      return v.value;
  }
  return std::nullopt;
}

// Both arms the same bones (the skeleton's); the eye height standing, from the stature.
db::CalibrationData body_of(double shoulder_width_m, double arm_m, double stature_m) {
  db::CalibrationData body;
  body.shoulder_width_m = shoulder_width_m;
  body.left_arm_length_m = body.right_arm_length_m = arm_m;
  body.eye_height_m = kEyeHeightPerStature * stature_m;
  return body;
}
}  // namespace

db::CalibrationData calibration_body(const tracking::BodyProportions& measured) {
  return body_of(measured.shoulder_width_m, measured.upper_arm_m + measured.forearm_m,
                 measured.stature_m);
}

db::CalibrationData calibration_body(const simulation::BodyDimensions& recorded) {
  return body_of(recorded.shoulder_width_m, recorded.upper_arm_m + recorded.forearm_m,
                 recorded.stature_m);
}

Result<std::optional<StoredCalibration>> store_calibration_result(
    const db::Database& database, const db::Principal& who, std::int64_t patient_id,
    std::int64_t session_id, const games::SessionReport& report,
    const std::optional<db::CalibrationData>& measured_body,
    const db::CalibrationData& body_if_uncalibrated) {
  StoredCalibration stored;
  bool found = false;
  for (const char* name : {"fit", "reversals"}) {
    const std::string prefix = std::string("amplification_jnd_") + name;
    if (const auto jnd = summary_value(report, prefix + "_db")) {
      stored.jnd_db = *jnd;
      stored.se_db = summary_value(report, prefix + "_se_db").value_or(0.0);
      stored.censoring = calibration::censoring_from_value(
          summary_value(report, prefix + "_censoring").value_or(0.0));
      found = true;
      break;
    }
  }
  if (!found)
    return std::optional<StoredCalibration>();

  auto trials = db::TrialRepository(database).list_for_session(who, session_id);
  if (!trials)
    return Error{trials.error()};
  db::StaircaseRunData run;
  run.patient_id = patient_id;
  run.session_id = session_id;
  run.method = "updown";
  run.jnd_db = stored.jnd_db;
  run.jnd_censoring = stored.censoring;
  if (std::isfinite(stored.se_db))
    run.se_db = stored.se_db;
  for (const db::Trial& trial : trials.value()) {
    // "detected" is the answer "no": the movements seen differed from those made.
    run.steps.push_back({trial.record.gain_db, trial.record.detected.value_or(false)});
  }
  auto run_id = db::StaircaseRunRepository(database).create(who, run);
  if (!run_id)
    return Error{run_id.error()};
  stored.staircase_run_id = run_id.value();

  db::CalibrationRepository calibrations(database);
  auto previous = calibrations.latest(who, patient_id);
  if (!previous)
    return Error{previous.error()};
  db::CalibrationData data = measured_body      ? *measured_body
                             : previous.value() ? previous.value()->data
                                                : body_if_uncalibrated;
  data.patient_id = patient_id;
  data.jnd_db = stored.jnd_db;
  data.jnd_censoring = stored.censoring;
  auto calibration_id = calibrations.create(who, data);
  if (!calibration_id)
    return Error{calibration_id.error()};
  stored.calibration_id = calibration_id.value();
  return std::optional<StoredCalibration>(stored);
}

}  // namespace egoreach::session
