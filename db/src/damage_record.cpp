#include "damage_record.h"

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

namespace egoreach::db::detail {

namespace {

constexpr std::size_t kMaxFindingsPerAppend = 200;

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string one_line(const std::string& text) {
  std::string out = text;
  for (char& c : out) {
    if (c == '\n' || c == '\r')
      c = ' ';
  }
  return out;
}

}  // namespace

std::string damage_record_path(const std::string& db_path) {
  return db_path + "-damaged";
}

std::optional<std::string> read_damage_record(const std::string& db_path) {
  std::ifstream in(damage_record_path(db_path), std::ios::binary);
  if (!in)
    return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Status append_damage_record(const std::string& db_path, const std::vector<std::string>& findings) {
  const std::string path = damage_record_path(db_path);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0600);
  if (fd < 0)
    return make_error("cannot write the damage record " + path + ": " + std::strerror(errno));
  std::string text;
  const std::string when = utc_now();
  for (std::size_t i = 0; i < findings.size() && i < kMaxFindingsPerAppend; ++i)
    text += when + " " + one_line(findings[i]) + "\n";
  if (findings.size() > kMaxFindingsPerAppend) {
    text += when + " and " + std::to_string(findings.size() - kMaxFindingsPerAppend) +
            " more findings (a check of the database lists them all)\n";
  }
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0) {
      const int err = errno;
      ::close(fd);
      return make_error("cannot write the damage record " + path + ": " + std::strerror(err));
    }
    done += static_cast<std::size_t>(n);
  }
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0)
    return make_error("cannot flush the damage record " + path + ": " + std::strerror(errno));
  return {};
}

}  // namespace egoreach::db::detail
