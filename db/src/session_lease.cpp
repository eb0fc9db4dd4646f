#include "egoreach/db/session_lease.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <unistd.h>

#include "sql.h"

namespace egoreach::db {

namespace {

std::string lock_path(const Database& db) {
  return db.location().sqlite_path + "-sessions.lock";
}

struct flock byte_lock(std::int64_t session_id, short type) {
  struct flock lock {};
  lock.l_type = type;
  lock.l_whence = SEEK_SET;
  lock.l_start = static_cast<off_t>(session_id);
  lock.l_len = 1;
  lock.l_pid = 0;  // required by OFD locks
  return lock;
}

Result<int> open_lock_file(const Database& db) {
  const std::string path = lock_path(db);
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (fd < 0)
    return make_error(path + ": cannot open session lock file: " + std::strerror(errno));
  return fd;
}

}  // namespace

Result<SessionLease> SessionLease::acquire(const Database& db, std::int64_t session_id) {
  SessionLease lease;
  lease.session_id_ = session_id;
  if (db.dialect().backend() == Backend::kPostgres) {
    auto q = detail::run(db, db.dialect().try_lease("?"),
                         {QVariant(static_cast<qlonglong>(session_id))}, "session lease");
    if (!q)
      return make_error(q.error());
    if (!q.value().next() || !q.value().value(0).toBool()) {
      return make_error("session " + std::to_string(session_id) + " is already leased");
    }
    lease.pg_connection_ = db.connection_name();
    return lease;
  }
  auto fd = open_lock_file(db);
  if (!fd)
    return make_error(fd.error());
  struct flock lock = byte_lock(session_id, F_WRLCK);
  if (::fcntl(fd.value(), F_OFD_SETLK, &lock) != 0) {
    const int err = errno;
    ::close(fd.value());
    return make_error(lock_path(db) + ": cannot lock session " + std::to_string(session_id) + ": " +
                      std::strerror(err));
  }
  lease.fd_ = fd.value();
  return lease;
}

Result<bool> SessionLease::is_held(const Database& db, std::int64_t session_id) {
  if (db.dialect().backend() == Backend::kPostgres) {
    const QVariant key(static_cast<qlonglong>(session_id));
    auto q = detail::run(db, db.dialect().try_lease("?"), {key}, "session lease check");
    if (!q)
      return make_error(q.error());
    const bool got = q.value().next() && q.value().value(0).toBool();
    if (!got)
      return true;
    auto r = detail::run(db, db.dialect().release_lease("?"), {key}, "session lease check");
    if (!r)
      return make_error(r.error());
    return false;
  }
  auto fd = open_lock_file(db);
  if (!fd)
    return make_error(fd.error());
  struct flock lock = byte_lock(session_id, F_WRLCK);
  const int rc = ::fcntl(fd.value(), F_OFD_GETLK, &lock);
  const int err = errno;
  ::close(fd.value());
  if (rc != 0)
    return make_error(lock_path(db) + ": cannot test a lock: " + std::strerror(err));
  return lock.l_type != F_UNLCK;
}

SessionLease::SessionLease(SessionLease&& other) noexcept
    : fd_(other.fd_),
      pg_connection_(std::move(other.pg_connection_)),
      session_id_(other.session_id_) {
  other.fd_ = -1;
  other.pg_connection_.clear();
}

SessionLease& SessionLease::operator=(SessionLease&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = other.fd_;
    pg_connection_ = std::move(other.pg_connection_);
    session_id_ = other.session_id_;
    other.fd_ = -1;
    other.pg_connection_.clear();
  }
  return *this;
}

SessionLease::~SessionLease() {
  release();
}

void SessionLease::release() {
  if (fd_ >= 0) {
    ::close(fd_);  // closing the description drops its OFD lock
    fd_ = -1;
  }
  if (!pg_connection_.empty()) {
    QSqlDatabase connection = QSqlDatabase::database(detail::qs(pg_connection_), false);
    if (connection.isOpen()) {
      QSqlQuery q(connection);
      q.prepare(detail::qs(Dialect(Backend::kPostgres).release_lease("?")));
      q.addBindValue(static_cast<qlonglong>(session_id_));
      q.exec();
    }
    pg_connection_.clear();
  }
}

}  // namespace egoreach::db
