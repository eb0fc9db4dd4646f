#include "db_test_support.h"

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <unistd.h>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>

namespace egoreach::db::testing {

std::optional<std::string> pg_conninfo() {
  const char* env = std::getenv("EGOREACH_TEST_PGSQL");
  if (env == nullptr || *env == '\0')
    return std::nullopt;
  return std::string(env);
}

namespace {

// Runs one statement on the server's maintenance database.
std::string admin_exec(const std::string& conninfo, const std::string& sql) {
  auto info = parse_pg_conninfo(conninfo);
  if (!info)
    return info.error();
  static std::atomic<int> counter{0};
  const QString name = QStringLiteral("egoreach-test-admin-%1").arg(counter.fetch_add(1));
  std::string error;
  {
    QSqlDatabase c = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), name);
    c.setHostName(QString::fromStdString(info.value().host));
    c.setPort(info.value().port);
    c.setUserName(QString::fromStdString(info.value().user));
    c.setPassword(QString::fromStdString(info.value().password));
    c.setDatabaseName(QString::fromStdString(info.value().dbname));
    if (!c.open()) {
      error = "cannot connect to the PostgreSQL test server: " + c.lastError().text().toStdString();
    } else {
      QSqlQuery q(c);
      if (!q.exec(QString::fromStdString(sql)))
        error = q.lastError().text().toStdString();
    }
    c.close();
  }
  QSqlDatabase::removeDatabase(name);
  return error;
}

}  // namespace

ScratchDatabase::ScratchDatabase(Backend backend) {
  if (backend == Backend::kSqlite) {
    location_ =
        DatabaseLocation::sqlite(dir_.filePath(QStringLiteral("clinic.sqlite")).toStdString());
    return;
  }
  const auto conninfo = pg_conninfo();
  if (!conninfo) {
    error_ =
        "PostgreSQL case skipped: EGOREACH_TEST_PGSQL is not set "
        "(scripts/start-test-postgres.sh starts a test server; CI always sets it)";
    return;
  }
  static std::atomic<int> counter{0};
  pg_name_ =
      "egoreach_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter.fetch_add(1));
  if (std::string e = admin_exec(*conninfo, "CREATE DATABASE " + pg_name_); !e.empty()) {
    error_ = "PostgreSQL test server named by EGOREACH_TEST_PGSQL is not usable: " + e;
    pg_name_.clear();
    return;
  }
  std::string info = *conninfo;
  const std::size_t at = info.find("dbname=");
  if (at != std::string::npos) {
    const std::size_t end = info.find(';', at);
    info.erase(at, end == std::string::npos ? std::string::npos : end - at + 1);
  }
  if (!info.empty() && info.back() != ';')
    info += ';';
  location_ = DatabaseLocation::postgres(info + "dbname=" + pg_name_);
}

ScratchDatabase::~ScratchDatabase() {
  if (!pg_name_.empty()) {
    admin_exec(*pg_conninfo(), "DROP DATABASE IF EXISTS " + pg_name_ + " WITH (FORCE)");
  }
}

PatientData patient_named(const std::string& pseudonym) {
  PatientData d;
  d.pseudonym = pseudonym;
  return d;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

Principal therapist(std::int64_t user_id) {
  Principal p;
  p.user_id = user_id;
  p.username = "test-therapist";
  p.role = Role::kTherapist;
  return p;
}

Principal kiosk(std::int64_t patient_id, std::int64_t user_id) {
  Principal p;
  p.user_id = user_id;
  p.username = "test-kiosk";
  p.role = Role::kPatientKiosk;
  p.patient_id = patient_id;
  return p;
}

}  // namespace egoreach::db::testing
