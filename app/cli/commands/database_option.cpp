#include "cli/commands/database_option.h"

#include <cstdio>

#include <sys/stat.h>

namespace egoreach::cli {

namespace {

// The error, with what to do about it when the answer is another command.
std::string with_advice(const std::string& error, const db::DatabaseLocation& location) {
  if (location.backend != db::Backend::kSqlite)
    return error;
  const std::string& path = location.sqlite_path;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    return "no database at " + path + " (create one with: egoreach-cli db init --db " + path + ")";
  }
  if (error.find("recorded as damaged") != std::string::npos) {
    return error + ": egoreach-cli db restore --from BACKUP --db " + path;
  }
  return error;
}

}  // namespace

std::string database_path(const ArgumentList& args) {
  if (auto path = args.value("db"))
    return *path;
  return db::default_database_path();
}

Result<db::Database> open_database_for_reading(const std::string& command, const std::string& path,
                                               SchemaAge accepted) {
  db::OpenOptions options;
  options.read_only = true;
  options.accept_older_schema = accepted == SchemaAge::kAnyVersion;
  auto location = db::DatabaseLocation::from_argument(path);
  if (!location)
    return make_error(location.error());
  auto db = db::Database::open(location.value(), options);
  if (!db)
    return make_error(with_advice(db.error(), location.value()));
  if (db.value().damage_record()) {
    std::fprintf(stderr,
                 "egoreach-cli %s: warning: %s is recorded as damaged (see %s-damaged); check "
                 "it with: egoreach-cli db check --db %s\n",
                 command.c_str(), path.c_str(), path.c_str(), path.c_str());
  }
  return db;
}

Result<db::Database> open_database_for_writing(const std::string& path) {
  db::OpenOptions options;
  options.create_if_missing = false;
  auto location = db::DatabaseLocation::from_argument(path);
  if (!location)
    return make_error(location.error());
  auto db = db::Database::open(location.value(), options);
  if (!db)
    return make_error(with_advice(db.error(), location.value()));
  return db;
}

int report_error(const std::string& command, const std::string& message, int status) {
  std::fprintf(stderr, "egoreach-cli %s: %s\n", command.c_str(), message.c_str());
  return status;
}

}  // namespace egoreach::cli
