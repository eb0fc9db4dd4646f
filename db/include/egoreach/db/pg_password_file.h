#pragma once
// libpq's password file (https://www.postgresql.org/docs/current/libpq-pgpass.html): one
// line "hostname:port:database:username:password" per server, ':' and '\' escaped with
// '\'. libpq reads it for every connection that gives no password, and ignores it unless
// only its owner may read it (mode 0600), so the dashboard and its game processes find
// the password there and nothing else stores it.

#include <string>

#include "egoreach/core/result.h"
#include "egoreach/db/database_location.h"

namespace egoreach::db {

// PGPASSFILE when set, else ~/.pgpass (empty when HOME is not set either).
std::string pg_password_file_path();

// Writes `password` for the server of `info` (host, port, database, user) into the file at
// `path`: an existing line for the same four fields is replaced, every other line kept as
// it was; the file is replaced atomically and left with mode 0600.
Status remember_pg_password(const std::string& path, const PgConnectionInfo& info,
                            const std::string& password);

}  // namespace egoreach::db
