// egoreach-cli demo [--db PATH|postgresql://user@host:port/database]: fills an empty database with
// a demonstration clinic and prints its accounts and how to open it.

#include <cstdio>

#include "cli/argument_list.h"
#include "cli/commands/commands.h"
#include "cli/commands/database_option.h"
#include "egoreach/db/demo_clinic.h"
#include "session/demo_sessions.h"

namespace egoreach::cli {

int run_demo_command(const std::vector<std::string>& raw) {
  auto args = ArgumentList::parse("demo", raw, {{"db"}, {}});
  if (!args)
    return report_error("demo", args.error(), 2);
  const std::string path = database_path(args.value());
  auto location = db::DatabaseLocation::from_argument(path);
  if (!location)
    return report_error("demo", location.error(), 2);
  auto database = db::Database::open(location.value());
  if (!database)
    return report_error("demo", database.error());
  std::fprintf(stderr, "demo: creating the demonstration clinic in %s\n", path.c_str());
  // The clinic without sessions; they are then played by simulated patients through the
  // real games.
  db::DemoOptions options;
  const int sessions_per_patient = options.sessions_per_patient;
  options.sessions_per_patient = 0;
  auto summary = db::create_demo_clinic(database.value(), options);
  if (!summary)
    return report_error("demo", summary.error());
  auto played =
      session::play_demo_sessions(database.value(), summary.value().patient_ids,
                                  sessions_per_patient, options.trials_per_session, options.seed);
  if (!played)
    return report_error("demo", played.error());
  std::printf("demonstration clinic in %s: %zu patients, %d sessions, %d trials\n", path.c_str(),
              summary.value().patient_ids.size(), played.value().sessions, played.value().trials);
  std::printf("accounts (demonstration passwords, change them before any real use):\n");
  for (const db::DemoAccount& a : summary.value().accounts) {
    std::printf("  %-14s %-24s %s\n", a.username.c_str(), a.password.c_str(), a.role.c_str());
  }
  std::printf("open it with: egoreach --db %s\n", path.c_str());
  std::printf("list its patients with: egoreach-cli patients list --db %s\n", path.c_str());
  return 0;
}

}  // namespace egoreach::cli
