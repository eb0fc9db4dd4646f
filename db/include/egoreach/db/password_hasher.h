#pragma once
// Argon2id password hashes through libsodium (crypto_pwhash_argon2id_str): the stored
// string carries its own salt and cost, so verification needs nothing else.

#include <cstddef>
#include <string>
#include <string_view>

#include "egoreach/core/result.h"

namespace egoreach::db {

struct PasswordCost {
  unsigned long long ops_limit;
  std::size_t mem_limit_bytes;
  static PasswordCost interactive();  // libsodium's INTERACTIVE limits (production)
  static PasswordCost minimal();      // the lowest Argon2id allows: tests only
};

Result<std::string> hash_password(std::string_view password, PasswordCost cost);
bool verify_password(const std::string& stored_hash, std::string_view password);

}  // namespace egoreach::db
