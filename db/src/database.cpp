#include "egoreach/db/database.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <QSqlDriver>
#include <QSqlError>
#include <QSqlQuery>
#include <QUrl>

#include "damage_record.h"
#include "database_file_probe.h"
#include "egoreach/db/schema.h"
#include "egoreach/db/sessions.h"
#include "sql.h"
#include "sqlite_private_view.h"
#include "wal_file.h"

namespace egoreach::db {

namespace {

std::string next_connection_name() {
  static std::atomic<int> counter{0};
  return "egoreach-db-" + std::to_string(counter.fetch_add(1));
}

// The SQLite files this process has open through a Database (device, inode).
class OpenFiles {
 public:
  bool contains(const FileKey& key) {
    std::lock_guard lock(mutex_);
    return counts_.count(key) > 0;
  }
  void add(const FileKey& key) {
    std::lock_guard lock(mutex_);
    ++counts_[key];
  }
  void remove(const FileKey& key) {
    std::lock_guard lock(mutex_);
    if (auto it = counts_.find(key); it != counts_.end() && --it->second == 0)
      counts_.erase(it);
  }

 private:
  std::mutex mutex_;
  std::map<FileKey, int> counts_;
};

OpenFiles& open_files() {
  static OpenFiles files;
  return files;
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

// An SQLite URI for `path` with the given query ("mode=ro&immutable=1").
QString sqlite_uri(const std::string& path, const std::string& query) {
  const std::string absolute = std::filesystem::absolute(path).lexically_normal().string();
  return QUrl::fromLocalFile(detail::qs(absolute)).toString(QUrl::FullyEncoded) +
         QStringLiteral("?") + detail::qs(query);
}

QString connection_target(const std::string& path, ReadMode mode) {
  switch (mode) {
    case ReadMode::kShared:
      return sqlite_uri(path, "mode=ro");
    case ReadMode::kImmutable:
      return sqlite_uri(path, "mode=ro&immutable=1");
    case ReadMode::kPrivateView:
      return sqlite_uri(path, std::string("mode=ro&vfs=") + detail::private_view_vfs());
    case ReadMode::kReadWrite:
    case ReadMode::kServer:
      break;
  }
  return detail::qs(path);
}

// Whether the log next to a database no connection uses is that database's: replayed in a
// private view (nothing written), the result must be a sound EgoReach database. A log
// from another database, or one replayed over another version of this one, gives pages
// that do not fit together.
Status check_orphan_log(const std::string& path) {
  static std::atomic<int> counter{0};
  const QString name = QStringLiteral("egoreach-log-check-%1").arg(counter.fetch_add(1));
  std::vector<std::string> problems;
  {
    QSqlDatabase c = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
    c.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY;QSQLITE_OPEN_URI"));
    c.setDatabaseName(connection_target(path, ReadMode::kPrivateView));
    if (!c.open()) {
      problems.push_back(detail::str(c.lastError().text()));
    } else {
      QSqlQuery q(c);
      if (!q.exec(QStringLiteral("PRAGMA integrity_check(20)")))
        problems.push_back(detail::str(q.lastError().text()));
      while (q.isActive() && q.next()) {
        // The first row is a heading when the check lists findings.
        for (const QString& line : q.value(0).toString().split(QLatin1Char('\n'))) {
          if (line != QStringLiteral("ok") && !line.startsWith(QStringLiteral("***")))
            problems.push_back(detail::str(line));
        }
      }
      if (q.lastError().isValid())
        problems.push_back(detail::str(q.lastError().text()));
    }
    c.close();
  }
  QSqlDatabase::removeDatabase(name);
  if (problems.empty())
    return {};
  return make_error(path + "-wal: refusing the write-ahead log next to " + path +
                    ": it does not belong to this database (or is damaged): read with it, the "
                    "database is malformed (" +
                    problems.front() + (problems.size() > 1 ? ", ..." : "") +
                    "); nothing was changed: move the -wal file away if it is not this "
                    "database's");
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
      read_mode_(other.read_mode_),
      records_damage_(other.records_damage_),
      file_stamp_(other.file_stamp_),
      wal_stamp_(other.wal_stamp_),
      recovered_sessions_(std::move(other.recovered_sessions_)),
      damage_record_(std::move(other.damage_record_)),
      damage_(std::move(other.damage_)),
      open_file_(std::exchange(other.open_file_, std::nullopt)) {
  other.connection_name_.clear();
}

Database& Database::operator=(Database&& other) noexcept {
  if (this != &other) {
    close();
    location_ = std::move(other.location_);
    dialect_ = other.dialect_;
    connection_name_ = std::move(other.connection_name_);
    read_only_ = other.read_only_;
    read_mode_ = other.read_mode_;
    records_damage_ = other.records_damage_;
    file_stamp_ = other.file_stamp_;
    wal_stamp_ = other.wal_stamp_;
    recovered_sessions_ = std::move(other.recovered_sessions_);
    damage_record_ = std::move(other.damage_record_);
    damage_ = std::move(other.damage_);
    open_file_ = std::exchange(other.open_file_, std::nullopt);
    other.connection_name_.clear();
  }
  return *this;
}

Database::~Database() {
  close();
}

void Database::close() {
  if (open_file_) {
    open_files().remove(*open_file_);
    open_file_.reset();
  }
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
  const std::string where = location_.describe() + ": schema version";
  if (const std::string exists = dialect_.version_store_exists(); !exists.empty()) {
    auto q = detail::run(*this, exists, {}, where);
    if (!q)
      return make_error(q.error());
    if (!q.value().next() || q.value().value(0).toLongLong() == 0)
      return 0;  // no version store: nothing was ever migrated
  }
  auto q = detail::run(*this, dialect_.read_version(), {}, where);
  if (!q)
    return make_error(q.error());
  if (!q.value().next())
    return make_error(location_.describe() + ": no schema version");
  return q.value().value(0).toInt();
}

Database::FileStamp Database::stamp(const std::string& path) {
  FileStamp s;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return s;
  s.exists = true;
  s.inode = static_cast<std::uint64_t>(st.st_ino);
  s.size = static_cast<std::uint64_t>(st.st_size);
  s.mtime_ns = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
  return s;
}

Status Database::check_unchanged() const {
  if (read_mode_ != ReadMode::kImmutable && read_mode_ != ReadMode::kPrivateView)
    return {};
  const std::string& path = location_.sqlite_path;
  const FileStamp file = stamp(path);
  const FileStamp wal = stamp(path + "-wal");
  const bool same_file = file.exists && file.inode == file_stamp_.inode &&
                         file.size == file_stamp_.size && file.mtime_ns == file_stamp_.mtime_ns;
  // Without a log, a -wal that appears is a writer starting: its commits stay in its log
  // and leave the file read here as it was, so only a log that was read must not move.
  const bool same_wal = read_mode_ == ReadMode::kImmutable ||
                        (wal.exists && wal.inode == wal_stamp_.inode &&
                         wal.size == wal_stamp_.size && wal.mtime_ns == wal_stamp_.mtime_ns);
  if (same_file && same_wal)
    return {};
  return make_error(path +
                    ": another process changed the database while it was being read; "
                    "run the command again");
}

void Database::note_damage(const std::string& finding, bool record) const {
  if (damage_.empty())
    damage_ = finding;
  if (record && records_damage_) {
    (void)detail::append_damage_record(location_.sqlite_path, {finding});
  }
}

Status Database::connect_sqlite(const Database& db) {
  const std::string where = db.location_.describe();
  QSqlDatabase c =
      QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), detail::qs(db.connection_name_));
  c.setDatabaseName(connection_target(db.location_.sqlite_path, db.read_mode_));
  if (db.read_only_)
    c.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY;QSQLITE_OPEN_URI"));
  if (!c.open())
    return make_error(where + ": cannot open: " + detail::str(c.lastError().text()));
  // Read the schema before anything writes: a file that is not a database is refused
  // untouched.
  QSqlQuery probe(c);
  if (!probe.exec(QStringLiteral("SELECT count(*) FROM sqlite_master")) || !probe.next()) {
    return make_error(where +
                      ": not a readable database: " + detail::str(probe.lastError().text()));
  }
  return {};
}

Result<Database> Database::open(const DatabaseLocation& location, const OpenOptions& options) {
  const std::string where = location.describe();
  const int target = options.target_version < 0 ? latest_schema_version() : options.target_version;
  Database db(location, next_connection_name(), options.read_only);
  const QString name = detail::qs(db.connection_name_);
  const bool may_initialise = options.create_if_missing && !options.read_only;

  if (location.backend == Backend::kSqlite) {
    const std::string& path = location.sqlite_path;
    if (path.empty())
      return make_error("no database path given");
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
      if (!options.create_if_missing || options.read_only)
        return make_error("no database at " + path);
      if (Status s = create_owner_only_file(path); !s)
        return make_error(s.error());
    } else {
      const FileKey key{static_cast<std::uint64_t>(st.st_dev),
                        static_cast<std::uint64_t>(st.st_ino)};
      // A file another Database of this process has open was examined by that open, and
      // is in use; reading it here would close a descriptor of it, which drops every
      // POSIX lock the process holds on it, SQLite's included.
      const bool open_here = open_files().contains(key);
      bool in_use = open_here;
      bool replayable = false;
      bool empty = false;
      if (!open_here) {
        auto header = detail::probe_sqlite_file(path);
        if (!header)
          return make_error(header.error());
        empty = header.value().empty;
        if (empty && !may_initialise)
          return make_error(path + ": an empty file (0 bytes), not an EgoReach database");
        if (!empty) {
          // The log first: a connection would replay it into the file it opens.
          auto wal = detail::inspect_wal(path, header.value().page_size);
          if (!wal)
            return make_error(wal.error());
          in_use = detail::sqlite_file_in_use(path);
          replayable = wal.value().committed_frames > 0;
          if (replayable && !in_use) {
            if (Status s = check_orphan_log(path); !s)
              return make_error(s.error());
          }
        }
      }
      const ReadMode view = in_use       ? ReadMode::kShared
                            : replayable ? ReadMode::kPrivateView
                                         : ReadMode::kImmutable;
      if (options.read_only) {
        db.read_mode_ = view;
        db.file_stamp_ = stamp(path);
        db.wal_stamp_ = stamp(path + "-wal");
      } else if (Status s = check_writable(path); !s) {
        return make_error(s.error());
      } else if (!open_here && !empty) {
        // Whose file it is, asked on a connection that cannot write: a read-write one could
        // replay a log or roll back a journal into a file that is not EgoReach's.
        Database probe(location, next_connection_name(), true);
        probe.read_mode_ = view;
        if (Status c = connect_sqlite(probe); !c)
          return make_error(c.error());
        if (Status c = check_egoreach_schema(probe, may_initialise); !c)
          return make_error(c.error());
      }
      db.damage_record_ = detail::read_damage_record(path);
      if (db.damage_record_ && !options.read_only && options.refuse_if_damaged) {
        return make_error(path + ": recorded as damaged (" + detail::damage_record_path(path) +
                          "): refusing to write to it; restore it from a backup (the record "
                          "lists what was found)");
      }
    }
    if (Status s = connect_sqlite(db); !s)
      return make_error(s.error());
    if (Status s = check_egoreach_schema(db, may_initialise); !s)
      return make_error(s.error());
    // Only once the file is known to be an EgoReach database may damage be recorded
    // beside it.
    db.records_damage_ = options.record_damage;
    QSqlDatabase c = db.connection();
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
    struct stat opened {};
    if (::stat(path.c_str(), &opened) == 0) {
      db.open_file_ = FileKey{static_cast<std::uint64_t>(opened.st_dev),
                              static_cast<std::uint64_t>(opened.st_ino)};
      open_files().add(*db.open_file_);
    }
  } else {
    db.read_mode_ = ReadMode::kServer;
    auto info = parse_pg_conninfo(location.pg_conninfo);
    if (!info)
      return make_error(info.error());
    QSqlDatabase c = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), name);
    c.setHostName(detail::qs(info.value().host));
    c.setPort(info.value().port);
    c.setUserName(detail::qs(info.value().user));
    c.setPassword(
        detail::qs(location.pg_password.empty() ? info.value().password : location.pg_password));
    c.setDatabaseName(detail::qs(info.value().dbname));
    if (!c.open()) {
      return make_error(where + ": cannot connect: " + detail::str(c.lastError().text()));
    }
    if (options.read_only) {
      if (Status s = detail::run_plain(db, "SET default_transaction_read_only = on",
                                       where + ": read-only");
          !s) {
        return make_error(s.error());
      }
    }
    if (Status s = check_egoreach_schema(db, may_initialise); !s)
      return make_error(s.error());
  }

  if (options.read_only && !options.accept_older_schema) {
    // The repositories read the latest schema's columns; an older database read as if it
    // were current would fail on a missing column, or show a half record.
    auto version = db.schema_version();
    if (!version)
      return make_error(version.error());
    if (version.value() < latest_schema_version()) {
      return make_error(where + ": schema version " + std::to_string(version.value()) +
                        ", older than this build's " + std::to_string(latest_schema_version()) +
                        ": it must be migrated before it is read; open it read-write once "
                        "(the dashboard, or egoreach-cli db init --db " +
                        where + ", which migrates it and keeps every row)");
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
