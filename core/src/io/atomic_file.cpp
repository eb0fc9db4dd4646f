#include "egoreach/core/io/atomic_file.h"

#include <cassert>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <random>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace egoreach {
namespace {

// Linux's own limit on a chain of links (MAXSYMLINKS).
constexpr int kMaxLinkHops = 40;
// Left free in the temporary file's name for a writer's own suffixes ("-journal").
constexpr std::size_t kReservedSuffixBytes = 16;
constexpr int kTemporaryNameAttempts = 16;

std::string system_error(int error) {
  return std::strerror(error);
}

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd = -1) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() { reset(); }
  int get() const { return fd_; }
  int release() { return std::exchange(fd_, -1); }
  void reset(int fd = -1) {
    if (fd_ >= 0)
      ::close(fd_);
    fd_ = fd;
  }

 private:
  int fd_;
};

// What lstat says a path is, for "it is a device" messages; empty for a regular file.
std::string non_regular_kind(mode_t mode) {
  if (S_ISREG(mode))
    return {};
  if (S_ISDIR(mode))
    return "a folder";
  if (S_ISCHR(mode) || S_ISBLK(mode))
    return "a device";
  if (S_ISFIFO(mode))
    return "a FIFO";
  if (S_ISSOCK(mode))
    return "a socket";
  return "not a regular file";
}

struct Destination {
  std::string path;  // the final target of any link chain
  bool exists = false;
  struct stat info {};
};

Result<Destination> resolve_links(const std::string& path) {
  Destination destination;
  destination.path = path;
  for (int hops = 0;; ++hops) {
    if (::lstat(destination.path.c_str(), &destination.info) != 0) {
      if (errno == ENOENT)
        return destination;  // a new file (also the target of a dangling link)
      return make_error("cannot write " + destination.path + ": " + system_error(errno));
    }
    if (!S_ISLNK(destination.info.st_mode)) {
      destination.exists = true;
      return destination;
    }
    if (hops == kMaxLinkHops)
      return make_error("cannot write " + path + ": too many levels of symbolic links");
    std::string target(PATH_MAX, '\0');
    const ssize_t n = ::readlink(destination.path.c_str(), target.data(), target.size());
    if (n < 0)
      return make_error("cannot write " + destination.path + ": " + system_error(errno));
    if (static_cast<std::size_t>(n) >= target.size() || n == 0)
      return make_error("cannot write " + destination.path + ": unusable symbolic link");
    target.resize(static_cast<std::size_t>(n));
    if (target.front() != '/') {
      const std::size_t slash = destination.path.rfind('/');
      target =
          (slash == std::string::npos ? std::string() : destination.path.substr(0, slash + 1)) +
          target;
    }
    destination.path = std::move(target);
  }
}

// "dir/sub/name" -> ("dir/sub/", "name"); "name" -> ("", "name"); "/name" -> ("/", "name").
std::pair<std::string, std::string> split_folder(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos)
    return {std::string(), path};
  return {path.substr(0, slash + 1), path.substr(slash + 1)};
}

Result<int> open_folder(const std::string& folder_prefix, const std::string& for_path) {
  const std::string folder = folder_prefix.empty() ? std::string(".") : folder_prefix;
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    return make_error("cannot write " + for_path + ": cannot open its folder " + folder + ": " +
                      system_error(errno));
  }
  return fd;
}

bool usable_name(const std::string& name) {
  return !name.empty() && name != "." && name != "..";
}

// ".<start of name>.<8 random characters>.tmp", within the folder's NAME_MAX.
std::string temporary_name(int folder_fd, const std::string& name) {
  static constexpr char kAlphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  const long limit = ::fpathconf(folder_fd, _PC_NAME_MAX);
  const std::size_t name_max = limit > 0 ? static_cast<std::size_t>(limit) : NAME_MAX;
  constexpr std::size_t kFixedBytes = 1 + 1 + 8 + 4;  // ".", ".", random, ".tmp"
  const std::size_t room = name_max > kFixedBytes + kReservedSuffixBytes
                               ? name_max - kFixedBytes - kReservedSuffixBytes
                               : 0;
  std::random_device random;
  std::string suffix(8, 'x');
  for (char& c : suffix)
    c = kAlphabet[random() % (sizeof(kAlphabet) - 1)];
  return "." + name.substr(0, room) + "." + suffix + ".tmp";
}

Status write_all(int fd, std::string_view data, const std::string& what) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR)
        continue;
      return make_error("cannot write " + what + ": " + system_error(errno));
    }
    data.remove_prefix(static_cast<std::size_t>(n));
  }
  return {};
}

// A complete file `name` in the folder `folder_fd`: written, flushed, given `mode`.
Status write_new_file_at(int folder_fd, const std::string& name, std::string_view content,
                         unsigned mode, const std::string& what) {
  FileDescriptor fd(::openat(folder_fd, name.c_str(),
                             O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600));
  if (fd.get() < 0)
    return make_error("cannot write " + what + ": " + system_error(errno));
  if (Status s = write_all(fd.get(), content, what); !s)
    return s;
  if (::fchmod(fd.get(), mode) != 0 || ::fsync(fd.get()) != 0)
    return make_error("cannot write " + what + ": " + system_error(errno));
  if (::close(fd.release()) != 0)
    return make_error("cannot write " + what + ": " + system_error(errno));
  return {};
}

}  // namespace

Result<AtomicReplacement> AtomicReplacement::begin(const std::string& path,
                                                   unsigned new_file_mode) {
  auto resolved = resolve_links(path);
  if (!resolved)
    return Error{resolved.error()};
  const Destination& destination = resolved.value();
  const std::string shown =
      destination.path == path ? path : path + " (a link to " + destination.path + ")";
  if (destination.exists) {
    const std::string kind = non_regular_kind(destination.info.st_mode);
    if (!kind.empty()) {
      return make_error("cannot write " + shown + ": it is " + kind +
                        "; only a regular file is replaced, nothing was written");
    }
  }
  auto [folder, name] = split_folder(destination.path);
  if (!usable_name(name))
    return make_error("cannot write " + shown + ": it names a folder, not a file");

  AtomicReplacement replacement;
  replacement.destination_ = destination.path;
  replacement.name_ = name;
  if (destination.exists) {
    replacement.mode_ = destination.info.st_mode & 0777;
    replacement.owner_ = destination.info.st_uid;
    replacement.group_ = destination.info.st_gid;
    replacement.keep_owner_ =
        destination.info.st_uid != ::geteuid() || destination.info.st_gid != ::getegid();
  } else {
    replacement.mode_ = new_file_mode & 0777;
  }
  auto folder_fd = open_folder(folder, shown);
  if (!folder_fd)
    return Error{folder_fd.error()};
  replacement.folder_fd_ = folder_fd.value();
  for (int attempt = 0; attempt < kTemporaryNameAttempts; ++attempt) {
    replacement.temporary_name_ = temporary_name(replacement.folder_fd_, name);
    replacement.fd_ = ::openat(replacement.folder_fd_, replacement.temporary_name_.c_str(),
                               O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (replacement.fd_ >= 0 || errno != EEXIST)
      break;
  }
  if (replacement.fd_ < 0) {
    const int error = errno;
    replacement.temporary_name_.clear();
    return make_error("cannot write " + shown +
                      ": cannot create a temporary file in its folder: " + system_error(error));
  }
  replacement.temporary_path_ = folder + replacement.temporary_name_;
  return replacement;
}

AtomicReplacement::AtomicReplacement(AtomicReplacement&& other) noexcept {
  *this = std::move(other);
}

AtomicReplacement& AtomicReplacement::operator=(AtomicReplacement&& other) noexcept {
  if (this != &other) {
    discard();
    destination_ = std::move(other.destination_);
    name_ = std::move(other.name_);
    temporary_name_ = std::exchange(other.temporary_name_, std::string());
    temporary_path_ = std::move(other.temporary_path_);
    folder_fd_ = std::exchange(other.folder_fd_, -1);
    fd_ = std::exchange(other.fd_, -1);
    mode_ = other.mode_;
    keep_owner_ = other.keep_owner_;
    owner_ = other.owner_;
    group_ = other.group_;
  }
  return *this;
}

AtomicReplacement::~AtomicReplacement() {
  discard();
}

void AtomicReplacement::discard() {
  if (fd_ >= 0)
    ::close(std::exchange(fd_, -1));
  if (folder_fd_ >= 0 && !temporary_name_.empty())
    ::unlinkat(folder_fd_, temporary_name_.c_str(), 0);
  temporary_name_.clear();
  if (folder_fd_ >= 0)
    ::close(std::exchange(folder_fd_, -1));
}

Status AtomicReplacement::write(std::string_view data) {
  assert(fd_ >= 0);
  Status written = write_all(fd_, data, destination_);
  if (!written)
    discard();
  return written;
}

Status AtomicReplacement::commit() {
  assert(fd_ >= 0);
  auto fail = [this](const std::string& what) {
    const std::string message = "cannot write " + destination_ + ": " + what;
    discard();
    return make_error(message);
  };
  if (::fsync(fd_) != 0)
    return fail(system_error(errno));
  // The owner first: changing it clears set-id bits, and the mode is set after it.
  if (keep_owner_ && ::fchown(fd_, owner_, group_) != 0 &&
      ::fchown(fd_, static_cast<uid_t>(-1), group_) != 0) {
    // Neither the owner nor the group may be kept (this process may not give files away):
    // the new file is this process's, with the original's mode.
  }
  if (::fchmod(fd_, mode_) != 0)
    return fail(system_error(errno));
  if (::close(std::exchange(fd_, -1)) != 0)
    return fail(system_error(errno));
  // What begin() checked may have changed since; a regular file or nothing is replaced.
  struct stat now {};
  if (::fstatat(folder_fd_, name_.c_str(), &now, AT_SYMLINK_NOFOLLOW) == 0 && !S_ISREG(now.st_mode))
    return fail("it became " + non_regular_kind(now.st_mode) + " while being written");
  if (::renameat(folder_fd_, temporary_name_.c_str(), folder_fd_, name_.c_str()) != 0)
    return fail(system_error(errno));
  temporary_name_.clear();
  const bool flushed = ::fsync(folder_fd_) == 0;
  const int error = errno;
  discard();
  if (!flushed)
    return make_error(destination_ + ": written, but its folder could not be flushed to disk: " +
                      system_error(error));
  return {};
}

Status replace_file_atomically(const std::string& path, std::string_view content,
                               unsigned new_file_mode) {
  auto replacement = AtomicReplacement::begin(path, new_file_mode);
  if (!replacement)
    return Error{replacement.error()};
  if (Status s = replacement.value().write(content); !s)
    return s;
  return replacement.value().commit();
}

Status write_new_folder_atomically(const std::string& folder,
                                   const std::vector<std::pair<std::string, std::string>>& files) {
  std::string path = folder;
  while (path.size() > 1 && path.back() == '/')
    path.pop_back();
  auto [parent, name] = split_folder(path);
  if (!usable_name(name))
    return make_error("cannot write " + folder + ": not a name for a new folder");
  struct stat info {};
  if (::lstat(path.c_str(), &info) == 0)
    return make_error("cannot write " + folder + ": it already exists; choose a new folder");
  if (errno != ENOENT)
    return make_error("cannot write " + folder + ": " + system_error(errno));
  auto parent_result = open_folder(parent, folder);
  if (!parent_result)
    return Error{parent_result.error()};
  const FileDescriptor parent_fd(parent_result.value());

  std::string temporary;
  int made = -1;
  for (int attempt = 0; attempt < kTemporaryNameAttempts && made != 0; ++attempt) {
    temporary = temporary_name(parent_fd.get(), name);
    made = ::mkdirat(parent_fd.get(), temporary.c_str(), 0700);
    if (made != 0 && errno != EEXIST)
      break;
  }
  if (made != 0) {
    return make_error("cannot write " + folder +
                      ": cannot create a temporary folder beside it: " + system_error(errno));
  }
  std::vector<std::string> written;
  const FileDescriptor temporary_fd(::openat(parent_fd.get(), temporary.c_str(),
                                             O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
  auto fail = [&](const std::string& message) {
    for (const std::string& file : written)
      ::unlinkat(temporary_fd.get(), file.c_str(), 0);
    ::unlinkat(parent_fd.get(), temporary.c_str(), AT_REMOVEDIR);
    return make_error(message);
  };
  // The umask may have taken bits the owner needs; the folder's mode is set, not requested.
  if (temporary_fd.get() < 0 || ::fchmod(temporary_fd.get(), kPatientDataFolderMode) != 0)
    return fail("cannot write " + folder + ": " + system_error(errno));
  for (const auto& [file, content] : files) {
    assert(usable_name(file) && file.find('/') == std::string::npos);
    Status s = write_new_file_at(temporary_fd.get(), file, content, kPatientDataFileMode,
                                 folder + "/" + file);
    if (!s) {
      // A partly written file is removed with the others.
      written.push_back(file);
      return fail(s.error());
    }
    written.push_back(file);
  }
  if (::fsync(temporary_fd.get()) != 0)
    return fail("cannot write " + folder + ": " + system_error(errno));
#ifdef RENAME_NOREPLACE
  // Never merged with, nor put over, a folder that appeared meanwhile.
  int renamed = ::renameat2(parent_fd.get(), temporary.c_str(), parent_fd.get(), name.c_str(),
                            RENAME_NOREPLACE);
  if (renamed != 0 && (errno == EINVAL || errno == ENOSYS))
    renamed = ::renameat(parent_fd.get(), temporary.c_str(), parent_fd.get(), name.c_str());
#else
  const int renamed = ::renameat(parent_fd.get(), temporary.c_str(), parent_fd.get(), name.c_str());
#endif
  if (renamed != 0)
    return fail("cannot write " + folder + ": " + system_error(errno));
  if (::fsync(parent_fd.get()) != 0)
    return make_error(
        folder + ": written, but its folder could not be flushed to disk: " + system_error(errno));
  return {};
}

}  // namespace egoreach
