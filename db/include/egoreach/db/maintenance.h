#pragma once
// Maintenance of an SQLite database file: online backup (SQLite's backup API, safe while
// other processes write), restore, and an integrity check. Sources are never modified;
// a backup is written to a temporary file that is renamed into place only when complete.
// Sources are read through read-only connections: when such a connection is the last one
// on a WAL database, SQLite leaves its -wal and -shm files for the next writer.

#include <functional>
#include <string>
#include <vector>

#include "egoreach/core/result.h"

namespace egoreach::db {

// Called with (pages done, pages total) while copying.
using ProgressCallback = std::function<void(int, int)>;

struct CheckReport {
  int schema_version = 0;
  bool integrity_ok = false;
  std::vector<std::string> problems;  // integrity_check and foreign_key_check findings
};

// Opens `path` read-only and runs PRAGMA integrity_check and foreign_key_check.
Result<CheckReport> check_database(const std::string& path);

// Copies the live database at `source_path` into `dest_path` (created 0600; an existing
// file is replaced only when the copy is complete and verified).
Status backup_database(const std::string& source_path, const std::string& dest_path,
                       const ProgressCallback& progress = {});

// Replaces the content of the database at `target_path` (created when missing) by the
// backup at `backup_path`, after checking the backup (integrity, schema version); runs
// the migrations when the backup is from an earlier version. The backup is untouched.
Status restore_database(const std::string& backup_path, const std::string& target_path,
                        const ProgressCallback& progress = {});

}  // namespace egoreach::db
