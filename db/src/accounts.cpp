#include "egoreach/db/accounts.h"

#include "egoreach/db/audit_log.h"
#include "sql.h"
#include "stored_checksums.h"

namespace egoreach::db {

namespace {

Status validate_account(const NewAccount& a) {
  if (a.username.empty() || a.username.size() > 64) {
    return make_error("account: username must have 1 to 64 characters");
  }
  for (const char c : a.username) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok)
      return make_error("account '" + a.username +
                        "': username may use only letters, digits, . _ -");
  }
  if (a.password.size() < kMinPasswordLength) {
    return make_error("account '" + a.username + "': password must have at least " +
                      std::to_string(kMinPasswordLength) + " characters");
  }
  if ((a.role == Role::kPatientKiosk) != a.patient_id.has_value()) {
    return make_error("account '" + a.username +
                      "': a patient kiosk account needs a patient, and only a kiosk has one");
  }
  return {};
}

// A role the schema's CHECK never lets in can only come from a damaged file.
Result<Account> read_account(const Database& db, const QSqlQuery& r) {
  Account a;
  a.id = r.value(0).toLongLong();
  a.username = detail::str(r.value(1).toString());
  a.display_name = detail::str(r.value(2).toString());
  auto role = parse_role(detail::str(r.value(3).toString()));
  if (!role)
    return detail::damaged_row(db, {"users", a.id, std::nullopt, std::nullopt, role.error()});
  a.role = role.value();
  a.patient_id = detail::opt_int(r.value(4));
  a.failed_logins = r.value(5).toInt();
  a.locked_until_ms = r.value(6).toLongLong();
  a.active = r.value(7).toLongLong() != 0;
  return a;
}

constexpr const char* kAccountColumns =
    "id, username, display_name, role, patient_id, failed_logins, locked_until_ms, active";

}  // namespace

Result<std::int64_t> AccountRepository::create(const Principal& who, const NewAccount& account) {
  if (Status s = require_administrator(who, "create an account"); !s)
    return make_error(s.error());
  if (Status s = validate_account(account); !s)
    return make_error(s.error());
  auto hash = hash_password(account.password, cost_);
  if (!hash)
    return make_error(hash.error());
  auto tx = detail::WriteTransaction::begin(db_, "table users: create");
  if (!tx)
    return make_error(tx.error());
  auto exists = detail::run(db_, "SELECT 1 FROM users WHERE username = ?",
                            {detail::qs(account.username)}, "table users: create");
  if (!exists)
    return make_error(exists.error());
  if (exists.value().next()) {
    return make_error("table users: username '" + account.username + "' is already taken");
  }
  exists.value().finish();
  auto id = detail::insert_returning_id(
      db_,
      "INSERT INTO users (username, display_name, role, password_hash, patient_id, created_at_ms) "
      "VALUES (?, ?, ?, ?, ?, ?)",
      {detail::qs(account.username), detail::qs(account.display_name),
       detail::qs(role_name(account.role)), detail::qs(hash.value()),
       detail::opt(account.patient_id), QVariant(static_cast<qlonglong>(detail::now_ms()))},
      "table users: create");
  if (!id)
    return make_error(id.error());
  AuditLog audit(db_);
  if (Status s = audit.append(
          who, "insert", "users", id.value(), account.patient_id,
          "account '" + account.username + "' role " + std::string(role_name(account.role)));
      !s) {
    return make_error(s.error());
  }
  if (Status s = tx.value().commit(); !s)
    return make_error(s.error());
  return id.value();
}

Result<std::vector<Account>> AccountRepository::list(const Principal& who) const {
  if (Status s = require_administrator(who, "list accounts"); !s)
    return make_error(s.error());
  auto q =
      detail::run(db_, std::string("SELECT ") + kAccountColumns + " FROM users ORDER BY username",
                  {}, "table users: list");
  if (!q)
    return make_error(q.error());
  std::vector<Account> out;
  while (q.value().next()) {
    auto account = read_account(db_, q.value());
    if (!account)
      return make_error(account.error());
    out.push_back(std::move(account).value());
  }
  if (Status read = detail::rows_read(db_, q.value(), "table users: list"); !read)
    return make_error(read.error());
  return out;
}

Status AccountRepository::unlock(const Principal& who, const std::string& username) {
  if (Status s = require_administrator(who, "unlock an account"); !s)
    return s;
  auto tx = detail::WriteTransaction::begin(db_, "table users: unlock");
  if (!tx)
    return make_error(tx.error());
  auto q = detail::run(db_,
                       "UPDATE users SET failed_logins = 0, locked_until_ms = 0 WHERE username = ? "
                       "RETURNING id",
                       {detail::qs(username)}, "table users: unlock");
  if (!q)
    return make_error(q.error());
  if (!q.value().next())
    return make_error("table users: no account '" + username + "'");
  const std::int64_t id = q.value().value(0).toLongLong();
  q.value().finish();
  AuditLog audit(db_);
  if (Status s =
          audit.append(who, "unlock", "users", id, std::nullopt, "account '" + username + "'");
      !s) {
    return s;
  }
  return tx.value().commit();
}

Status AccountRepository::change_password(const Principal& who, std::int64_t user_id,
                                          const std::string& new_password) {
  if (who.role != Role::kAdministrator && who.user_id != user_id) {
    return make_error("permission denied: " + who.describe() +
                      " may not change another account's password");
  }
  if (new_password.size() < kMinPasswordLength) {
    return make_error("password must have at least " + std::to_string(kMinPasswordLength) +
                      " characters");
  }
  auto hash = hash_password(new_password, cost_);
  if (!hash)
    return make_error(hash.error());
  auto tx = detail::WriteTransaction::begin(db_, "table users: change password");
  if (!tx)
    return make_error(tx.error());
  auto q = detail::run(db_, "UPDATE users SET password_hash = ? WHERE id = ? RETURNING id",
                       {detail::qs(hash.value()), QVariant(static_cast<qlonglong>(user_id))},
                       "table users: change password");
  if (!q)
    return make_error(q.error());
  if (!q.value().next())
    return make_error("table users: no account with id " + std::to_string(user_id));
  q.value().finish();
  AuditLog audit(db_);
  if (Status s = audit.append(who, "change_password", "users", user_id, std::nullopt, ""); !s) {
    return s;
  }
  return tx.value().commit();
}

Result<Principal> AccountRepository::authenticate(const std::string& username,
                                                  const std::string& password,
                                                  std::optional<std::int64_t> now_ms) {
  const std::int64_t now = now_ms ? *now_ms : detail::now_ms();
  const std::string where = "login '" + username + "'";
  // The hash check is slow on purpose; do it outside the write transaction.
  auto q = detail::run(
      db_,
      std::string("SELECT ") + kAccountColumns + ", password_hash FROM users WHERE username = ?",
      {detail::qs(username)}, where);
  if (!q)
    return make_error(q.error());
  if (!q.value().next()) {
    // The same message as a wrong password, so usernames cannot be probed.
    return make_error(where + ": wrong username or password");
  }
  auto read = read_account(db_, q.value());
  if (!read)
    return make_error(read.error());
  const Account account = std::move(read).value();
  const std::string stored = detail::str(q.value().value(8).toString());
  q.value().finish();
  if (!account.active)
    return make_error(where + ": the account is disabled");
  if (account.locked_until_ms > now) {
    return make_error(where + ": the account is locked after " + std::to_string(kMaxFailedLogins) +
                      " failed logins; try again in " +
                      std::to_string((account.locked_until_ms - now + 59999) / 60000) +
                      " min or ask an administrator");
  }
  const bool good = verify_password(stored, password);
  auto tx = detail::WriteTransaction::begin(db_, where);
  if (!tx)
    return make_error(tx.error());
  Principal principal;
  principal.user_id = account.id;
  principal.username = account.username;
  principal.role = account.role;
  principal.patient_id = account.patient_id;
  if (good) {
    auto u =
        detail::run(db_, "UPDATE users SET failed_logins = 0, locked_until_ms = 0 WHERE id = ?",
                    {QVariant(static_cast<qlonglong>(account.id))}, where);
    if (!u)
      return make_error(u.error());
    if (Status s = tx.value().commit(); !s)
      return make_error(s.error());
    return principal;
  }
  const int failures = account.failed_logins + 1;
  const std::int64_t locked_until = failures >= kMaxFailedLogins ? now + kLockoutMs : 0;
  auto u = detail::run(db_, "UPDATE users SET failed_logins = ?, locked_until_ms = ? WHERE id = ?",
                       {QVariant(failures >= kMaxFailedLogins ? 0 : failures),
                        QVariant(static_cast<qlonglong>(locked_until)),
                        QVariant(static_cast<qlonglong>(account.id))},
                       where);
  if (!u)
    return make_error(u.error());
  AuditLog audit(db_);
  if (Status s =
          audit.append(principal, failures >= kMaxFailedLogins ? "locked" : "login_failed", "users",
                       account.id, std::nullopt, "failed login " + std::to_string(failures));
      !s) {
    return make_error(s.error());
  }
  if (Status s = tx.value().commit(); !s)
    return make_error(s.error());
  if (failures >= kMaxFailedLogins) {
    return make_error(where + ": wrong username or password; the account is now locked for " +
                      std::to_string(kLockoutMs / 60000) + " min");
  }
  return make_error(where + ": wrong username or password");
}

}  // namespace egoreach::db
