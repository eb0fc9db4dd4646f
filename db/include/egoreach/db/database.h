#pragma once
// Database: one open connection to the clinical database, set up for clinical use.
// On SQLite: the file is created owner-only (0600); every connection gets
// foreign_keys=ON, journal_mode=WAL, synchronous=FULL and a busy timeout; the schema is
// migrated in order (each migration one transaction); a file from a newer build, a
// corrupt or truncated file is refused with a message naming it, and left untouched.
// On open, sessions whose process died are marked interrupted.
//
// A Database belongs to the thread that opened it (a Qt SQL rule); open another one per
// thread or process.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <QSqlDatabase>

#include "egoreach/core/result.h"
#include "egoreach/db/database_location.h"
#include "egoreach/db/dialect.h"

namespace egoreach::db {

struct OpenOptions {
  bool create_if_missing = true;
  bool read_only = false;  // no PRAGMA that writes, no migration, no recovery
  bool migrate = true;
  int busy_timeout_ms = 10000;
  // Migrate only up to this version (tests of migrations from earlier versions); -1 = latest.
  int target_version = -1;
};

class Database {
 public:
  static Result<Database> open(const DatabaseLocation& location, const OpenOptions& options = {});

  Database(Database&& other) noexcept;
  Database& operator=(Database&& other) noexcept;
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;
  ~Database();

  QSqlDatabase connection() const;
  const std::string& connection_name() const { return connection_name_; }
  const Dialect& dialect() const { return dialect_; }
  const DatabaseLocation& location() const { return location_; }
  bool read_only() const { return read_only_; }

  Result<int> schema_version() const;
  // Sessions this open found abandoned by a dead process and marked interrupted.
  const std::vector<std::int64_t>& recovered_sessions() const { return recovered_sessions_; }

 private:
  Database(DatabaseLocation location, std::string connection_name, bool read_only);
  void close();

  DatabaseLocation location_;
  Dialect dialect_{Backend::kSqlite};
  std::string connection_name_;
  bool read_only_ = false;
  std::vector<std::int64_t> recovered_sessions_;
};

}  // namespace egoreach::db
