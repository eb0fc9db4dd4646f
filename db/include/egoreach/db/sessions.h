#pragma once
// Sessions: one sitting of one patient with one game. A session is 'active' while its
// process runs it and holds its lease (session_lease.h); it ends 'completed', 'aborted'
// (the game failed), 'stopped' (a stop request ended it early: the therapist's stop
// button, SIGTERM or SIGINT), or 'interrupted': by its process when what it played on
// stopped early (the headset's runtime ended or lost the session), or by the next open
// after its process died.
// The dashboard plans a session before any game process exists: 'planned', with what it
// will play fixed (trials, the gain and why); a game process claims it (planned ->
// active, once: of two processes racing, one wins) or staff cancel it ('cancelled').
// A planned session's started_at_ms is when it was planned, until the claim sets it to
// when play started; started_by is who planned it (the kiosk account for a kiosk's).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"
#include "egoreach/db/session_lease.h"

namespace egoreach::db {

enum class SessionStatus {
  kPlanned,
  kActive,
  kCompleted,
  kAborted,
  kInterrupted,
  kStopped,
  kCancelled
};
std::string_view session_status_name(SessionStatus status);
Result<SessionStatus> parse_session_status(std::string_view name);

struct Session {
  std::int64_t id = 0;
  std::int64_t patient_id = 0;
  std::optional<std::int64_t> program_id;
  std::string game;
  std::string started_by;
  std::int64_t started_at_ms = 0;
  std::optional<std::int64_t> ended_at_ms;
  SessionStatus status = SessionStatus::kActive;
  // Fixed when the session was planned (empty for one its game started itself).
  std::optional<int> planned_trials;
  std::optional<double> gain_db;
  std::string gain_policy;
  std::string gain_reason;
};

// What a planned session will play. The gain is the decision of the program's policy
// (db/program_gain.h) when it is planned; gain_db in dB.
struct SessionPlanRequest {
  std::int64_t patient_id = 0;
  std::optional<std::int64_t> program_id;
  std::string game;
  int trials = 0;  // 1..1000
  double gain_db = 0.0;
  std::string gain_policy;
  std::string gain_reason;
};

// A session this process is running: keep it alive for the whole session.
struct RunningSession {
  std::int64_t id = 0;
  std::int64_t patient_id = 0;
  SessionLease lease;
};

class SessionRepository {
 public:
  explicit SessionRepository(const Database& db) : db_(db) {}

  // Staff, or the kiosk of that patient. The program, when given, must be the patient's.
  Result<RunningSession> start(const Principal& who, std::int64_t patient_id,
                               std::optional<std::int64_t> program_id, const std::string& game,
                               std::optional<std::int64_t> at_ms = std::nullopt);
  // A planned session; gives its id. Staff, or the kiosk of that patient for a game of its
  // program. The program, when given, must be the patient's. A kiosk's still-planned
  // session of the same game and program is planned again (its id given back) rather
  // than another one added: a kiosk cannot cancel what no game claimed.
  Result<std::int64_t> plan(const Principal& who, const SessionPlanRequest& request,
                            std::optional<std::int64_t> at_ms = std::nullopt);
  // Claims a planned session for this process: planned -> active with its lease, at most
  // once. Errors name the session: unknown, or not planned (with its status).
  Result<RunningSession> claim(const Principal& who, std::int64_t session_id,
                               std::optional<std::int64_t> at_ms = std::nullopt);
  // Cancels a planned session no game claimed. Staff only.
  Status cancel(const Principal& who, std::int64_t session_id,
                std::optional<std::int64_t> at_ms = std::nullopt);
  // Ends a running session as completed, aborted, interrupted or stopped and releases its
  // lease.
  Status finish(const Principal& who, RunningSession& session, SessionStatus status,
                std::optional<std::int64_t> at_ms = std::nullopt);
  Result<Session> get(const Principal& who, std::int64_t session_id) const;
  Result<std::vector<Session>> list_for_patient(const Principal& who,
                                                std::int64_t patient_id) const;

 private:
  Status check_request(const Principal& who, std::int64_t patient_id,
                       std::optional<std::int64_t> program_id, const std::string& game,
                       const std::string& where) const;

  const Database& db_;
};

// Marks 'interrupted' every active session whose lease no live process holds, and gives
// their ids (run by Database::open).
Result<std::vector<std::int64_t>> mark_interrupted_sessions(const Database& db);

}  // namespace egoreach::db
