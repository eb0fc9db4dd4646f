// egoreach-cli db init|check|backup --to F|restore --from F [--db PATH] (SPEC section 8).
// Progress of long copies goes to standard error; results to standard output. Only init
// creates a database; check and backup read it read-only; restore replaces it only with a
// backup that passes every check, keeping the replaced database as a safety copy.

#include <cstdio>

#include "cli/argument_list.h"
#include "cli/commands/commands.h"
#include "cli/commands/database_option.h"
#include "egoreach/db/maintenance.h"
#include "egoreach/db/schema.h"

namespace egoreach::cli {

namespace {

db::ProgressCallback progress_on_stderr(const char* what) {
  return [what, last = -1](int done, int total) mutable {
    const int percent = total > 0 ? done * 100 / total : 100;
    if (percent / 10 != last / 10) {
      std::fprintf(stderr, "%s: %d%% (%d of %d pages)\n", what, percent, done, total);
      last = percent;
    }
  };
}

std::string describe(const db::DatabaseCounts& c) {
  return std::to_string(c.patients) + " patients, " + std::to_string(c.sessions) + " sessions, " +
         std::to_string(c.trials) + " trials (schema version " + std::to_string(c.schema_version) +
         ")";
}

}  // namespace

int run_db_command(const std::vector<std::string>& raw) {
  const std::string usage =
      "usage: egoreach-cli db init|check|backup --to FILE|restore --from FILE [--db PATH]";
  if (raw.empty())
    return report_error("db", usage, 2);
  const std::string action = raw.front();
  const std::vector<std::string> rest(raw.begin() + 1, raw.end());
  const std::string command = "db " + action;
  OptionSpec spec{{"db"}, {}};
  if (action == "backup")
    spec.valued.insert("to");
  if (action == "restore")
    spec.valued.insert("from");
  if (action != "init" && action != "check" && action != "backup" && action != "restore") {
    return report_error("db", "unknown action '" + action + "'; " + usage, 2);
  }
  auto args = ArgumentList::parse(command, rest, spec);
  if (!args)
    return report_error(command, args.error(), 2);
  if (!args.value().positional().empty()) {
    return report_error(command, "unexpected argument '" + args.value().positional().front() + "'",
                        2);
  }
  const std::string path = database_path(args.value());

  if (action == "init") {
    auto location = db::DatabaseLocation::from_argument(path);
    if (!location)
      return report_error(command, location.error(), 2);
    auto db = db::Database::open(location.value());
    if (!db)
      return report_error(command, db.error());
    auto version = db.value().schema_version();
    if (!version)
      return report_error(command, version.error());
    std::printf("initialised %s (schema version %d)\n", path.c_str(), version.value());
    return 0;
  }
  if (action == "check") {
    auto report = db::check_database(path);
    if (!report)
      return report_error(command, report.error());
    const db::CheckReport& r = report.value();
    if (!r.ok()) {
      for (const std::string& finding : r.findings())
        std::fprintf(stderr, "egoreach-cli db check: %s: %s\n", path.c_str(), finding.c_str());
      const std::string recorded =
          r.record_written ? "; recorded in " + *r.record_written + ", so writes are refused"
                           : "; the damage record could not be written";
      return report_error(command, path + " is damaged (" + std::to_string(r.findings().size()) +
                                       " findings" + recorded +
                                       "): restore it from a backup (egoreach-cli db restore "
                                       "--from BACKUP --db " +
                                       path + ")");
    }
    const std::string checksums = r.checksums_verified
                                      ? std::to_string(r.rows_verified) + " row checksums ok"
                                      : "no row checksums before schema version 7";
    std::printf("ok %s (schema version %d, integrity_check ok, foreign keys ok, %s)\n",
                path.c_str(), r.schema_version, checksums.c_str());
    if (r.record_removed)
      std::printf("removed the damage record %s\n", r.record_removed->c_str());
    return 0;
  }
  if (action == "backup") {
    const auto to = args.value().value("to");
    if (!to)
      return report_error(command, "missing option --to FILE", 2);
    Status s = db::backup_database(path, *to, progress_on_stderr("backup"));
    if (!s)
      return report_error(command, s.error());
    std::printf("backed up %s to %s\n", path.c_str(), to->c_str());
    return 0;
  }
  const auto from = args.value().value("from");
  if (!from)
    return report_error(command, "missing option --from FILE", 2);
  auto restored = db::restore_database(*from, path, progress_on_stderr("restore"));
  if (!restored)
    return report_error(command, restored.error());
  const db::RestoreReport& r = restored.value();
  std::printf("restored %s from %s: now %s\n", path.c_str(), from->c_str(),
              describe(r.restored).c_str());
  if (r.safety_copy) {
    std::printf("replaced %s, kept as %s\n",
                r.before ? describe(*r.before).c_str() : "a database that could not be counted",
                r.safety_copy->c_str());
  } else {
    std::printf("there was no database at %s before\n", path.c_str());
  }
  return 0;
}

}  // namespace egoreach::cli
