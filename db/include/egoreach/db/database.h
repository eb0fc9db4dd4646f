#pragma once
// Database: one open connection to the clinical database, set up for clinical use.
// On SQLite: the file is created owner-only (0600); every connection gets
// foreign_keys=ON, journal_mode=WAL, synchronous=FULL and a busy timeout; the schema is
// migrated in order (each migration one transaction); a file from a newer build, a
// corrupt or truncated file is refused with a message naming it, and left untouched.
// On open, sessions whose process died are marked interrupted.
//
// Only an open that may create (OpenOptions::create_if_missing) initialises a missing or
// empty database; every other open refuses a database that is missing, empty or not an
// EgoReach database. A -wal file that does not belong to the database is refused before
// any connection could replay it (docs/database.md, "Guarantees").
//
// A read-only open writes nothing: not the database, not its -wal or -shm, and it creates
// no file. When no other connection uses the database it reads a snapshot without
// taking part in SQLite's locking; check_unchanged() then says whether another process
// changed the file meanwhile (a read that must be consistent calls it at the end).
//
// Damage (a stored checksum that does not match, SQLite reporting a malformed file) found
// by any read is recorded: the connection refuses writes from then on, and on SQLite the
// finding is appended to the damage record "<database>-damaged", which makes every later
// read-write open refuse until the database is restored (or checked clean).
//
// Within one process, a file another Database has open is in use and is not examined again
// (closing any descriptor of a file drops every POSIX lock the process holds on it,
// SQLite's included), so every SQLite connection of the process goes through Database.
//
// A Database belongs to the thread that opened it (a Qt SQL rule); open another one per
// thread or process.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <QSqlDatabase>

#include "egoreach/core/result.h"
#include "egoreach/db/database_location.h"
#include "egoreach/db/dialect.h"

namespace egoreach::db {

// An open file's identity: device and inode.
using FileKey = std::pair<std::uint64_t, std::uint64_t>;

struct OpenOptions {
  // Initialise a database that does not exist yet or is empty (0 bytes; on PostgreSQL a
  // database without tables). Only `db init`, `demo` and tests create.
  bool create_if_missing = true;
  bool read_only = false;  // no PRAGMA that writes, no migration, no recovery
  // A read-only open refuses a database at an older schema version (it must be migrated
  // by a read-write open first), naming it and both versions; maintenance that reads any
  // version (check, backup, restore) accepts it.
  bool accept_older_schema = false;
  bool migrate = true;
  int busy_timeout_ms = 10000;
  // Migrate only up to this version (tests of migrations from earlier versions); -1 = latest.
  int target_version = -1;
  // Refuse a read-write open while a damage record exists (restore replaces such a file).
  bool refuse_if_damaged = true;
  // Write the damage record when damage is found (not for a backup being examined).
  bool record_damage = true;
};

// How a read-only SQLite connection reads (docs/database.md, "Reading without writing").
enum class ReadMode {
  kReadWrite,    // not read-only
  kShared,       // another connection uses the database: read through SQLite's locks
  kImmutable,    // nobody uses it and there is no log: the file alone, no locks, no sidecars
  kPrivateView,  // nobody uses it and it has a log: the log read in a private view
  kServer,       // PostgreSQL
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
  ReadMode read_mode() const { return read_mode_; }

  Result<int> schema_version() const;
  // Sessions this open found abandoned by a dead process and marked interrupted.
  const std::vector<std::int64_t>& recovered_sessions() const { return recovered_sessions_; }

  // Ok when the snapshot a kImmutable or kPrivateView connection reads is still the file
  // on disk (same database file and -wal: inode, size, modification time); an error
  // naming the file when another process changed it while it was read.
  Status check_unchanged() const;

  // Damage: the first finding of this connection, and the damage record found at open.
  bool damaged() const { return !damage_.empty(); }
  const std::string& damage() const { return damage_; }
  const std::optional<std::string>& damage_record() const { return damage_record_; }
  // Records a finding (see above). Writes are refused afterwards; the damage record is
  // written when `record` and the open allowed it (best effort: a read-only folder keeps
  // no record).
  void note_damage(const std::string& finding, bool record = true) const;

 private:
  struct FileStamp {
    bool exists = false;
    std::uint64_t inode = 0, size = 0;
    std::int64_t mtime_ns = 0;
  };
  Database(DatabaseLocation location, std::string connection_name, bool read_only);
  // Opens the QSQLITE connection for the location and read mode, and reads the schema.
  static Status connect_sqlite(const Database& db);
  void close();
  static FileStamp stamp(const std::string& path);

  DatabaseLocation location_;
  Dialect dialect_{Backend::kSqlite};
  std::string connection_name_;
  bool read_only_ = false;
  ReadMode read_mode_ = ReadMode::kReadWrite;
  bool records_damage_ = false;  // SQLite, once the file is known to be EgoReach's
  FileStamp file_stamp_, wal_stamp_;
  std::vector<std::int64_t> recovered_sessions_;
  std::optional<std::string> damage_record_;
  mutable std::string damage_;
  std::optional<FileKey> open_file_;  // SQLite: registered as open in this process
};

}  // namespace egoreach::db
