#pragma once
// SessionLease: proof that a live process is running a session. A session whose lease
// nobody holds but whose status is still 'active' belongs to a process that died (a crash
// or SIGKILL): the next open marks it interrupted. The operating system or the server
// releases the lease when the process dies, so no heartbeat is needed.
// SQLite: an open-file-description lock (F_OFD_SETLK) on byte <session id> of
// "<database>-sessions.lock". PostgreSQL: an advisory lock held by the connection.

#include <cstdint>
#include <string>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"

namespace egoreach::db {

class SessionLease {
 public:
  SessionLease() = default;
  static Result<SessionLease> acquire(const Database& db, std::int64_t session_id);
  // True when some live process (this one included, through another lease) holds it.
  static Result<bool> is_held(const Database& db, std::int64_t session_id);

  SessionLease(SessionLease&& other) noexcept;
  SessionLease& operator=(SessionLease&& other) noexcept;
  SessionLease(const SessionLease&) = delete;
  SessionLease& operator=(const SessionLease&) = delete;
  ~SessionLease();

  void release();
  bool held() const { return fd_ >= 0 || !pg_connection_.empty(); }
  std::int64_t session_id() const { return session_id_; }

 private:
  int fd_ = -1;                // SQLite lock file
  std::string pg_connection_;  // PostgreSQL: the Qt connection holding the advisory lock
  std::int64_t session_id_ = 0;
};

}  // namespace egoreach::db
