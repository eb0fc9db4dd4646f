#pragma once
// The write-ahead log (<database>-wal) of an SQLite database, read without SQLite so that
// a log that is not the database's is refused before any connection could replay it into
// the database file. Format: https://sqlite.org/fileformat2.html#the_write_ahead_log (a
// 32-byte header: magic, format version 3007000, page size, checkpoint sequence, two
// salts, a checksum of the first 24 bytes; then frames of a 24-byte header and one page).

#include <cstdint>
#include <string>

#include "egoreach/core/result.h"

namespace egoreach::db::detail {

struct WalSummary {
  bool present = false;  // false: no -wal file, or an empty one (nothing to replay)
  std::uint64_t size_bytes = 0;
  std::uint32_t page_size = 0;
  // Frames SQLite would replay: the valid frames (salts of the header, checksum chain
  // intact) up to the last commit frame among them.
  std::uint32_t committed_frames = 0;
  std::uint32_t transactions = 0;
};

// Reads `<db_path>-wal`. Refuses, naming the file, a log that SQLite would ignore or that
// cannot belong to a database of `db_page_size`: too short for its header, a wrong magic
// or format version, a header failing its checksum, another page size; and a log damaged
// after it was written: a frame failing its checksum followed by intact commits of two
// more transactions (SQLite would drop them silently; a crash cuts only the last one).
Result<WalSummary> inspect_wal(const std::string& db_path, std::uint32_t db_page_size);

}  // namespace egoreach::db::detail
