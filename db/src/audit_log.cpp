#include "egoreach/db/audit_log.h"

#include "sql.h"

namespace egoreach::db {

Status AuditLog::append(const Principal& who, std::string_view action, std::string_view table,
                        std::optional<std::int64_t> row_id, std::optional<std::int64_t> patient_id,
                        std::string_view details) {
  const std::optional<std::int64_t> user =
      who.user_id > 0 ? std::optional<std::int64_t>(who.user_id) : std::nullopt;
  auto q = detail::run(db_,
                       "INSERT INTO audit_log (at_ms, actor_user_id, actor, action, table_name, "
                       "row_id, patient_id, details) VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                       {QVariant(static_cast<qlonglong>(detail::now_ms())), detail::opt(user),
                        detail::qs(who.describe()), detail::qs(action), detail::qs(table),
                        detail::opt(row_id), detail::opt(patient_id), detail::qs(details)},
                       "table audit_log: append");
  if (!q)
    return make_error(q.error());
  return {};
}

Result<std::vector<AuditEntry>> AuditLog::list(const Principal& who,
                                               std::optional<std::int64_t> patient_id,
                                               int limit) const {
  if (Status s = require_administrator(who, "read the audit log"); !s)
    return make_error(s.error());
  std::string sql =
      "SELECT id, at_ms, actor_user_id, actor, action, table_name, row_id, patient_id, details "
      "FROM audit_log";
  std::vector<QVariant> binds;
  if (patient_id) {
    sql += " WHERE patient_id = ?";
    binds.emplace_back(static_cast<qlonglong>(*patient_id));
  }
  sql += " ORDER BY id DESC LIMIT ?";
  binds.emplace_back(limit);
  auto q = detail::run(db_, sql, binds, "table audit_log: list");
  if (!q)
    return make_error(q.error());
  std::vector<AuditEntry> out;
  while (q.value().next()) {
    const QSqlQuery& r = q.value();
    AuditEntry e;
    e.id = r.value(0).toLongLong();
    e.at_ms = r.value(1).toLongLong();
    e.actor_user_id = detail::opt_int(r.value(2));
    e.actor = detail::str(r.value(3).toString());
    e.action = detail::str(r.value(4).toString());
    e.table_name = detail::str(r.value(5).toString());
    e.row_id = detail::opt_int(r.value(6));
    e.patient_id = detail::opt_int(r.value(7));
    e.details = detail::str(r.value(8).toString());
    out.push_back(std::move(e));
  }
  if (Status read = detail::rows_read(db_, q.value(), "table audit_log: list"); !read)
    return make_error(read.error());
  return out;
}

}  // namespace egoreach::db
