#pragma once
// Maintenance of an SQLite database file: online backup (SQLite's backup API, safe while
// other processes write), restore, and a check. Sources are never modified; they are read
// through read-only connections (database.h: no file written or created). A backup is
// written to a temporary file that is renamed into place only when complete and verified.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/row_checksums.h"

namespace egoreach::db {

// Called with (pages done, pages total) while copying.
using ProgressCallback = std::function<void(int, int)>;

struct CheckReport {
  int schema_version = 0;
  bool integrity_ok = false;          // integrity_check and foreign_key_check found nothing
  std::vector<std::string> problems;  // their findings, and tables that cannot be read
  bool checksums_verified = false;    // false before schema version 7
  std::int64_t rows_verified = 0;
  std::vector<DamagedRow> damaged_rows;  // stored bytes that do not match their checksum
  // The damage record this check wrote (damage found) or removed (a clean check of a
  // database recorded as damaged), for the message.
  std::optional<std::string> record_written, record_removed;

  bool ok() const { return integrity_ok && problems.empty() && damaged_rows.empty(); }
  // Every finding, one per line, naming the table and row where there is one.
  std::vector<std::string> findings() const;
};

// Checks an open database: SQLite's integrity_check and foreign_key_check (SQLite), then
// every stored checksum (both backends). Damage is reported, not an error.
Result<CheckReport> check_database(const Database& db);

// Opens `path` read-only and checks it. Damage found is written to the database's damage
// record (database.h), and a clean check removes an existing record; the database, its
// -wal and -shm are never written.
Result<CheckReport> check_database(const std::string& path);

// Copies the live database at `source_path` into `dest_path` (created 0600; an existing
// file is replaced only when the copy is complete and passes the check above).
Status backup_database(const std::string& source_path, const std::string& dest_path,
                       const ProgressCallback& progress = {});

struct DatabaseCounts {
  std::int64_t patients = 0, sessions = 0, trials = 0;
  int schema_version = 0;
};

struct RestoreReport {
  DatabaseCounts restored;                 // what the database now holds
  std::optional<DatabaseCounts> before;    // what it held (nothing for a new file, or when
                                           // a damaged database could not be counted)
  std::optional<std::string> safety_copy;  // where the replaced database was kept
};

// Replaces the database at `target_path` (created when missing) by the backup at
// `backup_path`. The backup must be an EgoReach database of a known schema version that
// passes check_database() (integrity and checksums); it is copied into a temporary file
// beside the target, migrated to this build's version and checked again. The current
// database (possibly damaged, but an EgoReach database) is first kept as a safety copy
// beside it, "<name>.before-restore-<UTC time><extension>" (0600), then replaced in one
// transaction, so other readers see the old content or the new, never a mix. Anything
// else (a backup that is empty, foreign, damaged or newer; a target that is not an
// EgoReach database or is in use by another process; the backup being the target) is
// refused and leaves every file as it was. The backup is never modified.
Result<RestoreReport> restore_database(const std::string& backup_path,
                                       const std::string& target_path,
                                       const ProgressCallback& progress = {});

}  // namespace egoreach::db
