#pragma once
// The --db option shared by the database commands: the SQLite file to use, by default
// the platform's application-data location (egoreach::db::default_database_path()), or a
// PostgreSQL server, postgresql://user@host:port/database (db::DatabaseLocation::
// from_argument; the password from PGPASSWORD or libpq's password file).

#include <string>

#include "cli/argument_list.h"
#include "egoreach/db/database.h"

namespace egoreach::cli {

std::string database_path(const ArgumentList& args);

// Opens an existing EgoReach database read-only: commands that only read never write it
// (nor its -wal and -shm), and work on read-only media. A database recorded as damaged is
// opened with a warning on standard error. A database at an older schema version is
// refused (it must be migrated by a read-write open first) unless the command reads only
// what every version stores the same way (kAnyVersion).
enum class SchemaAge { kLatestOnly, kAnyVersion };
Result<db::Database> open_database_for_reading(const std::string& command, const std::string& path,
                                               SchemaAge accepted = SchemaAge::kLatestOnly);

// Opens an existing EgoReach database read-write (migrating it): never creates one, and
// refuses one recorded as damaged.
Result<db::Database> open_database_for_writing(const std::string& path);

// Prints "egoreach-cli <command>: <message>" on standard error and gives `status`.
int report_error(const std::string& command, const std::string& message, int status = 1);

}  // namespace egoreach::cli
