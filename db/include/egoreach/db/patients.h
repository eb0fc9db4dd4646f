#pragma once
// Patients: a pseudonym (what exports and screens show by default), demographics,
// handedness, affected side and height. Staff read and change every patient; a kiosk
// reads only its own and changes none.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"

namespace egoreach::db {

struct PatientData {
  std::string pseudonym;                 // unique, non-empty
  std::optional<std::string> full_name;  // identifying: shown only when asked for
  std::optional<int> birth_year;         // 1900..2100
  std::string sex = "unknown";           // female, male, other, unknown
  std::string handedness = "unknown";    // left, right, ambidextrous, unknown
  std::string affected_side = "none";    // left, right, both, none
  std::optional<double> height_m;        // standing height, metres (0.5..2.5)
  std::string notes;
};

struct Patient {
  std::int64_t id = 0;
  PatientData data;
  std::int64_t created_at_ms = 0;
  std::int64_t updated_at_ms = 0;
};

// One line of the patient list (the dashboard's first screen).
struct PatientSummary {
  std::int64_t id = 0;
  std::string pseudonym;
  std::string affected_side;
  std::int64_t session_count = 0;
  std::optional<std::int64_t> last_session_ms;
};

class PatientRepository {
 public:
  explicit PatientRepository(const Database& db) : db_(db) {}

  Result<std::int64_t> create(const Principal& who, const PatientData& data);
  Status update(const Principal& who, std::int64_t patient_id, const PatientData& data);
  Result<Patient> get(const Principal& who, std::int64_t patient_id) const;
  // Staff only, ordered by pseudonym.
  Result<std::vector<PatientSummary>> list(const Principal& who) const;

 private:
  const Database& db_;
};

// Field checks shared by create and update; the error names the field.
Status validate_patient(const PatientData& data);

}  // namespace egoreach::db
