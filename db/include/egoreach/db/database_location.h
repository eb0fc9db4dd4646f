#pragma once
// Where a database lives: an SQLite file or a PostgreSQL server.

#include <string>

#include "egoreach/core/result.h"
#include "egoreach/db/dialect.h"

namespace egoreach::db {

struct DatabaseLocation {
  Backend backend = Backend::kSqlite;
  std::string sqlite_path;  // absolute or relative file path (SQLite)
  // "host=H;port=P;user=U;dbname=D[;password=W]" (PostgreSQL), the form of
  // EGOREACH_TEST_PGSQL.
  std::string pg_conninfo;
  // A password typed for this run (PostgreSQL), kept in memory only and never described;
  // empty: libpq's own sources (PGPASSWORD, the password file ~/.pgpass or PGPASSFILE).
  std::string pg_password;

  static DatabaseLocation sqlite(std::string path);
  static DatabaseLocation postgres(std::string conninfo);
  // A command line's --db: "postgresql://[user@]host[:port]/dbname" (or "postgres://")
  // names a server, anything else an SQLite file. A password in the address is refused:
  // it would show in the process list (PGPASSWORD or the password file give it).
  static Result<DatabaseLocation> from_argument(const std::string& text);

  // For messages: the file path, or "postgresql://user@host:port/dbname" (no password).
  std::string describe() const;
  // The form from_argument reads back (no password): what a game process is given.
  std::string argument() const { return describe(); }
};

struct PgConnectionInfo {
  std::string host;
  int port = 5432;
  std::string user;
  std::string dbname;
  std::string password;
};
// Parses "key=value;key=value"; an error names the bad key.
Result<PgConnectionInfo> parse_pg_conninfo(const std::string& conninfo);
// The "key=value;..." form of `info`, without its password.
std::string pg_conninfo_of(const PgConnectionInfo& info);

// The default SQLite file: <QStandardPaths::AppDataLocation>/egoreach.sqlite, where the
// application is named "EgoReach" when Qt was not told a name; EGOREACH_DB overrides it.
std::string default_database_path();

}  // namespace egoreach::db
