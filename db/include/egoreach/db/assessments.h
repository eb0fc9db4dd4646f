#pragma once
// Clinical assessments a therapist records (Fugl-Meyer upper extremity 0-66, ARAT 0-57,
// Box and Block in blocks per minute), per side. The repository scores the item scores
// itself with core's scorer on the built-in definition of the instrument and version, so
// a stored score always follows from its items.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "egoreach/core/instruments/instrument.h"
#include "egoreach/core/instruments/scoring.h"
#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"

namespace egoreach::db {

struct AssessmentData {
  std::int64_t patient_id = 0;
  std::string instrument;  // fugl_meyer_ue, arat, box_and_block
  std::string side;        // left, right
  // The side's score (Box and Block: that hand's count) or the total: what `items` score.
  double score = 0.0;
  // Item scores, "id=value" separated by ';': every item the score counts (Box and Block:
  // the side's hand only), credited items may be left out; empty only in rows stored
  // before the repository scored them.
  std::string items;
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

  // Staff. Refused, with nothing written, unless the instrument is a built-in clinical
  // scale at its built-in version and `score` is what `items` score (errors name the item).
  Result<std::int64_t> create(const Principal& who, const AssessmentData& data,
                              std::optional<std::int64_t> at_ms = std::nullopt);
  Result<std::vector<Assessment>> list_for_patient(const Principal& who,
                                                   std::int64_t patient_id) const;

 private:
  const Database& db_;
};

// The score range of an instrument; an error for an unknown instrument.
Result<std::pair<double, double>> assessment_range(const std::string& instrument);

// The item scores of a stored row ("id=value;..."); an error names the malformed entry.
Result<instruments::Answers> parse_assessment_items(const std::string& items);
// The score an assessment of `side` stores: the side's own score when the instrument has
// one (Box and Block's `left`, `right`), else `total`.
std::string assessment_score_id(const instruments::Instrument& instrument, const std::string& side);

}  // namespace egoreach::db
