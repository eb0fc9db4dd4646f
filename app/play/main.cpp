// egoreach-play: the game runner (SPEC section 8), one process per session so that a game
// that crashes never takes the dashboard or the patient's data down with it.
//   egoreach-play --game NAME --db PATH --patient ID [--session ID]
//                 [--xr | --desktop | --headless] [--motion FILE.bvh] [--trials N] [--seed S]
//                 [--questionnaire ID[,ID...]] [--language CODE]
//   egoreach-play --list-games
// --xr (the default) plays in a headset through the system's OpenXR runtime, with the
// therapist's spectator window when there is a display; --desktop plays in a window (the
// mouse or --motion drives the hand); --headless shows nothing: a simulated patient (or
// --motion) plays through the real game code and database writes.
// --session ID plays the session the dashboard planned (its trials and gain; JSON progress
// lines, session/progress_lines.h). --questionnaire asks the catalogue's questionnaires after
// the last trial, on the panel, in --language (default en; English where untranslated):
// each completed one is stored, one left unfinished stores nothing (session/
// questionnaire_phase.h). Headless sessions ask none: a simulated patient's opinions are not
// data. SIGTERM or SIGINT stops the session at the next frame:
// the trial under way is dropped, the committed ones kept, the session ends 'stopped'.
// --db is a file or a PostgreSQL server, postgresql://user@host:port/database (the
// password from PGPASSWORD or libpq's password file, never on the command line).
// --xr first runs the in-headset calibration (play/headset_mode.h); one that fails writes
// nothing and exits 1.
// Exit status: 0 completed, 1 an error (refused, a failed calibration, or the session aborted
// or interrupted), 2 a usage error, 3 stopped on request.

#include <atomic>
#include <cctype>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <QGuiApplication>

#include "cli/argument_list.h"
#include "desktop_mode.h"
#include "egoreach/core/instruments/catalogue.h"
#include "egoreach/db/database.h"
#include "egoreach/db/instrument_definitions.h"
#include "framework/questionnaire_form.h"
#include "game_registry.h"
#include "headset_mode.h"
#include "session/headless_session.h"

namespace {

constexpr int kExitStopped = 3;

// Set by SIGTERM or SIGINT; the session's clock reads it every frame (lock-free, so a
// signal handler may store it).
std::atomic<bool> stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void request_stop(int /*signal*/) {
  stop_requested.store(true, std::memory_order_relaxed);
}

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);
}

int fail(const std::string& message, int status = 1) {
  std::fprintf(stderr, "egoreach-play: %s\n", message.c_str());
  return status;
}

bool has_environment(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0';
}

// The instruments of --questionnaire, with the texts the clinic imported: each id once, of
// the catalogue, one a patient answers on a panel; errors name the id.
egoreach::Result<std::vector<egoreach::instruments::Instrument>> questionnaires_of(
    const std::string& list, const egoreach::db::Database& database,
    const egoreach::db::Principal& who, const std::string& language) {
  using namespace egoreach;
  auto built_in = instruments::load_default_catalogue();
  if (!built_in)
    return Error{built_in.error()};
  auto catalogue = db::InstrumentDefinitionRepository(database).apply(who, built_in.value());
  if (!catalogue)
    return Error{catalogue.error()};
  std::vector<instruments::Instrument> chosen;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = list.find(',', start);
    const std::string id = list.substr(start, comma == std::string::npos ? comma : comma - start);
    auto found = catalogue.value().lookup(id);
    if (!found)
      return Error{"--questionnaire: " + found.error()};
    for (const instruments::Instrument& earlier : chosen) {
      if (earlier.id == id)
        return make_error("--questionnaire: '" + id + "' is listed twice");
    }
    if (auto form = games::QuestionnaireForm::create(*found.value(), language); !form)
      return Error{"--questionnaire: " + form.error()};
    chosen.push_back(*found.value());
    if (comma == std::string::npos)
      return chosen;
    start = comma + 1;
  }
}

bool is_language_code(const std::string& code) {
  return code.size() == 2 && std::islower(static_cast<unsigned char>(code[0])) &&
         std::islower(static_cast<unsigned char>(code[1]));
}

}  // namespace

int main(int argc, char** argv) {
  using namespace egoreach;
  const std::vector<std::string> raw(argv + 1, argv + argc);
  auto parsed = cli::ArgumentList::parse("egoreach-play", raw,
                                         {{"game", "db", "patient", "session", "motion", "trials",
                                           "seed", "questionnaire", "language"},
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
  const bool headless = args.has("headless");
  const bool desktop = args.has("desktop");
  if (!args.value("game") || !args.value("db") || !args.value("patient"))
    return fail(
        "usage: egoreach-play --game NAME --db PATH --patient ID [--session ID] [--xr | "
        "--desktop | --headless] [--motion FILE.bvh] [--trials N] [--seed S] [--questionnaire "
        "ID[,ID...]] [--language CODE] | --list-games",
        2);
  if (!headless && !desktop && args.value("motion"))
    return fail(
        "--motion drives the hand in --desktop and --headless; in --xr the headset does (a "
        "simulated runtime replays a recording from EGOREACH_SIMXR_MOTION)",
        2);
  if (headless && args.value("questionnaire"))
    return fail(
        "--questionnaire: questionnaires are answered by the patient in --xr or --desktop; a "
        "headless session's simulated patient has no opinions to record",
        2);
  if (args.value("language") && !is_language_code(*args.value("language")))
    return fail("--language: '" + *args.value("language") +
                    "' is not a two-letter language code (en, fr, de, it)",
                2);
  session::HeadlessOptions options;
  if (args.value("session")) {
    auto id = args.integer("session");
    if (!id)
      return fail(id.error(), 2);
    if (args.value("trials"))
      return fail("--trials: a planned session's trials are fixed when it is planned", 2);
    options.session_id = id.value();
  }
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
  install_stop_handlers();
  options.stop = &stop_requested;

  db::OpenOptions open;
  open.create_if_missing = false;
  auto location = db::DatabaseLocation::from_argument(*args.value("db"));
  if (!location)
    return fail(location.error(), 2);
  auto database = db::Database::open(location.value(), open);
  if (!database)
    return fail(database.error());
  const db::Principal who = db::Principal::local_operator();
  if (args.value("language"))
    options.language = *args.value("language");
  if (args.value("questionnaire")) {
    auto asked =
        questionnaires_of(*args.value("questionnaire"), database.value(), who, options.language);
    if (!asked)
      return fail(asked.error(), 2);
    options.questionnaires = std::move(asked).value();
  }

  // The window system, for the desktop window or the headset's spectator window. The headset
  // renders through OpenXR's Xlib binding, so its window needs X11; without it a headset
  // session runs headless. The desktop view takes any display Qt has.
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  const bool x11 = has_environment("DISPLAY") &&
                   (platform == nullptr || std::string_view(platform).starts_with("xcb"));
  const bool display = has_environment("DISPLAY") || has_environment("WAYLAND_DISPLAY") ||
                       has_environment("QT_QPA_PLATFORM");
  if (desktop && !display)
    return fail("--desktop needs a display (none is set: DISPLAY, WAYLAND_DISPLAY)");
  std::unique_ptr<QGuiApplication> application;
  if (desktop || (!headless && x11))
    application = std::make_unique<QGuiApplication>(argc, argv);

  Result<session::SessionResult> result = make_error("no mode");
  if (headless) {
    result = session::run_headless_session(database.value(), who, options);
  } else if (desktop) {
    play::DesktopMode mode(options.motion_bvh);
    result = session::run_session(database.value(), who, options, mode);
  } else {
    play::HeadsetMode mode(x11, &stop_requested, options.session_id);
    result = session::run_session(database.value(), who, options, mode);
  }
  if (!result)  // stopped before the session existed (during the headset's calibration): 3
    return fail(result.error(), stop_requested.load() ? kExitStopped : 1);
  session::print_session_summary(stdout, result.value());
  if (result.value().stopped)
    return kExitStopped;
  if (const auto& asked = result.value().questionnaires; asked && asked->unfinished) {
    fail("the questionnaire was not completed (" + *asked->unfinished +
         "): none of its answers are stored; the session's trials are");
    return asked->stopped ? kExitStopped : 1;
  }
  return 0;
}
