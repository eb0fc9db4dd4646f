#pragma once
// Checks an existing SQLite file before any connection touches it, so that a file that
// is not a database, or one cut short, is refused with a clear message and never written.

#include <string>

#include "egoreach/core/result.h"

namespace egoreach::db::detail {

// Ok for an empty file (a database not yet initialised) or a well-formed SQLite 3 header
// whose declared size fits in the file.
Status probe_sqlite_file(const std::string& path);

}  // namespace egoreach::db::detail
