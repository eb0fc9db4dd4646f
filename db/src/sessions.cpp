#include "egoreach/db/sessions.h"

#include "egoreach/db/audit_log.h"
#include "egoreach/db/patients.h"
#include "sql.h"
#include "stored_checksums.h"

namespace egoreach::db {

namespace {

constexpr const char* kColumns =
    "id, patient_id, program_id, game, started_by, started_at_ms, ended_at_ms, status";

// A status the schema's CHECK never lets in can only come from a damaged file.
Result<Session> read_session(const Database& db, const QSqlQuery& r) {
  Session s;
  s.id = r.value(0).toLongLong();
  s.patient_id = r.value(1).toLongLong();
  s.program_id = detail::opt_int(r.value(2));
  s.game = detail::str(r.value(3).toString());
  s.started_by = detail::str(r.value(4).toString());
  s.started_at_ms = r.value(5).toLongLong();
  s.ended_at_ms = detail::opt_int(r.value(6));
  auto status = parse_session_status(detail::str(r.value(7).toString()));
  if (!status)
    return detail::damaged_row(db, {"sessions", s.id, std::nullopt, std::nullopt, status.error()});
  s.status = status.value();
  return s;
}

Result<std::vector<std::int64_t>> active_sessions(const Database& db) {
  auto q = detail::run(db, "SELECT id FROM sessions WHERE status = 'active' ORDER BY id", {},
                       "table sessions: find active");
  if (!q)
    return make_error(q.error());
  std::vector<std::int64_t> ids;
  while (q.value().next())
    ids.push_back(q.value().value(0).toLongLong());
  if (Status read = detail::rows_read(db, q.value(), "table sessions: find active"); !read)
    return make_error(read.error());
  return ids;
}

Result<std::vector<std::int64_t>> abandoned(const Database& db) {
  auto active = active_sessions(db);
  if (!active)
    return active;
  std::vector<std::int64_t> dead;
  for (const std::int64_t id : active.value()) {
    auto held = SessionLease::is_held(db, id);
    if (!held)
      return make_error(held.error());
    if (!held.value())
      dead.push_back(id);
  }
  return dead;
}

}  // namespace

std::string_view session_status_name(SessionStatus status) {
  switch (status) {
    case SessionStatus::kActive:
      return "active";
    case SessionStatus::kCompleted:
      return "completed";
    case SessionStatus::kAborted:
      return "aborted";
    case SessionStatus::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

Result<SessionStatus> parse_session_status(std::string_view name) {
  for (SessionStatus s : {SessionStatus::kActive, SessionStatus::kCompleted,
                          SessionStatus::kAborted, SessionStatus::kInterrupted}) {
    if (session_status_name(s) == name)
      return s;
  }
  return make_error("unknown session status '" + std::string(name) + "'");
}

Result<RunningSession> SessionRepository::start(const Principal& who, std::int64_t patient_id,
                                                std::optional<std::int64_t> program_id,
                                                const std::string& game,
                                                std::optional<std::int64_t> at_ms) {
  if (Status s = require_patient_access(who, patient_id, "start a session"); !s) {
    return make_error(s.error());
  }
  if (game.empty())
    return make_error("session: field game is empty");
  const std::string where = "table sessions: start";
  auto tx = detail::WriteTransaction::begin(db_, where);
  if (!tx)
    return make_error(tx.error());
  if (Status s = require_active_patient(db_, patient_id, "start a session"); !s)
    return make_error(s.error());
  if (program_id) {
    auto prog = detail::run(db_, "SELECT patient_id, games FROM programs WHERE id = ?",
                            {QVariant(static_cast<qlonglong>(*program_id))}, where);
    if (!prog)
      return make_error(prog.error());
    if (!prog.value().next())
      return make_error(where + ": no program " + std::to_string(*program_id));
    if (prog.value().value(0).toLongLong() != patient_id) {
      return make_error(where + ": program " + std::to_string(*program_id) +
                        " is not prescribed to patient " + std::to_string(patient_id));
    }
    const std::string games = "," + detail::str(prog.value().value(1).toString()) + ",";
    if (!who.is_staff() && games.find("," + game + ",") == std::string::npos) {
      return make_error("permission denied: " + who.describe() + " may not start game '" + game +
                        "': it is not prescribed in program " + std::to_string(*program_id));
    }
    prog.value().finish();
  } else if (!who.is_staff()) {
    return make_error("permission denied: " + who.describe() +
                      " may start only a prescribed game (no program given)");
  }
  auto id = detail::insert_returning_id(
      db_,
      "INSERT INTO sessions (patient_id, program_id, game, started_by, started_at_ms, status) "
      "VALUES (?, ?, ?, ?, ?, 'active')",
      {QVariant(static_cast<qlonglong>(patient_id)), detail::opt(program_id), detail::qs(game),
       detail::qs(who.describe()),
       QVariant(static_cast<qlonglong>(at_ms ? *at_ms : detail::now_ms()))},
      where);
  if (!id)
    return make_error(id.error());
  // Take the lease before the row becomes visible, so no other process can see an
  // active session without a live owner.
  auto lease = SessionLease::acquire(db_, id.value());
  if (!lease)
    return make_error(lease.error());
  AuditLog audit(db_);
  if (Status s =
          audit.append(who, "insert", "sessions", id.value(), patient_id, "game '" + game + "'");
      !s) {
    return make_error(s.error());
  }
  if (Status s = tx.value().commit(); !s)
    return make_error(s.error());
  return RunningSession{id.value(), patient_id, std::move(lease.value())};
}

Status SessionRepository::finish(const Principal& who, RunningSession& session,
                                 SessionStatus status, std::optional<std::int64_t> at_ms) {
  if (status == SessionStatus::kActive) {
    return make_error("session " + std::to_string(session.id) +
                      ": can end only completed, aborted or interrupted");
  }
  if (Status s = require_patient_access(who, session.patient_id, "end a session"); !s)
    return s;
  const std::string where = "table sessions: finish";
  auto tx = detail::WriteTransaction::begin(db_, where);
  if (!tx)
    return make_error(tx.error());
  auto q = detail::run(db_,
                       "UPDATE sessions SET status = ?, ended_at_ms = ? WHERE id = ? AND "
                       "status = 'active' RETURNING id",
                       {detail::qs(session_status_name(status)),
                        QVariant(static_cast<qlonglong>(at_ms ? *at_ms : detail::now_ms())),
                        QVariant(static_cast<qlonglong>(session.id))},
                       where);
  if (!q)
    return make_error(q.error());
  if (!q.value().next()) {
    return make_error(where + ": session " + std::to_string(session.id) + " is not active");
  }
  q.value().finish();
  AuditLog audit(db_);
  if (Status s = audit.append(who, "update", "sessions", session.id, session.patient_id,
                              std::string("status ") + std::string(session_status_name(status)));
      !s) {
    return s;
  }
  if (Status s = tx.value().commit(); !s)
    return s;
  session.lease.release();
  return {};
}

Result<Session> SessionRepository::get(const Principal& who, std::int64_t session_id) const {
  auto q = detail::run(db_, std::string("SELECT ") + kColumns + " FROM sessions WHERE id = ?",
                       {QVariant(static_cast<qlonglong>(session_id))}, "table sessions: get");
  if (!q)
    return make_error(q.error());
  if (!q.value().next())
    return make_error("table sessions: no session " + std::to_string(session_id));
  auto s = read_session(db_, q.value());
  if (!s)
    return s;
  if (Status st = require_patient_access(who, s.value().patient_id, "read the sessions"); !st) {
    return make_error(st.error());
  }
  return s;
}

Result<std::vector<Session>> SessionRepository::list_for_patient(const Principal& who,
                                                                 std::int64_t patient_id) const {
  if (Status s = require_patient_access(who, patient_id, "read the sessions"); !s) {
    return make_error(s.error());
  }
  auto q = detail::run(db_,
                       std::string("SELECT ") + kColumns +
                           " FROM sessions WHERE patient_id = ? ORDER BY started_at_ms, id",
                       {QVariant(static_cast<qlonglong>(patient_id))}, "table sessions: list");
  if (!q)
    return make_error(q.error());
  std::vector<Session> out;
  while (q.value().next()) {
    auto s = read_session(db_, q.value());
    if (!s)
      return make_error(s.error());
    out.push_back(std::move(s).value());
  }
  if (Status read = detail::rows_read(db_, q.value(), "table sessions: list"); !read)
    return make_error(read.error());
  return out;
}

Result<std::vector<std::int64_t>> mark_interrupted_sessions(const Database& db) {
  // A cheap read first: most opens find nothing to recover and take no write lock.
  auto candidates = abandoned(db);
  if (!candidates || candidates.value().empty())
    return candidates;
  auto tx = detail::WriteTransaction::begin(db, "table sessions: mark interrupted");
  if (!tx)
    return make_error(tx.error());
  auto dead = abandoned(db);  // again under the write lock
  if (!dead)
    return dead;
  Principal recovery;
  recovery.username = "recovery";
  recovery.role = Role::kAdministrator;
  AuditLog audit(db);
  std::vector<std::int64_t> marked;
  for (const std::int64_t id : dead.value()) {
    // The session ended at its last committed trial, or when it started.
    auto q =
        detail::run(db,
                    "UPDATE sessions SET status = 'interrupted', ended_at_ms = COALESCE("
                    "(SELECT MAX(ended_at_ms) FROM trials WHERE session_id = ?), started_at_ms) "
                    "WHERE id = ? AND status = 'active' RETURNING patient_id",
                    {QVariant(static_cast<qlonglong>(id)), QVariant(static_cast<qlonglong>(id))},
                    "table sessions: mark interrupted");
    if (!q)
      return make_error(q.error());
    if (!q.value().next())
      continue;  // another process recovered it meanwhile
    const std::int64_t patient = q.value().value(0).toLongLong();
    q.value().finish();
    marked.push_back(id);
    if (Status s = audit.append(recovery, "update", "sessions", id, patient,
                                "status interrupted: its process ended without finishing it");
        !s) {
      return make_error(s.error());
    }
  }
  if (Status s = tx.value().commit(); !s)
    return make_error(s.error());
  return marked;
}

}  // namespace egoreach::db
