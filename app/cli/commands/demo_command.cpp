// egoreach-cli demo [--db PATH]: fills an empty database with a demonstration clinic and
// prints its accounts and how to open it.

#include <cstdio>

#include "cli/argument_list.h"
#include "cli/commands/commands.h"
#include "cli/commands/database_option.h"
#include "egoreach/db/demo_clinic.h"

namespace egoreach::cli {

int run_demo_command(const std::vector<std::string>& raw) {
  auto args = ArgumentList::parse("demo", raw, {{"db"}, {}});
  if (!args)
    return report_error("demo", args.error(), 2);
  const std::string path = database_path(args.value());
  auto database = db::Database::open(db::DatabaseLocation::sqlite(path));
  if (!database)
    return report_error("demo", database.error());
  std::fprintf(stderr, "demo: creating the demonstration clinic in %s\n", path.c_str());
  auto summary = db::create_demo_clinic(database.value());
  if (!summary)
    return report_error("demo", summary.error());
  std::printf("demonstration clinic in %s: %zu patients, %d sessions, %d trials\n", path.c_str(),
              summary.value().patient_ids.size(), summary.value().sessions, summary.value().trials);
  std::printf("accounts (demonstration passwords, change them before any real use):\n");
  for (const db::DemoAccount& a : summary.value().accounts) {
    std::printf("  %-14s %-24s %s\n", a.username.c_str(), a.password.c_str(), a.role.c_str());
  }
  std::printf("open it with: egoreach --db %s\n", path.c_str());
  std::printf("list its patients with: egoreach-cli patients list --db %s\n", path.c_str());
  return 0;
}

}  // namespace egoreach::cli
