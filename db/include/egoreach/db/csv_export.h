#pragma once
// CSV export of one patient (RFC 4180: comma separated, CRLF line ends, fields with a
// comma, quote or line break quoted, quotes doubled; a header row; numbers in C locale,
// empty for a missing value). Pseudonymised unless asked otherwise: the patient appears
// by pseudonym; with `identified` a full_name column is added.

#include <cstdint>
#include <string>
#include <vector>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"

namespace egoreach::db {

struct CsvExport {
  std::string sessions;  // sessions.csv
  std::string trials;    // trials.csv
  std::string scores;    // scores.csv: questionnaire scores, clinical assessments, JNDs
};

Result<CsvExport> export_patient_csv(const Database& db, const Principal& who,
                                     std::int64_t patient_id, bool identified = false);

// One field, quoted when RFC 4180 requires it.
std::string csv_field(const std::string& value);

}  // namespace egoreach::db
