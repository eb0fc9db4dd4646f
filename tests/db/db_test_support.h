#pragma once
// Shared fixtures of the database tests: temporary SQLite files, a fresh PostgreSQL
// database per test when EGOREACH_TEST_PGSQL names a server, and seeded principals.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <QSqlDatabase>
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
// A patient row as every schema version stores it (pseudonym and times only), for a
// database opened at an older version than the repositories write.
std::int64_t insert_old_patient(const Database& db, const std::string& pseudonym);

// Reads a whole file; empty when missing.
std::string read_file(const std::string& path);

// SHA-256 of a file's bytes (hexadecimal), or "absent": to show files unchanged.
std::string file_digest(const std::string& path);
// The digests of the database file and its -wal and -shm.
std::map<std::string, std::string> database_digests(const std::string& path);
// The names in a folder, sorted.
std::vector<std::string> folder_listing(const std::string& dir);

// A small clinic written through the repositories: `patients` patients with one completed
// session of `trials` trials each, every trial with details (a few kilobytes of JSON, so
// they spill into overflow pages) and a motion recording (20 joints, 90 frames). Gives the
// trial ids.
std::vector<std::int64_t> seed_clinic(const Database& db, int patients, int trials);

// A read-only open that keeps no damage record and reads any schema version (the tests'
// own reads).
OpenOptions read_only_options();

// Runs `use` with a plain read-only QSQLITE connection to `path` that takes no lock and
// reads no log (immutable=1): plain SQL, independent of the code under test. False when
// the file cannot be opened.
bool with_plain_reader(const std::string& path, const std::function<void(QSqlDatabase&)>& use);

// A page holding the bytes of recordings or trial details: an overflow page of
// motion_recordings or trials (SQLite's dbstat), its payload after the 4-byte link.
struct ContentPage {
  std::int64_t number = 0;  // 1-based
  int payload = 0;          // bytes of payload on the page
  int page_size = 0;
  std::string table;
};
std::vector<ContentPage> content_pages(const std::string& path);
// Changes 1 to `max_bytes` consecutive bytes of the page's payload, each to another value.
void damage_content(const std::string& path, const ContentPage& page, std::mt19937& rng,
                    int max_bytes);

// Copies the SQLite database at `source` to `dest` as a process killed mid-session leaves
// it: one patient per pseudonym, each committed in its own transaction to the write-ahead
// log only, the -wal and -shm files beside the copy, no process using them. Empty on
// success, else what failed.
std::string copy_with_pending_log(const std::string& source, const std::string& dest,
                                  const std::vector<std::string>& pseudonyms);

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
