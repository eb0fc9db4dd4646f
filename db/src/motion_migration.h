#pragma once
// Schema version 6: motion recordings stored in format 1 (36.7 kB per second of 20
// joints) re-encoded in format 2 (motion_format.h). Runs before the migration's own
// transaction, in batches of a few recordings, each batch one transaction. Each
// recording is decoded, encoded, and the new blob decoded again and compared with the
// old one's frames; only when every joint of every frame is within the format's
// tolerances does the new blob replace the old (UPDATE ... WHERE format_version = 1, so
// a concurrent or repeated run converts nothing twice). A recording that cannot be
// decoded, or whose conversion fails the comparison, is left exactly as it is, and an
// audit_log row (action "migrate", table motion_recordings) names it and why. An
// interrupted conversion keeps the batches it committed; the next open resumes it.

#include <cstdint>
#include <string>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"

namespace egoreach::db::detail {

struct LegacyConversion {
  std::int64_t converted = 0;
  std::int64_t kept = 0;                           // left in format 1, each with an audit row
  std::int64_t bytes_before = 0, bytes_after = 0;  // of the converted recordings
};

Result<LegacyConversion> convert_legacy_recordings(const Database& db, const std::string& step);

}  // namespace egoreach::db::detail
