#pragma once
// Accounts: administrators, therapists and patient kiosks. Passwords are stored only as
// Argon2id hashes; after kMaxFailedLogins wrong passwords in a row an account is locked
// for kLockoutMs (an administrator can unlock it sooner).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/password_hasher.h"
#include "egoreach/db/principal.h"

namespace egoreach::db {

inline constexpr int kMaxFailedLogins = 5;
inline constexpr std::int64_t kLockoutMs = 15 * 60 * 1000;
inline constexpr std::size_t kMinPasswordLength = 8;

struct NewAccount {
  std::string username;
  std::string display_name;
  Role role = Role::kTherapist;
  std::string password;                    // at least kMinPasswordLength characters
  std::optional<std::int64_t> patient_id;  // required for, and only for, a kiosk
};

struct Account {
  std::int64_t id = 0;
  std::string username;
  std::string display_name;
  Role role = Role::kTherapist;
  std::optional<std::int64_t> patient_id;
  int failed_logins = 0;
  std::int64_t locked_until_ms = 0;
  bool active = true;
};

class AccountRepository {
 public:
  explicit AccountRepository(const Database& db, PasswordCost cost = PasswordCost::interactive())
      : db_(db), cost_(cost) {}

  // Administrators only.
  Result<std::int64_t> create(const Principal& who, const NewAccount& account);
  Result<std::vector<Account>> list(const Principal& who) const;
  Status unlock(const Principal& who, const std::string& username);
  // Administrators, or the account itself.
  Status change_password(const Principal& who, std::int64_t user_id,
                         const std::string& new_password);

  // The principal of a correct password; a clear error otherwise ("locked until ...").
  // `now_ms` is the current time (ms since the epoch): injectable for tests of lockout.
  Result<Principal> authenticate(const std::string& username, const std::string& password,
                                 std::optional<std::int64_t> now_ms = std::nullopt);

 private:
  const Database& db_;
  PasswordCost cost_;
};

}  // namespace egoreach::db
