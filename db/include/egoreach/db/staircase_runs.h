#pragma once
// Staircase runs: one detection-threshold measurement (SPEC section 5), its estimate and
// the levels presented with the answers.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "egoreach/core/calibration/jnd_estimate.h"
#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"

namespace egoreach::db {

struct StaircaseStep {
  double level_db = 0.0;
  bool answered_yes = false;  // "I noticed a distortion"
};

struct StaircaseRunData {
  std::int64_t patient_id = 0;
  std::optional<std::int64_t> session_id;
  std::string method = "updown";  // updown, psi
  double jnd_db = 0.0;
  std::optional<double> se_db;
  // below / above: jnd_db is only a bound, the JND lying below / above it.
  calibration::Censoring jnd_censoring = calibration::Censoring::none;
  std::vector<StaircaseStep> steps;
};

struct StaircaseRun {
  std::int64_t id = 0;
  StaircaseRunData data;
  std::int64_t created_at_ms = 0;
};

class StaircaseRunRepository {
 public:
  explicit StaircaseRunRepository(const Database& db) : db_(db) {}

  // Staff, or the kiosk of that patient (a calibration game run at home).
  Result<std::int64_t> create(const Principal& who, const StaircaseRunData& data,
                              std::optional<std::int64_t> at_ms = std::nullopt);
  Result<std::vector<StaircaseRun>> list_for_patient(const Principal& who,
                                                     std::int64_t patient_id) const;

 private:
  const Database& db_;
};

}  // namespace egoreach::db
