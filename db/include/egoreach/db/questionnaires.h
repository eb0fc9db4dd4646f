#pragma once
// Questionnaire responses: the item answers and the computed scores of one completed
// instrument (the scoring itself belongs to the questionnaire module).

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
  std::map<std::string, double> scores;   // scale id -> score
};

struct QuestionnaireResponse {
  std::int64_t id = 0;
  QuestionnaireResponseData data;
  std::int64_t answered_at_ms = 0;
};

class QuestionnaireRepository {
 public:
  explicit QuestionnaireRepository(const Database& db) : db_(db) {}

  // Staff, or the kiosk of that patient (who answers).
  Result<std::int64_t> create(const Principal& who, const QuestionnaireResponseData& data,
                              std::optional<std::int64_t> at_ms = std::nullopt);
  Result<std::vector<QuestionnaireResponse>> list_for_patient(const Principal& who,
                                                              std::int64_t patient_id) const;

 private:
  const Database& db_;
};

}  // namespace egoreach::db
