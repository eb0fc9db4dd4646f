#pragma once
// After a calibration session: the patient's detection threshold is stored, so that the
// therapist sees it and a JND-relative gain policy can use it for the next sessions.
// A staircase run (every presented level and answer of the session) and a new calibration
// row carrying the amplification JND (the maximum-likelihood fit when the session's
// answers allow one, the mean of the last reversals otherwise). Its body dimensions are
// those measured for this session (the in-headset calibration's), else those of the previous
// calibration, else `body_if_uncalibrated` (the patient record's) for a first one. A JND the
// answers only bound is stored as that bound with its censoring flag, in both rows.

#include <cstdint>
#include <optional>

#include "egoreach/core/result.h"
#include "egoreach/core/simulation/body_dimensions.h"
#include "egoreach/core/tracking/headset_calibration.h"
#include "egoreach/db/calibrations.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"
#include "framework/session_runner.h"

namespace egoreach::session {

struct StoredCalibration {
  double jnd_db = 0.0;
  double se_db = 0.0;
  calibration::Censoring censoring = calibration::Censoring::none;
  std::int64_t staircase_run_id = 0;
  std::int64_t calibration_id = 0;
};

// The body dimensions of a calibration row: measured in the headset (the bones the skeleton
// has, the longer arm on both sides), or of the patient record (measured, or Drillis &
// Contini's ratios of the height). The eye height, standing, is 0.936 of the stature.
db::CalibrationData calibration_body(const tracking::BodyProportions& measured);
db::CalibrationData calibration_body(const simulation::BodyDimensions& recorded);

// Nothing is stored (nullopt) when the session ended before any staircase answer (only
// familiarisation trials were played).
Result<std::optional<StoredCalibration>> store_calibration_result(
    const db::Database& database, const db::Principal& who, std::int64_t patient_id,
    std::int64_t session_id, const games::SessionReport& report,
    const std::optional<db::CalibrationData>& measured_body,
    const db::CalibrationData& body_if_uncalibrated);

}  // namespace egoreach::session
