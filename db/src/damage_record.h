#pragma once
// The damage record of an SQLite database: "<database>-damaged", a text file (owner-only)
// listing what was found damaged and when, one finding per line. While it exists, every
// read-write open of the database is refused; `db restore` moves it to the safety copy of
// the database it replaces, and a `db check` that finds nothing wrong removes it.

#include <optional>
#include <string>
#include <vector>

#include "egoreach/core/result.h"

namespace egoreach::db::detail {

std::string damage_record_path(const std::string& db_path);

// The record's text, or nothing when there is none.
std::optional<std::string> read_damage_record(const std::string& db_path);

// Appends findings (timestamped, UTC) to the record, creating it when needed.
Status append_damage_record(const std::string& db_path, const std::vector<std::string>& findings);

}  // namespace egoreach::db::detail
