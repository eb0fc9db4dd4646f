#include "egoreach/db/maintenance.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <thread>

#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>
#include <QSqlDriver>
#include <QSqlQuery>
#include <QSqlRecord>

#include "damage_record.h"
#include "egoreach/core/io/atomic_file.h"
#include "egoreach/db/schema.h"
#include "sql.h"

namespace egoreach::db {

namespace {

sqlite3* raw_handle(const Database& db) {
  const QVariant v = db.connection().driver()->handle();
  if (!v.isValid() || std::strcmp(v.typeName(), "sqlite3*") != 0)
    return nullptr;
  return *static_cast<sqlite3* const*>(v.constData());
}

// Copies every page of `from` into `to`, retrying while another process holds a lock.
// The copy is one snapshot of `from`: a read transaction held across the steps (in WAL
// mode it never blocks writers), so writes by other connections neither mix into the copy
// nor restart it, however often they come.
Status copy_pages(sqlite3* from, sqlite3* to, const std::string& what,
                  const ProgressCallback& progress) {
  if (sqlite3_exec(from, "BEGIN; SELECT count(*) FROM sqlite_master", nullptr, nullptr, nullptr) !=
      SQLITE_OK) {
    return make_error(what + ": " + sqlite3_errmsg(from));
  }
  sqlite3_backup* backup = sqlite3_backup_init(to, "main", from, "main");
  if (backup == nullptr) {
    sqlite3_exec(from, "ROLLBACK", nullptr, nullptr, nullptr);
    return make_error(what + ": " + sqlite3_errmsg(to));
  }
  int rc = SQLITE_OK;
  do {
    rc = sqlite3_backup_step(backup, 256);
    if (progress) {
      const int total = sqlite3_backup_pagecount(backup);
      progress(total - sqlite3_backup_remaining(backup), total);
    }
    if (rc == SQLITE_BUSY || rc == SQLITE_LOCKED) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  } while (rc == SQLITE_OK || rc == SQLITE_BUSY || rc == SQLITE_LOCKED);
  const int finish = sqlite3_backup_finish(backup);
  sqlite3_exec(from, "ROLLBACK", nullptr, nullptr, nullptr);
  if (rc != SQLITE_DONE || finish != SQLITE_OK) {
    return make_error(what + ": " + sqlite3_errstr(rc != SQLITE_DONE ? rc : finish));
  }
  return {};
}

// The rows of a PRAGMA, or, when SQLite cannot even run it on a damaged file, the error as
// the one finding.
std::vector<std::string> pragma_findings(const Database& db, const std::string& pragma) {
  auto q = detail::run(db, pragma, {}, pragma);
  if (!q)
    return {q.error()};
  std::vector<std::string> rows;
  while (q.value().next()) {
    std::string row;
    for (int i = 0; i < q.value().record().count(); ++i) {
      if (i > 0)
        row += ' ';
      row += detail::str(q.value().value(i).toString());
    }
    rows.push_back(row);
  }
  if (Status s = detail::rows_read(db, q.value(), pragma); !s)
    rows.push_back(s.error());
  return rows;
}

// A database file and what SQLite and the session leases keep beside it.
void remove_database_files(const std::string& path) {
  for (const char* suffix : {"", "-wal", "-shm", "-journal", "-sessions.lock"})
    ::unlink((path + suffix).c_str());
}

// Copies `from` into the temporary file of a replacement of `dest` (a new file is 0600);
// commit() puts it in place, destroying it uncommitted removes it.
Result<AtomicReplacement> copy_to_replacement(const Database& from, const std::string& dest,
                                              const ProgressCallback& progress) {
  sqlite3* source = raw_handle(from);
  if (source == nullptr)
    return make_error(from.location().describe() + ": no SQLite handle");
  auto replacement = AtomicReplacement::begin(dest);
  if (!replacement)
    return make_error(replacement.error());
  const std::string tmp = replacement.value().temporary_path();
  sqlite3* to = nullptr;
  Status copied;
  if (sqlite3_open_v2(tmp.c_str(), &to, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
    copied = make_error(to != nullptr ? sqlite3_errmsg(to) : "out of memory");
  } else {
    copied = copy_pages(source, to, "copy to " + dest, progress);
  }
  sqlite3_close(to);
  ::unlink((tmp + "-journal").c_str());
  if (!copied)
    return make_error(copied.error());
  return std::move(replacement).value();
}

Result<DatabaseCounts> count_rows(const Database& db) {
  auto q = detail::run(db,
                       "SELECT (SELECT COUNT(*) FROM patients), (SELECT COUNT(*) FROM sessions), "
                       "(SELECT COUNT(*) FROM trials)",
                       {}, db.location().describe() + ": counting rows");
  if (!q)
    return make_error(q.error());
  if (!q.value().next())
    return make_error(db.location().describe() + ": counting rows: no result");
  DatabaseCounts c;
  c.patients = q.value().value(0).toLongLong();
  c.sessions = q.value().value(1).toLongLong();
  c.trials = q.value().value(2).toLongLong();
  q.value().finish();
  auto version = db.schema_version();
  if (!version)
    return make_error(version.error());
  c.schema_version = version.value();
  return c;
}

// "<dir>/<stem>.before-restore-<UTC>[-n]<extension>", a name not taken yet.
std::string safety_copy_path(const std::string& target) {
  namespace fs = std::filesystem;
  const fs::path p(target);
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &tm);
  for (int n = 1;; ++n) {
    std::string name = p.stem().string() + ".before-restore-" + stamp;
    if (n > 1)
      name += "-" + std::to_string(n);
    const fs::path candidate = p.parent_path() / (name + p.extension().string());
    std::error_code ec;
    if (!fs::exists(candidate, ec) && !fs::exists(candidate.string() + "-wal", ec))
      return candidate.string();
  }
}

OpenOptions reading() {
  OpenOptions o;
  o.read_only = true;
  o.accept_older_schema = true;
  o.record_damage = false;
  return o;
}

}  // namespace

std::vector<std::string> CheckReport::findings() const {
  std::vector<std::string> out = problems;
  for (const DamagedRow& row : damaged_rows)
    out.push_back("damaged row: " + row.describe());
  return out;
}

Result<CheckReport> check_database(const Database& db) {
  CheckReport report;
  auto version = db.schema_version();
  if (!version)
    return make_error(version.error());
  report.schema_version = version.value();
  report.integrity_ok = true;
  if (db.dialect().backend() == Backend::kSqlite) {
    const std::vector<std::string> integrity = pragma_findings(db, "PRAGMA integrity_check(100)");
    if (integrity != std::vector<std::string>{"ok"}) {
      report.integrity_ok = false;
      report.problems = integrity;
    }
    for (const std::string& row : pragma_findings(db, "PRAGMA foreign_key_check")) {
      report.problems.push_back("foreign key violation (table rowid parent fkid): " + row);
      report.integrity_ok = false;
    }
  }
  auto scan = verify_row_checksums(db);
  if (!scan) {
    report.problems.push_back(scan.error());
    return report;
  }
  report.checksums_verified = scan.value().applicable;
  report.rows_verified = scan.value().rows_verified;
  report.damaged_rows = std::move(scan.value().damaged);
  for (std::string& unreadable : scan.value().unreadable)
    report.problems.push_back(std::move(unreadable));
  return report;
}

Result<CheckReport> check_database(const std::string& path) {
  auto db = Database::open(DatabaseLocation::sqlite(path), reading());
  if (!db)
    return make_error(db.error());
  auto report = check_database(db.value());
  if (!report)
    return report;
  if (Status s = db.value().check_unchanged(); !s)
    return make_error(s.error());
  CheckReport& r = report.value();
  if (!r.ok()) {
    std::vector<std::string> findings;
    for (const std::string& f : r.findings())
      findings.push_back("check: " + f);
    if (detail::append_damage_record(path, findings))
      r.record_written = detail::damage_record_path(path);
  } else if (db.value().damage_record()) {
    if (::unlink(detail::damage_record_path(path).c_str()) == 0)
      r.record_removed = detail::damage_record_path(path);
  }
  return report;
}

Status backup_database(const std::string& source_path, const std::string& dest_path,
                       const ProgressCallback& progress) {
  auto source = Database::open(DatabaseLocation::sqlite(source_path), reading());
  if (!source)
    return make_error("backup: " + source.error());
  auto copy_file = copy_to_replacement(source.value(), dest_path, progress);
  if (!copy_file)
    return make_error("backup to " + dest_path + ": " + copy_file.error());
  auto fail = [&](const std::string& message) {
    return make_error("backup to " + dest_path + ": " + message);
  };
  // Verify the copy before it may replace anything.
  {
    auto copy =
        Database::open(DatabaseLocation::sqlite(copy_file.value().temporary_path()), reading());
    if (!copy)
      return fail("the copy cannot be read back: " + copy.error());
    auto report = check_database(copy.value());
    if (!report)
      return fail("the copy cannot be checked: " + report.error());
    if (!report.value().ok()) {
      const auto findings = report.value().findings();
      return fail("the copy fails its check (" + std::to_string(findings.size()) +
                  " findings, first: " + findings.front() + "); " + source_path +
                  " may be damaged: check it");
    }
  }
  if (Status s = source.value().check_unchanged(); !s)
    return fail(s.error());
  if (Status s = copy_file.value().commit(); !s)
    return fail(s.error());
  return {};
}

Result<RestoreReport> restore_database(const std::string& backup_path,
                                       const std::string& target_path,
                                       const ProgressCallback& progress) {
  const std::string unchanged = "; nothing was changed";
  struct stat backup_st {
  }, target_st{};
  const bool target_exists = ::stat(target_path.c_str(), &target_st) == 0;
  if (target_exists && ::stat(backup_path.c_str(), &backup_st) == 0 &&
      backup_st.st_dev == target_st.st_dev && backup_st.st_ino == target_st.st_ino) {
    return make_error("refusing the backup " + backup_path + ": it is the database itself" +
                      unchanged);
  }

  // The backup: an EgoReach database of a known version that passes every check.
  auto source = Database::open(DatabaseLocation::sqlite(backup_path), reading());
  if (!source)
    return make_error("refusing the backup: " + source.error() + unchanged);
  auto source_report = check_database(source.value());
  if (!source_report)
    return make_error("refusing the backup: " + source_report.error() + unchanged);
  const std::vector<int> known = schema_versions();
  if (std::find(known.begin(), known.end(), source_report.value().schema_version) == known.end()) {
    return make_error("refusing the backup " + backup_path + ": unknown schema version " +
                      std::to_string(source_report.value().schema_version) + unchanged);
  }
  if (!source_report.value().ok()) {
    const auto findings = source_report.value().findings();
    return make_error("refusing the backup " + backup_path + ": it fails its check (" +
                      std::to_string(findings.size()) + " findings, first: " + findings.front() +
                      ")" + unchanged);
  }

  // The target: nothing yet, or an EgoReach database (damaged or not) nobody else uses.
  RestoreReport report;
  std::optional<Database> current;
  if (target_exists) {
    auto opened = Database::open(DatabaseLocation::sqlite(target_path), reading());
    if (!opened) {
      return make_error("refusing to replace " + target_path + ": " + opened.error() + unchanged +
                        " (move it away to restore into its place)");
    }
    if (opened.value().read_mode() == ReadMode::kShared) {
      return make_error("refusing to replace " + target_path +
                        ": it is in use by another process (a dashboard or a game): close it, then "
                        "restore" +
                        unchanged);
    }
    if (auto counts = count_rows(opened.value()))
      report.before = counts.value();
    current.emplace(std::move(opened).value());
  }

  // The new content, complete, migrated and checked in a temporary file beside the target.
  auto prepared = copy_to_replacement(source.value(), target_path, {});
  if (!prepared)
    return make_error("restore into " + target_path + ": " + prepared.error() + unchanged);
  const std::string fresh = prepared.value().temporary_path();
  auto fail = [&](const std::string& message) {
    remove_database_files(fresh);
    return make_error("restore into " + target_path + ": " + message + unchanged);
  };
  {
    OpenOptions migrating;
    migrating.record_damage = false;
    auto db = Database::open(DatabaseLocation::sqlite(fresh), migrating);
    if (!db)
      return fail(db.error());
    auto checked = check_database(db.value());
    if (!checked)
      return fail(checked.error());
    if (!checked.value().ok())
      return fail("the migrated copy fails its check: " + checked.value().findings().front());
    auto counts = count_rows(db.value());
    if (!counts)
      return fail(counts.error());
    report.restored = counts.value();
  }
  ::unlink((fresh + "-sessions.lock").c_str());
  if (Status s = source.value().check_unchanged(); !s)
    return fail(s.error());

  if (!current) {
    if (Status s = prepared.value().commit(); !s)
      return fail(s.error());
    return report;
  }

  // Keep what is there now, then replace it in one transaction of the target.
  const std::string safety = safety_copy_path(target_path);
  auto kept = copy_to_replacement(*current, safety, {});
  if (!kept)
    return fail("cannot keep a safety copy: " + kept.error());
  if (Status s = kept.value().commit(); !s)
    return fail("cannot keep a safety copy: " + s.error());
  auto drop_safety = [&](const std::string& message) {
    remove_database_files(safety);
    return fail(message);
  };
  if (Status s = current->check_unchanged(); !s)
    return drop_safety(s.error());
  current.reset();
  sqlite3* to = nullptr;
  sqlite3* from = nullptr;
  Status swapped;
  if (sqlite3_open_v2(target_path.c_str(), &to, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
    swapped = make_error(to != nullptr ? sqlite3_errmsg(to) : "out of memory");
  } else if (sqlite3_open_v2(fresh.c_str(), &from, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    swapped = make_error(from != nullptr ? sqlite3_errmsg(from) : "out of memory");
  } else {
    sqlite3_busy_timeout(to, 10000);
    // The backup API writes the target's pages in one transaction: other connections see
    // the old content or the new, never a mix; a failure rolls back.
    swapped = copy_pages(from, to, "replacing " + target_path, progress);
  }
  sqlite3_close(from);
  sqlite3_close(to);
  if (!swapped)
    return drop_safety(swapped.error());
  remove_database_files(fresh);
  report.safety_copy = safety;
  // The damage record describes what was replaced: it goes with the safety copy.
  const std::string record = detail::damage_record_path(target_path);
  if (::access(record.c_str(), F_OK) == 0)
    ::rename(record.c_str(), detail::damage_record_path(safety).c_str());
  return report;
}

}  // namespace egoreach::db
