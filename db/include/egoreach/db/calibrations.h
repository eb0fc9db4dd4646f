#pragma once
// Calibrations: a patient's body dimensions (metres) and detection threshold (dB), as
// measured by a therapist. The newest one is the patient's current calibration.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "egoreach/core/calibration/jnd_estimate.h"
#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"

namespace egoreach::db {

struct CalibrationData {
  std::int64_t patient_id = 0;
  double shoulder_width_m = 0.0;
  double left_arm_length_m = 0.0;  // shoulder to wrist
  double right_arm_length_m = 0.0;
  double eye_height_m = 0.0;     // standing, above the floor
  std::optional<double> jnd_db;  // detection threshold of the distortion
  std::string body_model;        // serialised calibration of the body model (may be empty)
  // below / above: jnd_db is only a bound, the JND lying below / above it (needs jnd_db).
  calibration::Censoring jnd_censoring = calibration::Censoring::none;
};

struct Calibration {
  std::int64_t id = 0;
  CalibrationData data;
  std::int64_t created_at_ms = 0;
};

class CalibrationRepository {
 public:
  explicit CalibrationRepository(const Database& db) : db_(db) {}

  Result<std::int64_t> create(const Principal& who, const CalibrationData& data,
                              std::optional<std::int64_t> at_ms = std::nullopt);  // staff
  Result<std::optional<Calibration>> latest(const Principal& who, std::int64_t patient_id) const;
  Result<std::vector<Calibration>> list_for_patient(const Principal& who,
                                                    std::int64_t patient_id) const;

 private:
  const Database& db_;
};

}  // namespace egoreach::db
