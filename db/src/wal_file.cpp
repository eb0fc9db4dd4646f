#include "wal_file.h"

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <vector>

#include <sys/stat.h>

namespace egoreach::db::detail {

namespace {

constexpr std::size_t kHeaderBytes = 32;
constexpr std::size_t kFrameHeaderBytes = 24;
constexpr std::uint32_t kFormatVersion = 3007000;

std::uint32_t be32(const unsigned char* p) {
  return (static_cast<std::uint32_t>(p[0]) << 24) | (static_cast<std::uint32_t>(p[1]) << 16) |
         (static_cast<std::uint32_t>(p[2]) << 8) | static_cast<std::uint32_t>(p[3]);
}
std::uint32_t le32(const unsigned char* p) {
  return (static_cast<std::uint32_t>(p[3]) << 24) | (static_cast<std::uint32_t>(p[2]) << 16) |
         (static_cast<std::uint32_t>(p[1]) << 8) | static_cast<std::uint32_t>(p[0]);
}

// SQLite's WAL checksum: pairs of 32-bit words, in the byte order the magic names.
struct Checksum {
  std::uint32_t s1 = 0, s2 = 0;
  void add(const unsigned char* data, std::size_t bytes, bool big_endian) {
    for (std::size_t i = 0; i + 8 <= bytes; i += 8) {
      const std::uint32_t a = big_endian ? be32(data + i) : le32(data + i);
      const std::uint32_t b = big_endian ? be32(data + i + 4) : le32(data + i + 4);
      s1 += a + s2;
      s2 += b + s1;
    }
  }
  bool equals(const unsigned char* stored) const {
    return be32(stored) == s1 && be32(stored + 4) == s2;
  }
};

}  // namespace

Result<WalSummary> inspect_wal(const std::string& db_path, std::uint32_t db_page_size) {
  const std::string path = db_path + "-wal";
  WalSummary summary;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT)
      return summary;
    return make_error(path + ": cannot read: " + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode))
    return make_error(path + ": the write-ahead log is not a regular file");
  summary.size_bytes = static_cast<std::uint64_t>(st.st_size);
  if (summary.size_bytes == 0)
    return summary;
  summary.present = true;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return make_error(path + ": cannot open the write-ahead log for reading");
  std::array<unsigned char, kHeaderBytes> header{};
  in.read(reinterpret_cast<char*>(header.data()), static_cast<std::streamsize>(header.size()));
  const std::string refused = path + ": refusing the write-ahead log next to " + db_path + ": ";
  if (in.gcount() != static_cast<std::streamsize>(header.size())) {
    return make_error(refused + "only " + std::to_string(summary.size_bytes) +
                      " bytes, shorter than its header");
  }
  const std::uint32_t magic = be32(&header[0]);
  if ((magic & 0xFFFFFFFEu) != 0x377f0682u) {
    return make_error(refused + "not an SQLite write-ahead log (no WAL magic number)");
  }
  const bool big_endian = (magic & 1u) != 0;
  if (be32(&header[4]) != kFormatVersion) {
    return make_error(refused + "unknown WAL format version " + std::to_string(be32(&header[4])));
  }
  Checksum header_sum;
  header_sum.add(header.data(), 24, big_endian);
  if (!header_sum.equals(&header[24]))
    return make_error(refused + "its header fails its checksum (damaged)");
  summary.page_size = be32(&header[8]);
  if (summary.page_size != db_page_size) {
    return make_error(refused + "its page size is " + std::to_string(summary.page_size) +
                      " bytes, the database's " + std::to_string(db_page_size) +
                      ": it belongs to another database");
  }
  const std::uint32_t salt1 = be32(&header[16]);
  const std::uint32_t salt2 = be32(&header[20]);

  // Walk the frames as SQLite's recovery does: stop at the first frame with other salts, a
  // zero page number or a broken checksum chain; what counts is up to the last commit frame
  // before it. Frames of an earlier generation of the log (other salts) may follow.
  enum class Frame { kEnd, kOtherLog, kOurs };
  std::vector<unsigned char> frame(kFrameHeaderBytes + summary.page_size);
  auto read_frame = [&] {
    in.read(reinterpret_cast<char*>(frame.data()), static_cast<std::streamsize>(frame.size()));
    if (in.gcount() != static_cast<std::streamsize>(frame.size()))
      return Frame::kEnd;
    return be32(&frame[0]) != 0 && be32(&frame[8]) == salt1 && be32(&frame[12]) == salt2
               ? Frame::kOurs
               : Frame::kOtherLog;
  };
  auto checksum_after = [&](Checksum seed) {
    seed.add(frame.data(), 8, big_endian);
    seed.add(frame.data() + kFrameHeaderBytes, summary.page_size, big_endian);
    return seed;
  };
  Checksum chain = header_sum;
  std::uint32_t frames = 0;
  Frame read = Frame::kEnd;
  bool broken = false;
  while ((read = read_frame()) == Frame::kOurs) {
    const Checksum next = checksum_after(chain);
    if (!next.equals(&frame[16])) {
      broken = true;
      break;
    }
    chain = next;
    ++frames;
    if (be32(&frame[4]) != 0) {  // a commit frame: the database size in pages after it
      summary.committed_frames = frames;
      ++summary.transactions;
    }
  }
  if (read == Frame::kEnd)
    return summary;
  // SQLite drops every transaction from the frame that ended the walk on. Only the last one
  // can be cut short by a crash (its frames are written after every earlier commit), so a
  // second transaction committed intact from there on means the log was damaged after it
  // was written (a checksum, a salt or a page number): refuse rather than let them be
  // dropped. Past the end, a frame is intact when its checksum follows from the one stored
  // in the frame before, or from the one the frame before should have had (when only its
  // stored checksum was damaged).
  const std::uint32_t bad_frame = frames + 1;
  const std::string why = broken ? " fails its checksum" : " has a damaged salt or page number";
  int lost = be32(&frame[4]) != 0 ? 1 : 0;  // the frame that ended the walk, when a commit
  Checksum stored;
  stored.s1 = be32(&frame[16]);
  stored.s2 = be32(&frame[20]);
  Checksum expected = checksum_after(chain);
  while ((read = read_frame()) != Frame::kEnd) {
    const Checksum after_stored = checksum_after(stored);
    const Checksum after_expected = checksum_after(expected);
    const bool intact = read == Frame::kOurs &&
                        (after_stored.equals(&frame[16]) || after_expected.equals(&frame[16]));
    if (intact && be32(&frame[4]) != 0)
      ++lost;
    stored.s1 = be32(&frame[16]);
    stored.s2 = be32(&frame[20]);
    expected = intact ? stored : after_expected;
  }
  if (lost >= 2) {
    return make_error(path + ": the write-ahead log of " + db_path + " is damaged: frame " +
                      std::to_string(bad_frame) + why + ", and the " + std::to_string(lost) +
                      " committed transactions from it on would be dropped; nothing was "
                      "changed: restore the database from a backup, or move the -wal away to "
                      "open it without them");
  }
  return summary;
}

}  // namespace egoreach::db::detail
