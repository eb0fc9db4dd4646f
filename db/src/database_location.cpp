#include "egoreach/db/database_location.h"

#include <cstdlib>
#include <optional>

#include <QCoreApplication>
#include <QStandardPaths>

namespace egoreach::db {

DatabaseLocation DatabaseLocation::sqlite(std::string path) {
  DatabaseLocation l;
  l.backend = Backend::kSqlite;
  l.sqlite_path = std::move(path);
  return l;
}

DatabaseLocation DatabaseLocation::postgres(std::string conninfo) {
  DatabaseLocation l;
  l.backend = Backend::kPostgres;
  l.pg_conninfo = std::move(conninfo);
  return l;
}

Result<DatabaseLocation> DatabaseLocation::from_argument(const std::string& text) {
  std::optional<std::string> address;
  for (const char* scheme : {"postgresql://", "postgres://"}) {
    if (text.starts_with(scheme))
      address = text.substr(std::string(scheme).size());
  }
  if (!address)
    return sqlite(text);
  const std::string& rest = *address;
  const auto bad = [&](const std::string& why) {
    return make_error("--db " + text + ": " + why +
                      " (expected postgresql://user@host:port/database)");
  };
  PgConnectionInfo info;
  const std::size_t slash = rest.find('/');
  if (slash == std::string::npos || slash + 1 == rest.size())
    return bad("no database name");
  info.dbname = rest.substr(slash + 1);
  std::string server = rest.substr(0, slash);
  if (const std::size_t at = server.rfind('@'); at != std::string::npos) {
    info.user = server.substr(0, at);
    server = server.substr(at + 1);
    // Not repeated in the message: an error must not log a password.
    if (info.user.find(':') != std::string::npos)
      return make_error(
          "--db postgresql://...: a password in the address would show in the "
          "process list; give it in PGPASSWORD or the password file (~/.pgpass)");
  }
  if (const std::size_t colon = server.rfind(':'); colon != std::string::npos) {
    const std::string port = server.substr(colon + 1);
    char* tail = nullptr;
    const long p = std::strtol(port.c_str(), &tail, 10);
    if (port.empty() || *tail != '\0' || p <= 0 || p > 65535)
      return bad("port '" + port + "' is not a port (1-65535)");
    info.port = static_cast<int>(p);
    server = server.substr(0, colon);
  }
  info.host = server;
  for (const std::string* part : {&info.host, &info.user, &info.dbname}) {
    if (part->find_first_of(" \t;=/?") != std::string::npos)
      return bad("'" + *part + "' holds a character a name cannot have");
  }
  if (info.host.empty())
    return bad("no host");
  return postgres(pg_conninfo_of(info));
}

std::string pg_conninfo_of(const PgConnectionInfo& info) {
  std::string out = "host=" + info.host + ";port=" + std::to_string(info.port);
  if (!info.user.empty())
    out += ";user=" + info.user;
  return out + ";dbname=" + info.dbname;
}

std::string DatabaseLocation::describe() const {
  if (backend == Backend::kSqlite)
    return sqlite_path;
  const auto info = parse_pg_conninfo(pg_conninfo);
  if (!info)
    return "postgresql (" + info.error() + ")";
  const PgConnectionInfo& i = info.value();
  return "postgresql://" + i.user + "@" + i.host + ":" + std::to_string(i.port) + "/" + i.dbname;
}

Result<PgConnectionInfo> parse_pg_conninfo(const std::string& conninfo) {
  PgConnectionInfo info;
  std::size_t start = 0;
  while (start < conninfo.size()) {
    std::size_t end = conninfo.find(';', start);
    if (end == std::string::npos)
      end = conninfo.size();
    const std::string item = conninfo.substr(start, end - start);
    start = end + 1;
    if (item.empty())
      continue;
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) {
      return make_error("PostgreSQL connection string: '" + item + "' is not key=value");
    }
    const std::string key = item.substr(0, eq);
    const std::string value = item.substr(eq + 1);
    if (key == "host") {
      info.host = value;
    } else if (key == "port") {
      char* tail = nullptr;
      const long port = std::strtol(value.c_str(), &tail, 10);
      if (value.empty() || *tail != '\0' || port <= 0 || port > 65535) {
        return make_error("PostgreSQL connection string: port '" + value + "' is not a port");
      }
      info.port = static_cast<int>(port);
    } else if (key == "user") {
      info.user = value;
    } else if (key == "dbname") {
      info.dbname = value;
    } else if (key == "password") {
      info.password = value;
    } else {
      return make_error("PostgreSQL connection string: unknown key '" + key +
                        "' (expected host, port, user, dbname, password)");
    }
  }
  if (info.host.empty() || info.dbname.empty()) {
    return make_error("PostgreSQL connection string '" + conninfo + "' needs host and dbname");
  }
  return info;
}

std::string default_database_path() {
  if (const char* env = std::getenv("EGOREACH_DB"); env != nullptr && *env != '\0')
    return env;
  if (QCoreApplication::applicationName().isEmpty() || QCoreApplication::instance() == nullptr) {
    QCoreApplication::setApplicationName(QStringLiteral("EgoReach"));
  }
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  return (dir + QStringLiteral("/egoreach.sqlite")).toStdString();
}

}  // namespace egoreach::db
