#pragma once
// Programs: a therapist's prescription for one patient (games, session plan, the
// distortion function, the gain policy and its safety limits). Only staff create or change them; a
// kiosk may read the active program of its own patient, to start what was prescribed.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"

namespace egoreach::db {

struct ProgramData {
  std::int64_t patient_id = 0;
  std::string name;
  std::vector<std::string> games;     // game names, at least one, no commas
  int sessions_per_week = 3;          // 1..21
  int trials_per_session = 40;        // 1..1000
  std::string gain_policy = "fixed";  // fixed, below_jnd, progressive
  double gain_db = 0.0;               // starting gain
  double min_gain_db = 0.0;           // safety limits: the game never leaves [min, max]
  double max_gain_db = 0.0;
  // The distortion's shape (SPEC section 2): "uniform" applies the policy's gain everywhere;
  // "exponential" (strength dimensionless, |s| <= 10) and "cosine" (strength metres,
  // |s| <= 1) distort within action_range_m (0.01..2 m) of the body and take the fixed
  // policy at 0 dB (a gain policy adapts a uniform gain). Both 0 with "uniform".
  std::string distortion = "uniform";
  double strength = 0.0;
  double action_range_m = 0.0;
  bool active = true;
};

// The field checks of create, the error naming the program and the field.
Status validate_program(const ProgramData& data);

struct Program {
  std::int64_t id = 0;
  ProgramData data;
  std::int64_t created_at_ms = 0;
};

class ProgramRepository {
 public:
  explicit ProgramRepository(const Database& db) : db_(db) {}

  // Staff only. Creating an active program deactivates the patient's previous ones; an
  // archived patient gets none (nor may one of its programs be activated).
  Result<std::int64_t> create(const Principal& who, const ProgramData& data);
  Status set_active(const Principal& who, std::int64_t program_id, bool active);
  Result<Program> get(const Principal& who, std::int64_t program_id) const;
  Result<std::optional<Program>> active_for_patient(const Principal& who,
                                                    std::int64_t patient_id) const;
  Result<std::vector<Program>> list_for_patient(const Principal& who,
                                                std::int64_t patient_id) const;

 private:
  const Database& db_;
};

}  // namespace egoreach::db
