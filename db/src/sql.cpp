#include "sql.h"

#include <chrono>

#include <QSqlError>

namespace egoreach::db::detail {

std::int64_t now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

QVariant null_int() {
  return QVariant(QMetaType::fromType<qlonglong>());
}
QVariant null_real() {
  return QVariant(QMetaType::fromType<double>());
}
QVariant null_text() {
  return QVariant(QMetaType::fromType<QString>());
}

QVariant opt(const std::optional<double>& v) {
  return v ? QVariant(*v) : null_real();
}
QVariant opt(const std::optional<std::int64_t>& v) {
  return v ? QVariant(static_cast<qlonglong>(*v)) : null_int();
}
QVariant opt(const std::optional<std::string>& v) {
  return v ? QVariant(qs(*v)) : null_text();
}

std::optional<double> opt_real(const QVariant& v) {
  if (v.isNull())
    return std::nullopt;
  return v.toDouble();
}
std::optional<std::int64_t> opt_int(const QVariant& v) {
  if (v.isNull())
    return std::nullopt;
  return static_cast<std::int64_t>(v.toLongLong());
}
std::optional<std::string> opt_text(const QVariant& v) {
  if (v.isNull())
    return std::nullopt;
  return str(v.toString());
}

QVariant censoring(calibration::Censoring c) {
  return c == calibration::Censoring::none ? null_text() : QVariant(qs(calibration::to_string(c)));
}
calibration::Censoring read_censoring(const QVariant& v) {
  const QString text = v.isNull() ? QString() : v.toString();
  return text == "below"   ? calibration::Censoring::below
         : text == "above" ? calibration::Censoring::above
                           : calibration::Censoring::none;
}

namespace {

// SQLITE_CORRUPT and SQLITE_NOTADB: the file is damaged, whatever the statement was.
bool reports_damage(const Database& db, const QSqlError& e) {
  if (db.dialect().backend() != Backend::kSqlite)
    return false;
  const QString code = e.nativeErrorCode();
  return code == QStringLiteral("11") || code == QStringLiteral("26");
}

std::string describe_error(const QSqlError& e) {
  std::string text = str(e.databaseText());
  if (text.empty())
    text = str(e.text());
  if (!e.driverText().isEmpty() && text.find(str(e.driverText())) == std::string::npos) {
    text += " (" + str(e.driverText()) + ")";
  }
  return text;
}

std::string failure(const Database& db, std::string_view where, const QSqlError& e) {
  std::string message = std::string(where) + ": " + describe_error(e);
  if (reports_damage(db, e))
    db.note_damage(db.location().describe() + ": " + message);
  return message;
}

}  // namespace

Result<QSqlQuery> run(const Database& db, std::string_view sql, const std::vector<QVariant>& binds,
                      std::string_view where) {
  QSqlQuery query(db.connection());
  query.setForwardOnly(true);
  if (!query.prepare(qs(sql)))
    return make_error(failure(db, where, query.lastError()));
  for (const QVariant& value : binds)
    query.addBindValue(value);
  if (!query.exec())
    return make_error(failure(db, where, query.lastError()));
  return query;
}

Status rows_read(const Database& db, const QSqlQuery& query, std::string_view where) {
  if (query.lastError().isValid())
    return make_error(failure(db, where, query.lastError()));
  return {};
}

Status run_plain(const Database& db, const std::string& sql, std::string_view where) {
  QSqlQuery query(db.connection());
  if (!query.exec(qs(sql)))
    return make_error(failure(db, where, query.lastError()));
  return {};
}

Result<std::int64_t> insert_returning_id(const Database& db, std::string_view sql,
                                         const std::vector<QVariant>& binds,
                                         std::string_view where) {
  auto query = run(db, std::string(sql) + " RETURNING id", binds, where);
  if (!query)
    return make_error(query.error());
  if (!query.value().next())
    return make_error(std::string(where) + ": no id returned");
  const auto id = static_cast<std::int64_t>(query.value().value(0).toLongLong());
  // Every change happened on the first step; finishing frees the statement so the
  // transaction can commit.
  query.value().finish();
  return id;
}

Result<WriteTransaction> WriteTransaction::begin(const Database& db, std::string_view where) {
  if (db.read_only()) {
    return make_error(std::string(where) + ": the database " + db.location().describe() +
                      " was opened read-only");
  }
  if (db.damaged()) {
    return make_error(std::string(where) + ": refusing to write to " + db.location().describe() +
                      ", found damaged: " + db.damage());
  }
  if (Status s = run_plain(db, db.dialect().begin_write(), where); !s)
    return make_error(s.error());
  return WriteTransaction(&db, std::string(where));
}

WriteTransaction::WriteTransaction(WriteTransaction&& other) noexcept
    : db_(other.db_), where_(std::move(other.where_)) {
  other.db_ = nullptr;
}

WriteTransaction::~WriteTransaction() {
  if (db_ != nullptr) {
    QSqlQuery query(db_->connection());
    query.exec(QStringLiteral("ROLLBACK"));
  }
}

Status WriteTransaction::commit() {
  if (db_ == nullptr)
    return make_error(where_ + ": transaction already finished");
  Status s = run_plain(*db_, "COMMIT", where_ + ": commit");
  if (s)
    db_ = nullptr;
  return s;
}

}  // namespace egoreach::db::detail
