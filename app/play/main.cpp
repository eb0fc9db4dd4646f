// egoreach-play: the game runner (SPEC section 8), one process per session so that a game
// that crashes never takes the dashboard or the patient's data down with it.
//   egoreach-play --game NAME --db PATH --patient ID [--session ID]
//                 [--xr | --desktop | --headless] [--motion FILE.bvh] [--trials N] [--seed S]
//   egoreach-play --list-games
// This build has the headless mode only: a simulated patient plays the whole session
// through the real game code and database writes.

#include <cstdio>
#include <string>
#include <vector>

#include "cli/argument_list.h"
#include "egoreach/db/database.h"
#include "game_registry.h"
#include "session/headless_session.h"

namespace {

int fail(const std::string& message, int status = 1) {
  std::fprintf(stderr, "egoreach-play: %s\n", message.c_str());
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace egoreach;
  const std::vector<std::string> raw(argv + 1, argv + argc);
  auto parsed =
      cli::ArgumentList::parse("egoreach-play", raw,
                               {{"game", "db", "patient", "session", "motion", "trials", "seed"},
                                {"xr", "desktop", "headless", "list-games"}});
  if (!parsed)
    return fail(parsed.error(), 2);
  const cli::ArgumentList& args = parsed.value();
  if (args.has("list-games")) {
    for (const games::GameInfo& info : games::available_games())
      std::printf("%.*s\t%.*s\n", static_cast<int>(info.name.size()), info.name.data(),
                  static_cast<int>(info.description.size()), info.description.data());
    return 0;
  }
  const int modes =
      (args.has("xr") ? 1 : 0) + (args.has("desktop") ? 1 : 0) + (args.has("headless") ? 1 : 0);
  if (modes > 1)
    return fail("choose one of --xr, --desktop and --headless", 2);
  if (args.has("desktop"))
    return fail("--desktop is not available in this build (no desktop window yet); use --headless");
  if (!args.has("headless"))
    return fail(
        "--xr (the default) is not available in this build (no OpenXR support yet); use "
        "--headless");
  if (!args.value("game") || !args.value("db") || !args.value("patient"))
    return fail(
        "usage: egoreach-play --game NAME --db PATH --patient ID --headless [--motion "
        "FILE.bvh] [--trials N] [--seed S] | --list-games",
        2);
  if (args.value("session"))
    return fail(
        "--session: playing a session the dashboard already started is not available in "
        "this build; egoreach-play starts its own session");

  session::HeadlessOptions options;
  auto patient = args.integer("patient");
  if (!patient)
    return fail(patient.error(), 2);
  options.patient_id = patient.value();
  options.game = *args.value("game");
  if (args.value("trials")) {
    auto trials = args.integer_in("trials", 1, session::kMaxSessionTrials);
    if (!trials)
      return fail(trials.error(), 2);
    options.trials = trials.value();
  }
  if (args.value("seed")) {
    auto seed = args.integer("seed");
    if (!seed || seed.value() < 0)
      return fail("--seed must be a non-negative integer", 2);
    options.seed = static_cast<std::uint64_t>(seed.value());
  }
  options.motion_bvh = args.value("motion");

  db::OpenOptions open;
  open.create_if_missing = false;
  auto database = db::Database::open(db::DatabaseLocation::sqlite(*args.value("db")), open);
  if (!database)
    return fail(database.error());
  auto result =
      session::run_headless_session(database.value(), db::Principal::local_operator(), options);
  if (!result)
    return fail(result.error());
  session::print_session_summary(stdout, result.value());
  return 0;
}
