#pragma once
// Internal helpers shared by the repositories: running one statement with bound values,
// a write transaction that rolls back unless committed, and conversions.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <QSqlQuery>
#include <QString>
#include <QVariant>

#include "egoreach/core/calibration/jnd_estimate.h"
#include "egoreach/core/result.h"
#include "egoreach/db/database.h"

namespace egoreach::db::detail {

inline QString qs(std::string_view s) {
  return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}
inline std::string str(const QString& s) {
  return s.toStdString();
}

std::int64_t now_ms();

// Typed NULLs (PostgreSQL wants the type of a NULL parameter).
QVariant null_int();
QVariant null_real();
QVariant null_text();
QVariant opt(const std::optional<double>& v);
QVariant opt(const std::optional<std::int64_t>& v);
QVariant opt(const std::optional<std::string>& v);
std::optional<double> opt_real(const QVariant& v);
std::optional<std::int64_t> opt_int(const QVariant& v);
std::optional<std::string> opt_text(const QVariant& v);
// A JND's censoring as the columns store it: NULL, 'below' or 'above'.
QVariant censoring(calibration::Censoring c);
calibration::Censoring read_censoring(const QVariant& v);

// Prepares and runs one statement; `where` names the table or operation in the error
// ("table patients: insert: <driver message>").
Result<QSqlQuery> run(const Database& db, std::string_view sql, const std::vector<QVariant>& binds,
                      std::string_view where);
// Runs a statement without parameters, unprepared (DDL, PRAGMAs, trigger bodies).
Status run_plain(const Database& db, const std::string& sql, std::string_view where);
// After a loop over `query.next()`: an error when the loop ended because a row could not
// be read (a damaged file) rather than at the last row, so no row is skipped silently.
Status rows_read(const Database& db, const QSqlQuery& query, std::string_view where);
// Runs an INSERT ... RETURNING id and gives the id.
Result<std::int64_t> insert_returning_id(const Database& db, std::string_view sql,
                                         const std::vector<QVariant>& binds,
                                         std::string_view where);

// A write transaction (BEGIN IMMEDIATE on SQLite); rolls back on destruction unless
// commit() succeeded. Refused on a read-only connection and on one that found damage.
class WriteTransaction {
 public:
  static Result<WriteTransaction> begin(const Database& db, std::string_view where);
  WriteTransaction(WriteTransaction&& other) noexcept;
  WriteTransaction& operator=(WriteTransaction&&) = delete;
  WriteTransaction(const WriteTransaction&) = delete;
  ~WriteTransaction();
  Status commit();

 private:
  WriteTransaction(const Database* db, std::string where) : db_(db), where_(std::move(where)) {}
  const Database* db_;
  std::string where_;
};

}  // namespace egoreach::db::detail
