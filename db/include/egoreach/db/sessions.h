#pragma once
// Sessions: one sitting of one patient with one game. A session is 'active' while its
// process runs it and holds its lease (session_lease.h); it ends 'completed', 'aborted'
// (the game failed), or 'interrupted': by its process when what it played on stopped
// early (the headset's runtime ended or lost the session), or by the next open after its
// process died.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"
#include "egoreach/db/session_lease.h"

namespace egoreach::db {

enum class SessionStatus { kActive, kCompleted, kAborted, kInterrupted };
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
  // Ends a running session as completed, aborted or interrupted and releases its lease.
  Status finish(const Principal& who, RunningSession& session, SessionStatus status,
                std::optional<std::int64_t> at_ms = std::nullopt);
  Result<Session> get(const Principal& who, std::int64_t session_id) const;
  Result<std::vector<Session>> list_for_patient(const Principal& who,
                                                std::int64_t patient_id) const;

 private:
  const Database& db_;
};

// Marks 'interrupted' every active session whose lease no live process holds, and gives
// their ids (run by Database::open).
Result<std::vector<std::int64_t>> mark_interrupted_sessions(const Database& db);

}  // namespace egoreach::db
