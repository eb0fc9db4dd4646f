#include "egoreach/db/sessions.h"

#include <array>
#include <cmath>

#include "egoreach/db/audit_log.h"
#include "egoreach/db/patients.h"
#include "sql.h"
#include "stored_checksums.h"

namespace egoreach::db {

namespace {

constexpr const char* kColumns =
    "id, patient_id, program_id, game, started_by, started_at_ms, ended_at_ms, status, "
    "planned_trials, gain_db, gain_policy, gain_reason";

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
  if (const auto trials = detail::opt_int(r.value(8)))
    s.planned_trials = static_cast<int>(*trials);
  if (!r.value(9).isNull())
    s.gain_db = r.value(9).toDouble();
  s.gain_policy = detail::str(r.value(10).toString());
  s.gain_reason = detail::str(r.value(11).toString());
  return s;
}

constexpr std::array kStatuses = {SessionStatus::kPlanned,     SessionStatus::kActive,
                                  SessionStatus::kCompleted,   SessionStatus::kAborted,
                                  SessionStatus::kInterrupted, SessionStatus::kStopped,
                                  SessionStatus::kCancelled};

// The status of a session, for a refusal that names it.
std::string status_of(const Database& db, std::int64_t session_id, const std::string& where) {
  auto q = detail::run(db, "SELECT status FROM sessions WHERE id = ?",
                       {QVariant(static_cast<qlonglong>(session_id))}, where);
  if (!q || !q.value().next())
    return {};
  return detail::str(q.value().value(0).toString());
}

// Moves a planned session to `status`, setting `time_column` (started_at_ms or ended_at_ms):
// the WHERE on the status makes it happen once only, whatever the backend's isolation.
// Gives the session's patient.
Result<std::int64_t> leave_planned(const Database& db, std::int64_t session_id, const char* status,
                                   const char* time_column, std::optional<std::int64_t> at_ms,
                                   const std::string& where) {
  auto q =
      detail::run(db,
                  std::string("UPDATE sessions SET status = '") + status + "', " + time_column +
                      " = ? WHERE id = ? AND status = 'planned' RETURNING patient_id",
                  {QVariant(static_cast<qlonglong>(at_ms ? *at_ms : detail::now_ms())),
                   QVariant(static_cast<qlonglong>(session_id))},
                  where);
  if (!q)
    return make_error(q.error());
  if (!q.value().next()) {
    const std::string now = status_of(db, session_id, where);
    return make_error(
        where + (now.empty() ? ": no such session" : ": it is not planned (it is " + now + ")"));
  }
  const std::int64_t patient = q.value().value(0).toLongLong();
  q.value().finish();
  return patient;
}

// A kiosk may not cancel, so a session it planned that no game claimed (the game did not
// start, the kiosk was closed) would stay planned for ever: its next plan of the same
// game and program takes that session again, with the plan decided now (trials, gain and
// why, planned time). Gives the session's id, or 0 when there is none to take.
Result<std::int64_t> replan_kiosk_session(const Database& db, const Principal& who,
                                          const SessionPlanRequest& request,
                                          std::optional<std::int64_t> at_ms,
                                          const std::string& where) {
  std::vector<QVariant> args{QVariant(static_cast<qlonglong>(request.patient_id)),
                             detail::qs(request.game), detail::qs(who.describe())};
  std::string program = " AND program_id IS NULL";
  if (request.program_id) {
    program = " AND program_id = ?";
    args.push_back(QVariant(static_cast<qlonglong>(*request.program_id)));
  }
  auto found = detail::run(db,
                           "SELECT id FROM sessions WHERE patient_id = ? AND game = ? AND "
                           "started_by = ? AND status = 'planned'" +
                               program + " ORDER BY id DESC LIMIT 1",
                           args, where);
  if (!found)
    return make_error(found.error());
  if (!found.value().next())
    return std::int64_t{0};
  const std::int64_t id = found.value().value(0).toLongLong();
  found.value().finish();
  auto q = detail::run(db,
                       "UPDATE sessions SET planned_trials = ?, gain_db = ?, gain_policy = ?, "
                       "gain_reason = ?, started_at_ms = ? WHERE id = ? AND status = 'planned'",
                       {QVariant(request.trials), QVariant(request.gain_db),
                        detail::qs(request.gain_policy), detail::qs(request.gain_reason),
                        QVariant(static_cast<qlonglong>(at_ms ? *at_ms : detail::now_ms())),
                        QVariant(static_cast<qlonglong>(id))},
                       where);
  if (!q)
    return make_error(q.error());
  return id;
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
    case SessionStatus::kPlanned:
      return "planned";
    case SessionStatus::kActive:
      return "active";
    case SessionStatus::kCompleted:
      return "completed";
    case SessionStatus::kAborted:
      return "aborted";
    case SessionStatus::kInterrupted:
      return "interrupted";
    case SessionStatus::kStopped:
      return "stopped";
    case SessionStatus::kCancelled:
      return "cancelled";
  }
  return "unknown";
}

Result<SessionStatus> parse_session_status(std::string_view name) {
  for (SessionStatus s : kStatuses) {
    if (session_status_name(s) == name)
      return s;
  }
  return make_error("unknown session status '" + std::string(name) + "'");
}

Status SessionRepository::check_request(const Principal& who, std::int64_t patient_id,
                                        std::optional<std::int64_t> program_id,
                                        const std::string& game, const std::string& where) const {
  if (game.empty())
    return make_error("session: field game is empty");
  if (Status s = require_active_patient(db_, patient_id, "play a session"); !s)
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
  return {};
}

Result<RunningSession> SessionRepository::start(const Principal& who, std::int64_t patient_id,
                                                std::optional<std::int64_t> program_id,
                                                const std::string& game,
                                                std::optional<std::int64_t> at_ms) {
  if (Status s = require_patient_access(who, patient_id, "start a session"); !s) {
    return make_error(s.error());
  }
  const std::string where = "table sessions: start";
  auto tx = detail::WriteTransaction::begin(db_, where);
  if (!tx)
    return make_error(tx.error());
  if (Status s = check_request(who, patient_id, program_id, game, where); !s)
    return make_error(s.error());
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

Result<std::int64_t> SessionRepository::plan(const Principal& who,
                                             const SessionPlanRequest& request,
                                             std::optional<std::int64_t> at_ms) {
  if (Status s = require_patient_access(who, request.patient_id, "plan a session"); !s)
    return make_error(s.error());
  const std::string where = "table sessions: plan";
  if (request.trials < 1 || request.trials > 1000) {
    return make_error(where + ": field trials is " + std::to_string(request.trials) +
                      ", expected 1 to 1000");
  }
  if (!std::isfinite(request.gain_db))
    return make_error(where + ": field gain_db is not a finite number");
  auto tx = detail::WriteTransaction::begin(db_, where);
  if (!tx)
    return make_error(tx.error());
  if (Status s = check_request(who, request.patient_id, request.program_id, request.game, where);
      !s)
    return make_error(s.error());
  if (who.role == Role::kPatientKiosk) {
    auto reused = replan_kiosk_session(db_, who, request, at_ms, where);
    if (!reused)
      return make_error(reused.error());
    if (reused.value() > 0) {
      if (Status s =
              AuditLog(db_).append(who, "update", "sessions", reused.value(), request.patient_id,
                                   "planned again: game '" + request.game + "', " +
                                       std::to_string(request.trials) + " trials");
          !s)
        return make_error(s.error());
      if (Status s = tx.value().commit(); !s)
        return make_error(s.error());
      return reused.value();
    }
  }
  auto id = detail::insert_returning_id(
      db_,
      "INSERT INTO sessions (patient_id, program_id, game, started_by, started_at_ms, status, "
      "planned_trials, gain_db, gain_policy, gain_reason) "
      "VALUES (?, ?, ?, ?, ?, 'planned', ?, ?, ?, ?)",
      {QVariant(static_cast<qlonglong>(request.patient_id)), detail::opt(request.program_id),
       detail::qs(request.game), detail::qs(who.describe()),
       QVariant(static_cast<qlonglong>(at_ms ? *at_ms : detail::now_ms())),
       QVariant(request.trials), QVariant(request.gain_db), detail::qs(request.gain_policy),
       detail::qs(request.gain_reason)},
      where);
  if (!id)
    return make_error(id.error());
  AuditLog audit(db_);
  if (Status s = audit.append(
          who, "insert", "sessions", id.value(), request.patient_id,
          "planned: game '" + request.game + "', " + std::to_string(request.trials) + " trials");
      !s) {
    return make_error(s.error());
  }
  if (Status s = tx.value().commit(); !s)
    return make_error(s.error());
  return id.value();
}

Result<RunningSession> SessionRepository::claim(const Principal& who, std::int64_t session_id,
                                                std::optional<std::int64_t> at_ms) {
  const std::string where = "table sessions: claim session " + std::to_string(session_id);
  auto tx = detail::WriteTransaction::begin(db_, where);
  if (!tx)
    return make_error(tx.error());
  auto found = get(who, session_id);
  if (!found)
    return make_error(found.error());
  if (found.value().status != SessionStatus::kPlanned) {
    return make_error(where + ": it is not planned (it is " +
                      std::string(session_status_name(found.value().status)) + ")");
  }
  // A patient archived after the session was planned plays no more.
  if (Status s = require_active_patient(db_, found.value().patient_id, "play a session"); !s)
    return make_error(s.error());
  auto patient = leave_planned(db_, session_id, "active", "started_at_ms", at_ms, where);
  if (!patient)
    return make_error(patient.error());
  auto lease = SessionLease::acquire(db_, session_id);
  if (!lease)
    return make_error(lease.error());
  AuditLog audit(db_);
  if (Status s = audit.append(who, "update", "sessions", session_id, patient.value(),
                              "status active: claimed by its game");
      !s) {
    return make_error(s.error());
  }
  if (Status s = tx.value().commit(); !s)
    return make_error(s.error());
  return RunningSession{session_id, patient.value(), std::move(lease.value())};
}

Status SessionRepository::cancel(const Principal& who, std::int64_t session_id,
                                 std::optional<std::int64_t> at_ms) {
  if (Status s = require_staff(who, "cancel a session"); !s)
    return s;
  const std::string where = "table sessions: cancel session " + std::to_string(session_id);
  auto tx = detail::WriteTransaction::begin(db_, where);
  if (!tx)
    return make_error(tx.error());
  auto patient = leave_planned(db_, session_id, "cancelled", "ended_at_ms", at_ms, where);
  if (!patient)
    return make_error(patient.error());
  AuditLog audit(db_);
  if (Status s =
          audit.append(who, "update", "sessions", session_id, patient.value(), "status cancelled");
      !s)
    return s;
  return tx.value().commit();
}

Status SessionRepository::finish(const Principal& who, RunningSession& session,
                                 SessionStatus status, std::optional<std::int64_t> at_ms) {
  if (status == SessionStatus::kActive || status == SessionStatus::kPlanned ||
      status == SessionStatus::kCancelled) {
    return make_error("session " + std::to_string(session.id) +
                      ": can end only completed, aborted, interrupted or stopped");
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
