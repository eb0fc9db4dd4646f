#pragma once
// The audit log: who changed what, and when. Append-only, enforced by the database
// (triggers abort UPDATE and DELETE). Repositories append inside the transaction of the
// change itself, so a change and its audit row commit or vanish together.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"

namespace egoreach::db {

struct AuditEntry {
  std::int64_t id = 0;
  std::int64_t at_ms = 0;                     // ms since the Unix epoch, UTC
  std::optional<std::int64_t> actor_user_id;  // empty for the local operator
  std::string actor;                          // Principal::describe()
  std::string action;                         // "insert", "update", "login_failed", ...
  std::string table_name;
  std::optional<std::int64_t> row_id;
  std::optional<std::int64_t> patient_id;
  std::string details;  // never a password or a hash
};

class AuditLog {
 public:
  explicit AuditLog(const Database& db) : db_(db) {}

  Status append(const Principal& who, std::string_view action, std::string_view table,
                std::optional<std::int64_t> row_id, std::optional<std::int64_t> patient_id,
                std::string_view details);
  // Administrators only; newest first; all patients when patient_id is empty.
  Result<std::vector<AuditEntry>> list(const Principal& who,
                                       std::optional<std::int64_t> patient_id = std::nullopt,
                                       int limit = 1000) const;

 private:
  const Database& db_;
};

}  // namespace egoreach::db
