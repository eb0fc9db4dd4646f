#include "session/demo_sessions.h"

#include <chrono>

#include "egoreach/db/programs.h"
#include "session/headless_session.h"

namespace egoreach::session {

Result<DemoSessionsSummary> play_demo_sessions(const db::Database& database,
                                               const std::vector<std::int64_t>& patient_ids,
                                               int sessions_per_patient, int trials_per_session,
                                               std::uint64_t seed) {
  constexpr std::int64_t kDayMs = 24LL * 3600 * 1000;
  const char* games[] = {"reaching", "self-touch"};
  const db::Principal op = db::Principal::local_operator();
  const std::int64_t now = std::chrono::duration_cast<std::chrono::milliseconds>(
                               std::chrono::system_clock::now().time_since_epoch())
                               .count();
  DemoSessionsSummary summary;
  for (std::size_t i = 0; i < patient_ids.size(); ++i) {
    const std::int64_t patient = patient_ids[i];
    db::ProgramRepository programs(database);
    auto current = programs.active_for_patient(op, patient);
    if (!current)
      return Error{current.error()};
    db::ProgramData rx = current.value() ? current.value()->data : db::ProgramData{};
    rx.patient_id = patient;
    rx.name = "Reaching and self-touch games, 4 weeks";
    rx.games = {games[0], games[1]};
    rx.trials_per_session = trials_per_session;
    if (auto created = programs.create(op, rx); !created)
      return Error{created.error()};
    for (int s = 0; s < sessions_per_patient; ++s) {
      HeadlessOptions options;
      options.patient_id = patient;
      options.game = games[s % 2];
      options.seed = seed * 1000 + i * 10 + static_cast<std::uint64_t>(s);
      options.session_start_ms =
          now - static_cast<std::int64_t>(sessions_per_patient - s) * 2 * kDayMs;
      options.progress = nullptr;
      auto played = run_headless_session(database, op, options);
      if (!played)
        return Error{played.error()};
      ++summary.sessions;
      summary.trials += played.value().report.trials;
    }
  }
  return summary;
}

}  // namespace egoreach::session
