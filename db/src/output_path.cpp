#include "egoreach/db/output_path.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace egoreach::db {

namespace {

std::string folder_of(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

Status fsync_folder(const std::string& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0)
    return make_error(folder + ": cannot open folder: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0)
    return make_error(folder + ": cannot flush folder: " + std::strerror(errno));
  return {};
}

Status write_new_file(const std::string& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0)
    return make_error("cannot write " + path + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR)
        continue;
      const int err = errno;
      ::close(fd);
      return make_error("cannot write " + path + ": " + std::strerror(err));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    return make_error("cannot flush " + path + ": " + std::strerror(err));
  }
  if (::close(fd) != 0)
    return make_error("cannot close " + path + ": " + std::strerror(errno));
  return {};
}

}  // namespace

std::string temporary_path_for(const std::string& dest) {
  static std::atomic<int> counter{0};
  return dest + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1));
}

Status write_file_atomically(const std::string& dest, const std::string& content) {
  const std::string tmp = temporary_path_for(dest);
  if (Status s = write_new_file(tmp, content); !s) {
    ::unlink(tmp.c_str());
    return s;
  }
  if (::rename(tmp.c_str(), dest.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    return make_error("cannot write " + dest + ": " + std::strerror(err));
  }
  return fsync_folder(folder_of(dest));
}

Status write_folder_atomically(const std::string& dest_dir,
                               const std::vector<std::pair<std::string, std::string>>& files) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dest_dir, ec)) {
    return make_error("cannot write " + dest_dir + ": it already exists (choose a new folder)");
  }
  const std::string tmp = temporary_path_for(dest_dir);
  if (::mkdir(tmp.c_str(), 0700) != 0) {
    return make_error("cannot write " + dest_dir + ": " + std::strerror(errno) + " (folder " +
                      folder_of(dest_dir) + ")");
  }
  auto cleanup = [&] { fs::remove_all(tmp, ec); };
  for (const auto& [name, content] : files) {
    if (Status s = write_new_file(tmp + "/" + name, content); !s) {
      cleanup();
      return s;
    }
  }
  if (Status s = fsync_folder(tmp); !s) {
    cleanup();
    return s;
  }
  if (::rename(tmp.c_str(), dest_dir.c_str()) != 0) {
    const int err = errno;
    cleanup();
    return make_error("cannot write " + dest_dir + ": " + std::strerror(err));
  }
  return fsync_folder(folder_of(dest_dir));
}

}  // namespace egoreach::db
