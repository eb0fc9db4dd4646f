#pragma once
// Shared fixtures of the database tests: temporary SQLite files, a fresh PostgreSQL
// database per test when EGOREACH_TEST_PGSQL names a server, and seeded principals.

#include <cstdint>
#include <optional>
#include <string>

#include <QTemporaryDir>

#include "egoreach/db/database.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/principal.h"

namespace egoreach::db::testing {

// The server named by EGOREACH_TEST_PGSQL, if any.
std::optional<std::string> pg_conninfo();

// A database that exists for the lifetime of this object: a file in a temporary folder,
// or a new database on the PostgreSQL test server (dropped afterwards).
class ScratchDatabase {
 public:
  explicit ScratchDatabase(Backend backend);
  ~ScratchDatabase();
  ScratchDatabase(const ScratchDatabase&) = delete;
  ScratchDatabase& operator=(const ScratchDatabase&) = delete;

  bool available() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  const DatabaseLocation& location() const { return location_; }
  std::string folder() const { return dir_.path().toStdString(); }

 private:
  QTemporaryDir dir_;
  DatabaseLocation location_;
  std::string pg_name_;
  std::string error_;
};

// A patient with only a pseudonym.
PatientData patient_named(const std::string& pseudonym);

// Reads a whole file; empty when missing.
std::string read_file(const std::string& path);

// A staff principal as the repositories see it (no account row needed for role checks).
Principal therapist(std::int64_t user_id = 900001);
Principal kiosk(std::int64_t patient_id, std::int64_t user_id = 900002);

}  // namespace egoreach::db::testing

// QSKIP unless the backend is available (PostgreSQL without EGOREACH_TEST_PGSQL).
#define EGOREACH_REQUIRE_BACKEND(scratch) \
  do {                                    \
    if (!(scratch).available())           \
      QSKIP((scratch).error().c_str());   \
  } while (false)
