#pragma once
// Checks an existing SQLite file before any connection touches it, so that a file that
// is not a database, or one cut short, is refused with a clear message and never written;
// and tells whether another connection has the database open.

#include <cstdint>
#include <string>

#include "egoreach/core/result.h"

namespace egoreach::db::detail {

struct SqliteFileHeader {
  bool empty = false;  // a 0-byte file: no database yet
  std::uint32_t page_size = 0;
};

// An empty file, or a well-formed SQLite 3 header whose declared size fits in the file;
// anything else (missing, not a regular file, not SQLite, truncated) is an error naming
// the file.
Result<SqliteFileHeader> probe_sqlite_file(const std::string& path);

// True when a connection (of any process, this one included) has the WAL database at
// `path` open: SQLite holds a shared lock on the "dead man switch" byte of the -shm file
// for as long as a connection uses it. Only tested (F_OFD_GETLK), never taken.
bool sqlite_file_in_use(const std::string& path);

}  // namespace egoreach::db::detail
