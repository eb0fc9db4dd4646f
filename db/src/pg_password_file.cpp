#include "egoreach/db/pg_password_file.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include <sys/stat.h>

#include "egoreach/core/io/atomic_file.h"

namespace egoreach::db {

namespace {

std::string escaped(const std::string& field) {
  std::string out;
  for (char c : field) {
    if (c == ':' || c == '\\')
      out += '\\';
    out += c;
  }
  return out;
}

// The line's fields, unescaped; fewer than five for a line that is not an entry.
std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields(1);
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size()) {
      fields.back() += line[++i];
    } else if (line[i] == ':' && fields.size() < 5) {
      fields.emplace_back();
    } else {
      fields.back() += line[i];
    }
  }
  return fields;
}

std::vector<std::string> key_of(const PgConnectionInfo& info) {
  return {info.host, std::to_string(info.port), info.dbname, info.user};
}

bool same_server(const std::vector<std::string>& fields, const PgConnectionInfo& info) {
  return fields.size() == 5 &&
         std::vector<std::string>(fields.begin(), fields.begin() + 4) == key_of(info);
}

}  // namespace

std::string pg_password_file_path() {
  if (const char* file = std::getenv("PGPASSFILE"); file != nullptr && *file != '\0')
    return file;
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    return std::string(home) + "/.pgpass";
  return {};
}

Status remember_pg_password(const std::string& path, const PgConnectionInfo& info,
                            const std::string& password) {
  if (path.empty())
    return make_error("no password file: neither PGPASSFILE nor HOME is set");
  if (password.find('\n') != std::string::npos)
    return make_error(path + ": a password with a line break cannot be kept in a password file");
  std::string content;
  std::ifstream in(path, std::ios::binary);
  for (std::string line; std::getline(in, line);) {
    if (!same_server(fields_of(line), info))
      content += line + '\n';
  }
  in.close();
  std::string entry;
  for (const std::string& field : key_of(info))
    entry += escaped(field) + ':';
  content += entry + escaped(password) + '\n';
  if (Status s = replace_file_atomically(path, content, 0600); !s)
    return s;
  // An existing file keeps its mode through the replacement; libpq ignores a password file
  // others may read.
  if (::chmod(path.c_str(), 0600) != 0)
    return make_error(path + ": cannot make it readable by its owner only");
  return {};
}

}  // namespace egoreach::db
