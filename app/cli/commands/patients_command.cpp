// egoreach-cli patients list [--db PATH]: one patient per line, tab-separated:
// id, pseudonym, affected side, number of sessions, date of the last session (UTC) or "-".
// Reads the database read-only.

#include <cstdio>
#include <ctime>

#include "cli/argument_list.h"
#include "cli/commands/commands.h"
#include "cli/commands/database_option.h"
#include "egoreach/db/patients.h"

namespace egoreach::cli {

int run_patients_command(const std::vector<std::string>& raw) {
  const std::string usage = "usage: egoreach-cli patients list [--db PATH]";
  if (raw.empty() || raw.front() != "list")
    return report_error("patients", usage, 2);
  auto args = ArgumentList::parse("patients list", {raw.begin() + 1, raw.end()}, {{"db"}, {}});
  if (!args)
    return report_error("patients list", args.error(), 2);
  auto db = open_database_for_reading("patients list", database_path(args.value()));
  if (!db)
    return report_error("patients list", db.error());
  // Every patient, archived ones included (the line format is SPEC section 8's).
  auto list = db::PatientRepository(db.value())
                  .list(db::Principal::local_operator(), db::PatientListScope::kAll);
  if (!list)
    return report_error("patients list", list.error());
  if (Status s = db.value().check_unchanged(); !s)
    return report_error("patients list", s.error());
  for (const db::PatientSummary& p : list.value()) {
    char last[16] = "-";
    if (p.last_session_ms) {
      const std::time_t t = static_cast<std::time_t>(*p.last_session_ms / 1000);
      std::tm tm{};
      gmtime_r(&t, &tm);
      std::strftime(last, sizeof last, "%Y-%m-%d", &tm);
    }
    std::printf("%lld\t%s\t%s\t%lld\t%s\n", static_cast<long long>(p.id), p.pseudonym.c_str(),
                p.affected_side.c_str(), static_cast<long long>(p.session_count), last);
  }
  return 0;
}

}  // namespace egoreach::cli
