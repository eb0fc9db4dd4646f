#pragma once
// What a database location holds, read without writing (any thread): the first start and
// the administration's connection test ask it before anything opens the database for use.

#include "egoreach/core/result.h"
#include "egoreach/db/database_location.h"

namespace egoreach::ui {

// The stored schema version; 0 when the location holds no clinic yet (a missing SQLite
// file, a server database without tables). A newer schema, a foreign or unreachable
// database is an error saying so (Database::open's).
Result<int> stored_schema_version(const db::DatabaseLocation& location);

}  // namespace egoreach::ui
