#include "egoreach/core/io/text_file.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace egoreach {
namespace {

// Line accounting carried across the chunks of a read.
class LineMeter {
 public:
  explicit LineMeter(std::size_t max_line_bytes) : max_line_bytes_(max_line_bytes) {}

  // False as soon as the current line is longer than the limit.
  bool add(std::string_view chunk) {
    while (!chunk.empty()) {
      const void* found = std::memchr(chunk.data(), '\n', chunk.size());
      const std::size_t length =
          found == nullptr
              ? chunk.size()
              : static_cast<std::size_t>(static_cast<const char*>(found) - chunk.data());
      current_ += length;
      if (current_ > max_line_bytes_)
        return false;
      if (found == nullptr)
        return true;
      ++line_;
      current_ = 0;
      chunk.remove_prefix(length + 1);
    }
    return true;
  }
  long long line() const { return line_; }

 private:
  std::size_t max_line_bytes_;
  std::size_t current_ = 0;
  long long line_ = 1;
};

Error too_long_line(std::string_view source, long long line, const TextLimits& limits) {
  return make_error(std::string(source) + ":" + std::to_string(line) + ": line longer than " +
                    describe_bytes(limits.max_line_bytes) + " (the limit for " +
                    std::string(limits.kind) + ")");
}

Error too_large_file(std::string_view source, const TextLimits& limits) {
  return make_error(std::string(source) + ": larger than " + describe_bytes(limits.max_file_bytes) +
                    " (the limit for " + std::string(limits.kind) + ")");
}

constexpr std::size_t kChunkBytes = 1 << 16;

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0)
      ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::string describe_bytes(std::size_t bytes) {
  constexpr std::size_t kKiB = 1024, kMiB = kKiB * 1024, kGiB = kMiB * 1024;
  if (bytes >= kGiB && bytes % kGiB == 0)
    return std::to_string(bytes / kGiB) + " GiB";
  if (bytes >= kMiB && bytes % kMiB == 0)
    return std::to_string(bytes / kMiB) + " MiB";
  if (bytes >= kKiB && bytes % kKiB == 0)
    return std::to_string(bytes / kKiB) + " KiB";
  return std::to_string(bytes) + " bytes";
}

Status check_text_limits(std::string_view text, std::string_view source, const TextLimits& limits) {
  if (text.size() > limits.max_file_bytes)
    return too_large_file(source, limits);
  LineMeter meter(limits.max_line_bytes);
  if (!meter.add(text))
    return too_long_line(source, meter.line(), limits);
  return {};
}

Result<std::string> read_text_file(const std::string& path, const TextLimits& limits) {
  // O_NOCTTY: a terminal given as input never becomes the controlling terminal.
  const FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0)
    return make_error(path + ": cannot open for reading: " + std::strerror(errno));
  struct stat info {};
  if (::fstat(fd.get(), &info) != 0)
    return make_error(path + ": cannot read: " + std::strerror(errno));
  if (S_ISDIR(info.st_mode))
    return make_error(path + ": is a folder, not " + std::string(limits.kind));
  std::string text;
  if (S_ISREG(info.st_mode)) {
    if (static_cast<unsigned long long>(info.st_size) > limits.max_file_bytes)
      return too_large_file(path, limits);
    // Room for the last read, which finds the end, so the buffer never grows.
    text.reserve(static_cast<std::size_t>(info.st_size) + kChunkBytes + 1);
  }
  LineMeter meter(limits.max_line_bytes);
  while (true) {
    // At most one byte past the limit is ever held, enough to know it is exceeded.
    const std::size_t room = limits.max_file_bytes + 1 - text.size();
    const std::size_t old_size = text.size();
    text.resize(old_size + std::min(kChunkBytes, room));
    const ssize_t n = ::read(fd.get(), text.data() + old_size, text.size() - old_size);
    if (n < 0) {
      text.resize(old_size);
      if (errno == EINTR)
        continue;
      return make_error(path + ": read error: " + std::strerror(errno));
    }
    text.resize(old_size + static_cast<std::size_t>(n));
    if (n == 0)
      return text;
    if (text.size() > limits.max_file_bytes)
      return too_large_file(path, limits);
    if (!meter.add(std::string_view(text).substr(old_size)))
      return too_long_line(path, meter.line(), limits);
  }
}

}  // namespace egoreach
