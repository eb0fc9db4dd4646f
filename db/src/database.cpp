#include "egoreach/db/database.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <QSqlDriver>
#include <QSqlError>
#include <QSqlQuery>

#include "database_file_probe.h"
#include "egoreach/db/schema.h"
#include "egoreach/db/sessions.h"
#include "sql.h"

namespace egoreach::db {

namespace {

std::string next_connection_name() {
  static std::atomic<int> counter{0};
  return "egoreach-db-" + std::to_string(counter.fetch_add(1));
}

// Creates an empty file readable by its owner only, before SQLite sees it: SQLite gives
// the -wal and -shm files the permissions of the database file.
Status create_owner_only_file(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path parent =
      fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) {
    return make_error("cannot create database " + path + ": folder " + parent.string() +
                      " does not exist");
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    return make_error("cannot create database " + path + ": " + std::strerror(errno) + " (folder " +
                      parent.string() + ")");
  }
  const int rc = ::fchmod(fd, 0600);
  ::close(fd);
  if (rc != 0)
    return make_error("cannot set permissions of " + path + ": " + std::strerror(errno));
  return {};
}

Status check_writable(const std::string& path) {
  if (::access(path.c_str(), R_OK | W_OK) != 0) {
    return make_error("cannot open database " + path + " for writing: " + std::strerror(errno));
  }
  return {};
}

}  // namespace

Database::Database(DatabaseLocation location, std::string connection_name, bool read_only)
    : location_(std::move(location)),
      dialect_(location_.backend),
      connection_name_(std::move(connection_name)),
      read_only_(read_only) {}

Database::Database(Database&& other) noexcept
    : location_(std::move(other.location_)),
      dialect_(other.dialect_),
      connection_name_(std::move(other.connection_name_)),
      read_only_(other.read_only_),
      recovered_sessions_(std::move(other.recovered_sessions_)) {
  other.connection_name_.clear();
}

Database& Database::operator=(Database&& other) noexcept {
  if (this != &other) {
    close();
    location_ = std::move(other.location_);
    dialect_ = other.dialect_;
    connection_name_ = std::move(other.connection_name_);
    read_only_ = other.read_only_;
    recovered_sessions_ = std::move(other.recovered_sessions_);
    other.connection_name_.clear();
  }
  return *this;
}

Database::~Database() {
  close();
}

void Database::close() {
  if (connection_name_.empty())
    return;
  {
    QSqlDatabase c = QSqlDatabase::database(detail::qs(connection_name_), false);
    c.close();
  }
  QSqlDatabase::removeDatabase(detail::qs(connection_name_));
  connection_name_.clear();
}

QSqlDatabase Database::connection() const {
  return QSqlDatabase::database(detail::qs(connection_name_), false);
}

Result<int> Database::schema_version() const {
  auto q =
      detail::run(*this, dialect_.read_version(), {}, location_.describe() + ": schema version");
  if (!q)
    return make_error(q.error());
  if (!q.value().next())
    return make_error(location_.describe() + ": no schema version");
  return q.value().value(0).toInt();
}

Result<Database> Database::open(const DatabaseLocation& location, const OpenOptions& options) {
  const std::string where = location.describe();
  const int target = options.target_version < 0 ? latest_schema_version() : options.target_version;
  Database db(location, next_connection_name(), options.read_only);
  const QString name = detail::qs(db.connection_name_);

  if (location.backend == Backend::kSqlite) {
    const std::string& path = location.sqlite_path;
    if (path.empty())
      return make_error("no database path given");
    struct stat st {};
    const bool exists = ::stat(path.c_str(), &st) == 0;
    if (!exists) {
      if (!options.create_if_missing || options.read_only) {
        return make_error("no database at " + path);
      }
      if (Status s = create_owner_only_file(path); !s)
        return make_error(s.error());
    } else {
      if (Status s = detail::probe_sqlite_file(path); !s)
        return make_error(s.error());
      if (!options.read_only) {
        if (Status s = check_writable(path); !s)
          return make_error(s.error());
      }
    }
    QSqlDatabase c = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
    c.setDatabaseName(detail::qs(path));
    if (options.read_only)
      c.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY"));
    if (!c.open())
      return make_error(where + ": cannot open: " + detail::str(c.lastError().text()));
    // Read the version before anything writes: a newer file is refused untouched.
    {
      QSqlQuery probe(c);
      if (!probe.exec(QStringLiteral("SELECT count(*) FROM sqlite_master")) || !probe.next()) {
        return make_error(where +
                          ": not a readable database: " + detail::str(probe.lastError().text()));
      }
    }
    auto version = db.schema_version();
    if (!version)
      return make_error(version.error());
    if (version.value() > latest_schema_version()) {
      return make_error(where + ": written by a newer EgoReach (schema version " +
                        std::to_string(version.value()) + ", this build knows up to " +
                        std::to_string(latest_schema_version()) +
                        "); refusing to open it so that nothing is lost");
    }
    if (!options.read_only) {
      for (const std::string& sql : db.dialect_.connection_setup(options.busy_timeout_ms)) {
        QSqlQuery q(c);
        if (!q.exec(detail::qs(sql))) {
          return make_error(where + ": " + sql + ": " + detail::str(q.lastError().text()));
        }
        if (sql.find("journal_mode") != std::string::npos &&
            (!q.next() || q.value(0).toString() != QStringLiteral("wal"))) {
          return make_error(where + ": cannot switch to WAL journal mode");
        }
      }
    } else {
      QSqlQuery q(c);
      q.exec(QStringLiteral("PRAGMA busy_timeout = ") + QString::number(options.busy_timeout_ms));
    }
  } else {
    auto info = parse_pg_conninfo(location.pg_conninfo);
    if (!info)
      return make_error(info.error());
    QSqlDatabase c = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), name);
    c.setHostName(detail::qs(info.value().host));
    c.setPort(info.value().port);
    c.setUserName(detail::qs(info.value().user));
    c.setPassword(detail::qs(info.value().password));
    c.setDatabaseName(detail::qs(info.value().dbname));
    if (!c.open()) {
      return make_error(where + ": cannot connect: " + detail::str(c.lastError().text()));
    }
    if (options.read_only) {
      QSqlQuery q(c);
      q.exec(QStringLiteral("SET default_transaction_read_only = on"));
    }
  }

  if (!options.read_only && options.migrate) {
    if (Status s = migrate(db, target); !s)
      return make_error(s.error());
  }
  if (!options.read_only) {
    auto version = db.schema_version();
    if (!version)
      return make_error(version.error());
    if (version.value() >= 1) {
      auto recovered = mark_interrupted_sessions(db);
      if (!recovered)
        return make_error(recovered.error());
      db.recovered_sessions_ = std::move(recovered.value());
    }
  }
  return db;
}

}  // namespace egoreach::db
