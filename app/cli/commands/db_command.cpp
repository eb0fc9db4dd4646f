// egoreach-cli db init|check|backup --to F|restore --from F [--db PATH] (SPEC section 8).
// Progress of long copies goes to standard error; results to standard output.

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
    auto db = db::Database::open(db::DatabaseLocation::sqlite(path));
    if (!db)
      return report_error(command, db.error());
    std::printf("initialised %s (schema version %d)\n", path.c_str(),
                db.value().schema_version().value());
    return 0;
  }
  if (action == "check") {
    auto report = db::check_database(path);
    if (!report)
      return report_error(command, report.error());
    if (!report.value().integrity_ok) {
      for (const std::string& problem : report.value().problems) {
        std::fprintf(stderr, "egoreach-cli db check: %s: %s\n", path.c_str(), problem.c_str());
      }
      return report_error(command, path + " is damaged: restore it from a backup");
    }
    std::printf("ok %s (schema version %d, integrity_check ok, foreign keys ok)\n", path.c_str(),
                report.value().schema_version);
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
  Status s = db::restore_database(*from, path, progress_on_stderr("restore"));
  if (!s)
    return report_error(command, s.error());
  std::printf("restored %s from %s\n", path.c_str(), from->c_str());
  return 0;
}

}  // namespace egoreach::cli
