#include "egoreach/db/password_hasher.h"

#include <sodium.h>

namespace egoreach::db {

namespace {
bool sodium_ready() {
  static const bool ready = sodium_init() >= 0;
  return ready;
}
}  // namespace

PasswordCost PasswordCost::interactive() {
  return {crypto_pwhash_argon2id_OPSLIMIT_INTERACTIVE, crypto_pwhash_argon2id_MEMLIMIT_INTERACTIVE};
}

PasswordCost PasswordCost::minimal() {
  return {crypto_pwhash_argon2id_OPSLIMIT_MIN, crypto_pwhash_argon2id_MEMLIMIT_MIN};
}

Result<std::string> hash_password(std::string_view password, PasswordCost cost) {
  if (!sodium_ready())
    return make_error("libsodium could not be initialised");
  char out[crypto_pwhash_argon2id_STRBYTES];
  if (crypto_pwhash_argon2id_str(out, password.data(), password.size(), cost.ops_limit,
                                 cost.mem_limit_bytes) != 0) {
    return make_error("password hashing failed (out of memory for Argon2id?)");
  }
  return std::string(out);
}

bool verify_password(const std::string& stored_hash, std::string_view password) {
  if (!sodium_ready())
    return false;
  return crypto_pwhash_argon2id_str_verify(stored_hash.c_str(), password.data(), password.size()) ==
         0;
}

}  // namespace egoreach::db
