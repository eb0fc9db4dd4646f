// egoreach-cli simulate-session --db PATH --patient ID --game NAME --trials N [--seed S]
// (SPEC section 8): a whole session played headlessly by a simulated patient through the
// real game code and database writes, printing "committed trial <n>" (flushed) as each
// trial commits, then the session's summary. The database must exist (an EgoReach database
// not recorded as damaged): this command never creates one.

#include <cstdio>

#include "cli/argument_list.h"
#include "cli/commands/commands.h"
#include "cli/commands/database_option.h"
#include "session/headless_session.h"

namespace egoreach::cli {

int run_simulate_session_command(const std::vector<std::string>& raw) {
  const char* usage =
      "usage: egoreach-cli simulate-session --db PATH --patient ID --game NAME --trials N "
      "[--seed S]";
  auto args = ArgumentList::parse("simulate-session", raw,
                                  {{"db", "patient", "game", "trials", "seed"}, {}});
  if (!args)
    return report_error("simulate-session", args.error(), 2);
  const ArgumentList& a = args.value();
  if (!a.value("db") || !a.value("patient") || !a.value("game") || !a.value("trials"))
    return report_error("simulate-session", usage, 2);
  session::HeadlessOptions options;
  auto patient = a.integer("patient");
  if (!patient)
    return report_error("simulate-session", patient.error(), 2);
  options.patient_id = patient.value();
  options.game = *a.value("game");
  auto trials = a.integer_in("trials", 1, session::kMaxSessionTrials);
  if (!trials)
    return report_error("simulate-session", trials.error(), 2);
  options.trials = trials.value();
  if (a.value("seed")) {
    auto seed = a.integer("seed");
    if (!seed || seed.value() < 0)
      return report_error("simulate-session", "--seed must be a non-negative integer", 2);
    options.seed = static_cast<std::uint64_t>(seed.value());
  }
  auto database = open_database_for_writing(*a.value("db"));
  if (!database)
    return report_error("simulate-session", database.error());
  auto result =
      session::run_headless_session(database.value(), db::Principal::local_operator(), options);
  if (!result)
    return report_error("simulate-session", result.error());
  session::print_session_summary(stdout, result.value());
  return 0;
}

}  // namespace egoreach::cli
