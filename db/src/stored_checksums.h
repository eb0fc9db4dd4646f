#pragma once
// The repositories' side of the row checksums (egoreach/db/row_checksums.h): binding a
// checksum with its value, checking one read back, reporting a damaged row, and filling
// them in (migration 7).

#include <optional>
#include <string>
#include <string_view>

#include <QByteArray>
#include <QVariant>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/row_checksums.h"

namespace egoreach::db::detail {

// True when the database has the checksum columns (schema version 7 or later).
Result<bool> has_row_checksums(const Database& db);

// The checksum column's value for stored bytes; for an optional text, NULL with NULL.
QVariant checksum_value(const QByteArray& stored);
QVariant checksum_value(const std::optional<std::string>& text);

// What is wrong when `stored` (NULL when `is_null`) does not match `checksum`, for a
// message ("the checksum of details does not match"); nothing when it matches.
std::optional<std::string> checksum_problem(const QByteArray& stored, bool is_null,
                                            const QVariant& checksum, std::string_view what);

// A row read back damaged (a checksum that fails, a value its table's CHECK never lets
// in): notes the damage on the connection and gives the error naming the row.
Error damaged_row(const Database& db, const DamagedRow& row);

// Migration 7: computes the checksum of every existing recording and trial details, in
// batches, inside the caller's transaction.
Status fill_row_checksums(const Database& db, std::string_view where);

}  // namespace egoreach::db::detail
