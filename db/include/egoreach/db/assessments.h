#pragma once
// Clinical assessments a therapist records (Fugl-Meyer upper extremity 0-66, ARAT 0-57,
// Box and Block in blocks per minute), per side.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"

namespace egoreach::db {

struct AssessmentData {
  std::int64_t patient_id = 0;
  std::string instrument;          // fugl_meyer_ue, arat, box_and_block
  std::string side;                // left, right
  double score = 0.0;              // within the instrument's range
  std::string items;               // item scores, "id=value" separated by ';' (may be empty)
  std::string instrument_version;  // the definition it was scored with; empty for older rows
};

struct Assessment {
  std::int64_t id = 0;
  AssessmentData data;
  std::int64_t assessed_at_ms = 0;
};

class AssessmentRepository {
 public:
  explicit AssessmentRepository(const Database& db) : db_(db) {}

  Result<std::int64_t> create(const Principal& who, const AssessmentData& data,
                              std::optional<std::int64_t> at_ms = std::nullopt);  // staff
  Result<std::vector<Assessment>> list_for_patient(const Principal& who,
                                                   std::int64_t patient_id) const;

 private:
  const Database& db_;
};

// The score range of an instrument; an error for an unknown instrument.
Result<std::pair<double, double>> assessment_range(const std::string& instrument);

}  // namespace egoreach::db
