#include "egoreach/db/row_checksums.h"

#include <utility>

#include <QCryptographicHash>
#include <QSqlError>

#include "sql.h"
#include "stored_checksums.h"

namespace egoreach::db {

namespace {

constexpr int kBatchRows = 64;

std::string hex_sha256(const char* data, qsizetype size) {
  return QCryptographicHash::hash(QByteArrayView(data, size), QCryptographicHash::Sha256)
      .toHex()
      .toStdString();
}

// The tables with a checksummed column, for the migration and the full check.
struct ChecksummedColumn {
  const char* table;
  const char* value;
  const char* checksum;
  const char* label;  // for messages: "data", "details"
  // Rows with their trial and session: id, trial, session, value, checksum.
  const char* scan_sql;
};

const ChecksummedColumn kColumns[] = {
    {"motion_recordings", "data", "data_sha256", "data",
     "SELECT m.id, m.trial_id, t.session_id, m.data, m.data_sha256 FROM motion_recordings m "
     "LEFT JOIN trials t ON t.id = m.trial_id WHERE m.id > ? ORDER BY m.id"},
    {"trials", "details", "details_sha256", "details",
     "SELECT id, id, session_id, details, details_sha256 FROM trials WHERE id > ? ORDER BY id"},
};

QByteArray stored_bytes(const QVariant& v) {
  // Text as its UTF-8 bytes (how both backends store it), a BLOB as it is.
  return v.typeId() == QMetaType::QString ? v.toString().toUtf8() : v.toByteArray();
}

}  // namespace

std::string checksum_of(std::string_view stored) {
  return hex_sha256(stored.data(), static_cast<qsizetype>(stored.size()));
}

std::string DamagedRow::describe() const {
  std::string out = "table " + table + " id " + std::to_string(id);
  if (trial_id || session_id) {
    out += " (";
    if (trial_id)
      out += "trial " + std::to_string(*trial_id);
    if (trial_id && session_id)
      out += ", ";
    if (session_id)
      out += "session " + std::to_string(*session_id);
    out += ")";
  }
  return out + ": " + problem;
}

Result<ChecksumScan> verify_row_checksums(const Database& db) {
  ChecksumScan scan;
  auto applicable = detail::has_row_checksums(db);
  if (!applicable)
    return make_error(applicable.error());
  scan.applicable = applicable.value();
  if (!scan.applicable)
    return scan;
  for (const ChecksummedColumn& c : kColumns) {
    const std::string where = std::string("table ") + c.table + ": checksum check";
    auto q = detail::run(db, c.scan_sql, {QVariant(static_cast<qlonglong>(0))}, where);
    if (!q) {
      scan.unreadable.push_back(q.error());
      continue;
    }
    std::int64_t last = 0;
    while (q.value().next()) {
      const QSqlQuery& r = q.value();
      last = r.value(0).toLongLong();
      const QVariant value = r.value(3);
      ++scan.rows_verified;
      auto problem =
          detail::checksum_problem(stored_bytes(value), value.isNull(), r.value(4), c.label);
      if (!problem)
        continue;
      DamagedRow row;
      row.table = c.table;
      row.id = last;
      if (std::string(c.table) == "motion_recordings") {
        row.trial_id = detail::opt_int(r.value(1));
      }
      row.session_id = detail::opt_int(r.value(2));
      row.problem = std::move(*problem);
      scan.damaged.push_back(std::move(row));
    }
    if (q.value().lastError().isValid()) {
      scan.unreadable.push_back(std::string("table ") + c.table + ": the rows after id " +
                                std::to_string(last) +
                                " cannot be read: " + detail::str(q.value().lastError().text()));
    }
  }
  return scan;
}

namespace detail {

Result<bool> has_row_checksums(const Database& db) {
  auto version = db.schema_version();
  if (!version)
    return make_error(version.error());
  return version.value() >= kRowChecksumVersion;
}

QVariant checksum_value(const QByteArray& stored) {
  return QVariant(qs(hex_sha256(stored.constData(), stored.size())));
}

QVariant checksum_value(const std::optional<std::string>& text) {
  if (!text)
    return null_text();
  return checksum_value(qs(*text).toUtf8());
}

std::optional<std::string> checksum_problem(const QByteArray& stored, bool is_null,
                                            const QVariant& checksum, std::string_view what) {
  const std::string name(what);
  if (is_null) {
    if (checksum.isNull())
      return std::nullopt;
    return "no " + name + " but a checksum of " + name;
  }
  if (checksum.isNull())
    return "no checksum of " + name;
  if (str(checksum.toString()) != hex_sha256(stored.constData(), stored.size()))
    return "the checksum of " + name + " does not match";
  return std::nullopt;
}

Error damaged_row(const Database& db, const DamagedRow& row) {
  const std::string message = db.location().describe() + ": damaged row: " + row.describe();
  db.note_damage(message);
  return make_error(message);
}

Status fill_row_checksums(const Database& db, std::string_view where) {
  for (const ChecksummedColumn& c : kColumns) {
    // NULL values keep their NULL checksum.
    const std::string read = std::string("SELECT id, ") + c.value + " FROM " + c.table +
                             " WHERE id > ? AND " + c.value + " IS NOT NULL ORDER BY id LIMIT " +
                             std::to_string(kBatchRows);
    const std::string write =
        std::string("UPDATE ") + c.table + " SET " + c.checksum + " = ? WHERE id = ?";
    std::int64_t last = 0;
    for (;;) {
      std::vector<std::pair<std::int64_t, QVariant>> batch;
      {
        auto q = run(db, read, {QVariant(static_cast<qlonglong>(last))}, where);
        if (!q)
          return make_error(q.error());
        while (q.value().next()) {
          const QVariant value = q.value().value(1);
          batch.emplace_back(q.value().value(0).toLongLong(), checksum_value(stored_bytes(value)));
        }
        if (Status s = rows_read(db, q.value(), where); !s)
          return s;
      }
      if (batch.empty())
        break;
      for (const auto& [id, checksum] : batch) {
        if (auto u = run(db, write, {checksum, QVariant(static_cast<qlonglong>(id))}, where); !u)
          return make_error(u.error());
      }
      last = batch.back().first;
    }
  }
  return {};
}

}  // namespace detail

}  // namespace egoreach::db
