#pragma once
// Patients: a pseudonym (what exports and screens show by default), demographics,
// handedness, affected side, height and the body's dimensions (measured with a tape, or
// read from a calibration recording). Staff read and change every patient; a kiosk
// reads only its own and changes none. A patient is never deleted: staff archive one
// (every row is kept and still exported) and may restore it; an archived patient is left
// out of the default list and gets no new program or session.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "egoreach/core/result.h"
#include "egoreach/core/simulation/body_dimensions.h"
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
  // Where the body's dimensions come from: "none" (the default humanoid of the height),
  // "tape" (measured by the therapist) or "calibration" (read from a recording of the
  // patient in the calibration pose, body_calibration_file naming it). With "tape" or
  // "calibration", height_m and the three lengths below are all set, within the bounds of
  // simulation::check_body_dimensions; with "none", none of the three is.
  std::string body_source = "none";
  std::optional<std::string> body_calibration_file;  // a file name, for the record only
  std::optional<double> shoulder_width_m;            // between the shoulder joints, metres
  std::optional<double> upper_arm_m;                 // shoulder joint to elbow, metres
  std::optional<double> forearm_m;                   // elbow to wrist, metres
};

// The patient's measured body, when the record has one.
std::optional<simulation::BodyDimensions> measured_body(const PatientData& data);

struct Patient {
  std::int64_t id = 0;
  PatientData data;
  std::int64_t created_at_ms = 0;
  std::int64_t updated_at_ms = 0;
  std::optional<std::int64_t> archived_at_ms;  // set while the patient is archived
};

// One line of the patient list (the dashboard's first screen).
struct PatientSummary {
  std::int64_t id = 0;
  std::string pseudonym;
  std::string affected_side;
  std::int64_t session_count = 0;
  std::optional<std::int64_t> last_session_ms;
  bool archived = false;
};

enum class PatientListScope { kActive, kArchived, kAll };

class PatientRepository {
 public:
  explicit PatientRepository(const Database& db) : db_(db) {}

  Result<std::int64_t> create(const Principal& who, const PatientData& data);
  Status update(const Principal& who, std::int64_t patient_id, const PatientData& data);
  Result<Patient> get(const Principal& who, std::int64_t patient_id) const;
  // Staff only, ordered by pseudonym; the active patients unless asked otherwise.
  Result<std::vector<PatientSummary>> list(
      const Principal& who, PatientListScope scope = PatientListScope::kActive) const;
  // Staff only: archives (or restores) the patient, audited; archiving an archived patient
  // or restoring an active one is an error that says so.
  Status set_archived(const Principal& who, std::int64_t patient_id, bool archived);

 private:
  const Database& db_;
};

// Field checks shared by create and update; the error names the field.
Status validate_patient(const PatientData& data);

// The schema version that adds archiving and the body's dimensions to patients.
inline constexpr int kPatientRecordVersion = 10;

// An error naming the patient when it is archived (or unknown): what writes a new program
// or session for a patient calls it inside its transaction. `action` says what was refused
// ("start a session"). A database opened at an older version has no archive to check.
Status require_active_patient(const Database& db, std::int64_t patient_id, std::string_view action);

}  // namespace egoreach::db
