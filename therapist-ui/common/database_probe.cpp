#include "common/database_probe.h"

#include <filesystem>

#include "egoreach/db/database.h"

namespace egoreach::ui {

Result<int> stored_schema_version(const db::DatabaseLocation& location) {
  if (location.backend == db::Backend::kSqlite && !std::filesystem::exists(location.sqlite_path))
    return 0;
  db::OpenOptions options;
  options.read_only = true;
  options.accept_older_schema = true;
  options.create_if_missing = false;
  auto database = db::Database::open(location, options);
  if (!database) {
    // What a clinic's server administrator creates first: a database without tables.
    if (location.backend == db::Backend::kPostgres &&
        database.error().find("an empty database") != std::string::npos)
      return 0;
    return Error{database.error()};
  }
  return database.value().schema_version();
}

}  // namespace egoreach::ui
