#pragma once
// Questionnaire responses: the item answers and the scores of one completed instrument.
// The repository scores the answers itself with core's scorer on the built-in definition
// of the instrument and version, so a stored score always follows from its answers.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"

namespace egoreach::db {

struct QuestionnaireResponseData {
  std::int64_t patient_id = 0;
  std::optional<std::int64_t> session_id;
  std::string instrument;                 // e.g. "sus", "veq"
  std::string instrument_version;         // e.g. "1.0"
  std::map<std::string, double> answers;  // item id -> answer on the instrument's scale
  // Scale id -> score. On create, optional: each one given must be a score of the
  // instrument equal to the scorer's; every score the scorer computes is stored.
  std::map<std::string, double> scores;
};

struct QuestionnaireResponse {
  std::int64_t id = 0;
  QuestionnaireResponseData data;
  std::int64_t answered_at_ms = 0;
};

class QuestionnaireRepository {
 public:
  explicit QuestionnaireRepository(const Database& db) : db_(db) {}

  // Staff, or the kiosk of that patient (who answers). Refused, with nothing written,
  // unless the instrument and version are built in and the answers score (every item
  // answered or credited, on its range; errors name the item or the score).
  Result<std::int64_t> create(const Principal& who, const QuestionnaireResponseData& data,
                              std::optional<std::int64_t> at_ms = std::nullopt);
  Result<std::vector<QuestionnaireResponse>> list_for_patient(const Principal& who,
                                                              std::int64_t patient_id) const;

 private:
  const Database& db_;
};

}  // namespace egoreach::db
