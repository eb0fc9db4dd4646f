#include "database_file_probe.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>

#include <sys/stat.h>

namespace egoreach::db::detail {

namespace {
std::uint32_t be32(const unsigned char* p) {
  return (static_cast<std::uint32_t>(p[0]) << 24) | (static_cast<std::uint32_t>(p[1]) << 16) |
         (static_cast<std::uint32_t>(p[2]) << 8) | static_cast<std::uint32_t>(p[3]);
}
}  // namespace

Status probe_sqlite_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    return make_error(path + ": cannot read: " + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode))
    return make_error(path + ": not a regular file");
  const auto size = static_cast<std::uint64_t>(st.st_size);
  if (size == 0)
    return {};
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return make_error(path + ": cannot open for reading");
  // The 100-byte database header (https://sqlite.org/fileformat.html, section 1.3).
  std::array<unsigned char, 100> header{};
  in.read(reinterpret_cast<char*>(header.data()), static_cast<std::streamsize>(header.size()));
  if (in.gcount() != static_cast<std::streamsize>(header.size())) {
    return make_error(path + ": not a database: only " + std::to_string(size) +
                      " bytes, shorter than an SQLite header");
  }
  if (std::memcmp(header.data(), "SQLite format 3", 16) != 0) {
    return make_error(path +
                      ": not a database (no SQLite 3 header): corrupt or another kind of file");
  }
  std::uint32_t page_size = (static_cast<std::uint32_t>(header[16]) << 8) | header[17];
  if (page_size == 1)
    page_size = 65536;
  if (page_size < 512 || (page_size & (page_size - 1)) != 0) {
    return make_error(path + ": corrupt database header (page size " + std::to_string(page_size) +
                      ")");
  }
  // With a write-ahead log present, the main file may lag its header (a checkpoint
  // killed half-way writes page 1 first); SQLite completes it from the log on open.
  struct stat wal {};
  if (::stat((path + "-wal").c_str(), &wal) == 0 && wal.st_size > 0)
    return {};
  const std::uint32_t change_counter = be32(&header[24]);
  const std::uint32_t page_count = be32(&header[28]);
  const std::uint32_t valid_for = be32(&header[92]);
  // The in-header size is only meaningful when written by SQLite 3.7.0+ in the same
  // transaction as the change counter.
  if (page_count != 0 && change_counter == valid_for) {
    const std::uint64_t declared = static_cast<std::uint64_t>(page_count) * page_size;
    if (declared > size) {
      return make_error(path + ": truncated database: its header declares " +
                        std::to_string(declared) + " bytes but the file has " +
                        std::to_string(size));
    }
  }
  if (size % page_size != 0) {
    return make_error(path + ": truncated or corrupt database: size " + std::to_string(size) +
                      " is not a multiple of the page size " + std::to_string(page_size));
  }
  return {};
}

}  // namespace egoreach::db::detail
