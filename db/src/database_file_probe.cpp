#include "database_file_probe.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace egoreach::db::detail {

namespace {
std::uint32_t be32(const unsigned char* p) {
  return (static_cast<std::uint32_t>(p[0]) << 24) | (static_cast<std::uint32_t>(p[1]) << 16) |
         (static_cast<std::uint32_t>(p[2]) << 8) | static_cast<std::uint32_t>(p[3]);
}
}  // namespace

Result<SqliteFileHeader> probe_sqlite_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    return make_error(path + ": cannot read: " + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode))
    return make_error(path + ": not a regular file");
  const auto size = static_cast<std::uint64_t>(st.st_size);
  SqliteFileHeader result;
  if (size == 0) {
    result.empty = true;
    return result;
  }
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
  result.page_size = page_size;
  // With a write-ahead log present, the main file may lag its header (a checkpoint
  // killed half-way writes page 1 first); SQLite completes it from the log on open.
  struct stat wal {};
  if (::stat((path + "-wal").c_str(), &wal) == 0 && wal.st_size > 0)
    return result;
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
  return result;
}

bool sqlite_file_in_use(const std::string& path) {
  // SQLite's unix VFS: the -shm lock bytes start at 120, eight of them, then the dead man
  // switch (https://sqlite.org/walformat.html#the_wal_index_file_format).
  constexpr off_t kDeadManSwitch = 120 + 8;
  const int fd = ::open((path + "-shm").c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    return false;  // no -shm: no connection uses the log
  struct flock lock {};
  lock.l_type = F_WRLCK;
  lock.l_whence = SEEK_SET;
  lock.l_start = kDeadManSwitch;
  lock.l_len = 1;
  const int rc = ::fcntl(fd, F_OFD_GETLK, &lock);
  ::close(fd);
  // When the lock cannot be tested, assume a live connection: its log is then trusted as
  // SQLite would, rather than examined in a private view that would ignore its locks.
  return rc != 0 || lock.l_type != F_UNLCK;
}

}  // namespace egoreach::db::detail
