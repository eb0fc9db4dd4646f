#pragma once
// After a calibration session: the patient's detection threshold is stored, so that the
// therapist sees it and a JND-relative gain policy can use it for the next sessions.
// A staircase run (every presented level and answer of the session) and a new calibration
// row carrying the amplification JND (the maximum-likelihood fit when the session's
// answers allow one, the mean of the last reversals otherwise; the body dimensions are
// those of the previous calibration, or `body_if_uncalibrated` for a first one). A JND the
// answers only bound is stored as that bound with its censoring flag, in both rows.

#include <cstdint>
#include <optional>

#include "egoreach/core/result.h"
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

// Nothing is stored (nullopt) when the session ended before any staircase answer (only
// familiarisation trials were played).
Result<std::optional<StoredCalibration>> store_calibration_result(
    const db::Database& database, const db::Principal& who, std::int64_t patient_id,
    std::int64_t session_id, const games::SessionReport& report,
    const db::CalibrationData& body_if_uncalibrated);

}  // namespace egoreach::session
