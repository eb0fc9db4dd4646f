#pragma once
// Checksums of the stored bytes of a trial's bulk data, so that damage inside them is
// found (SQLite's integrity_check looks at the structure of pages, not at their content):
//   motion_recordings.data_sha256  over the recording BLOB as stored, whatever its codec
//   trials.details_sha256          over the details JSON text as stored (UTF-8 bytes);
//                                  NULL exactly when details is NULL
// Each is SHA-256 in 64 lowercase hexadecimal digits, written in the same statement as the
// value, computed by migration 7 for the rows that existed before, verified on every read
// (a mismatch is an error naming the row, and damage noted on the connection) and by
// check_database().

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"

namespace egoreach::db {

// The schema version that added the checksum columns.
inline constexpr int kRowChecksumVersion = 7;

// SHA-256 of `stored`, as 64 lowercase hexadecimal digits.
std::string checksum_of(std::string_view stored);

// A row whose stored bytes are damaged (or could not be read).
struct DamagedRow {
  std::string table;  // "motion_recordings" or "trials"
  std::int64_t id = 0;
  std::optional<std::int64_t> trial_id;  // of a motion recording
  std::optional<std::int64_t> session_id;
  std::string problem;  // "the checksum of data does not match", ...
  // "table motion_recordings id 12 (trial 345, session 17): the checksum of data does not
  // match"
  std::string describe() const;
};

struct ChecksumScan {
  bool applicable = false;  // false before schema version 7 (nothing to verify yet)
  std::int64_t rows_verified = 0;
  std::vector<DamagedRow> damaged;
  std::vector<std::string> unreadable;  // a table that could not be read to its end
};

// Reads every motion recording and every trial's details and compares them with their
// checksums. Damage is reported in the scan, not as an error; an error means the check
// itself could not run.
Result<ChecksumScan> verify_row_checksums(const Database& db);

}  // namespace egoreach::db
