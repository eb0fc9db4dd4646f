#pragma once
// Files of every kind for the tests of input and output files: sparse files of any size,
// FIFOs, sockets and device nodes, and what a folder holds afterwards.

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace egoreach::test {

inline std::string file_content(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// lstat's mode: the link itself for a link.
inline mode_t mode_of(const std::string& path) {
  struct stat st {};
  ::lstat(path.c_str(), &st);
  return st.st_mode;
}

// Every entry of `folder`, hidden ones included, sorted.
inline std::vector<std::string> folder_entries(const std::string& folder) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(folder))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// No ".<name>.<random>.tmp" of core/io/atomic_file.h among `names`.
inline bool no_temporary_in(const std::vector<std::string>& names) {
  return std::none_of(names.begin(), names.end(), [](const std::string& n) {
    return n.size() > 4 && n.front() == '.' && n.compare(n.size() - 4, 4, ".tmp") == 0;
  });
}

// A file of `bytes` NUL bytes that takes no disk space; false on failure.
inline bool make_sparse_file(const std::string& path, long long bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  const bool made = fd >= 0 && ::ftruncate(fd, bytes) == 0;
  if (fd >= 0)
    ::close(fd);
  return made;
}

// A listening-free Unix socket bound at `path` (its descriptor, to close), or -1.
inline int bind_socket(const std::string& path) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  if (path.size() >= sizeof(address.sun_path))
    return -1;
  std::strcpy(address.sun_path, path.c_str());
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  if (fd >= 0 && ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

// A character device for the tests that writers refuse devices: a node of /dev/null's
// device at `wanted` where the process may make one (root), otherwise /dev/null itself,
// which an unprivileged process could not replace anyway.
inline std::string character_device(const std::string& wanted) {
  return ::mknod(wanted.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0 ? wanted : "/dev/null";
}

}  // namespace egoreach::test
