#include "db_test_support.h"

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <unistd.h>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>

#include "egoreach/db/motion_format.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"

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

std::int64_t insert_old_patient(const Database& db, const std::string& pseudonym) {
  QSqlQuery q(db.connection());
  q.prepare(
      QStringLiteral("INSERT INTO patients (pseudonym, created_at_ms, updated_at_ms) "
                     "VALUES (?, 1, 1) RETURNING id"));
  q.addBindValue(QString::fromStdString(pseudonym));
  if (!q.exec() || !q.next())
    qFatal("old patient row: %s", qPrintable(q.lastError().text()));
  return q.value(0).toLongLong();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::string file_digest(const std::string& path) {
  QFile f(QString::fromStdString(path));
  if (!f.exists())
    return "absent";
  if (!f.open(QIODevice::ReadOnly))
    return "unreadable";
  QCryptographicHash hash(QCryptographicHash::Sha256);
  hash.addData(&f);
  return hash.result().toHex().toStdString();
}

std::map<std::string, std::string> database_digests(const std::string& path) {
  std::map<std::string, std::string> out;
  for (const char* suffix : {"", "-wal", "-shm"})
    out[path + suffix] = file_digest(path + suffix);
  return out;
}

std::vector<std::string> folder_listing(const std::string& dir) {
  std::vector<std::string> out;
  for (const QString& name :
       QDir(QString::fromStdString(dir))
           .entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden | QDir::System,
                      QDir::Name)) {
    out.push_back(name.toStdString());
  }
  return out;
}

std::vector<std::int64_t> seed_clinic(const Database& db, int patients, int trials) {
  std::vector<std::int64_t> ids;
  PatientRepository patient_repo(db);
  SessionRepository sessions(db);
  TrialRepository trial_repo(db);
  // A database left at a version before the patients' records has none of their columns.
  const bool old_patients = db.schema_version().value() < kPatientRecordVersion;
  for (int p = 0; p < patients; ++p) {
    const std::string pseudonym = "S" + std::to_string(100 + p);
    const std::int64_t pid =
        old_patients ? insert_old_patient(db, pseudonym)
                     : patient_repo.create(therapist(), patient_named(pseudonym)).value();
    auto running = sessions.start(therapist(), pid, std::nullopt, "reaching", 1000000).value();
    for (int k = 0; k < trials; ++k) {
      TrialRecord t;
      t.session_id = running.id;
      t.trial_index = k;
      t.started_at_ms = 1000000 + k * 5000;
      t.ended_at_ms = t.started_at_ms + 1500;
      t.target_pos_world_m = {0.1 * k, 1.2, 0.3};
      t.gain_db = 1.5;
      t.success = k % 2 == 0;
      std::string details = "{\"patient\": " + std::to_string(p) + ", \"samples\": [";
      for (int i = 0; i < 1000; ++i)
        details += (i > 0 ? ", " : "") + std::to_string(k * 1000 + i) + ".125";
      t.details_json = details + "]}";
      // Positions that do not repeat (a linear congruential sequence), so that even a
      // compressed recording spans pages.
      std::uint32_t x = static_cast<std::uint32_t>(1 + p * 1000 + k);
      MotionEncoder encoder(20);
      std::vector<JointSample> joints(20);
      for (int f = 0; f < 90; ++f) {
        for (JointSample& joint : joints) {
          for (int axis = 0; axis < 3; ++axis) {
            x = x * 1664525u + 1013904223u;
            joint.position_world_m[axis] = static_cast<float>(x >> 8) / 16777216.0f;
          }
        }
        encoder.add(f / 90.0, joints);
      }
      MotionBlob blob;
      blob.joint_count = 20;
      blob.frame_count = static_cast<int>(encoder.frame_count());
      blob.bytes = encoder.take();
      ids.push_back(trial_repo.commit(therapist(), t, blob).value());
    }
    (void)sessions.finish(therapist(), running, SessionStatus::kCompleted, 2000000);
  }
  return ids;
}

OpenOptions read_only_options() {
  OpenOptions o;
  o.read_only = true;
  o.accept_older_schema = true;
  o.record_damage = false;
  return o;
}

bool with_plain_reader(const std::string& path, const std::function<void(QSqlDatabase&)>& use) {
  static std::atomic<int> counter{0};
  const QString name = QStringLiteral("egoreach-test-reader-%1").arg(counter.fetch_add(1));
  bool opened = false;
  {
    QSqlDatabase c = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
    c.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY;QSQLITE_OPEN_URI"));
    c.setDatabaseName(
        QStringLiteral("file:%1?mode=ro&immutable=1").arg(QString::fromStdString(path)));
    opened = c.open();
    if (opened)
      use(c);
    c.close();
  }
  QSqlDatabase::removeDatabase(name);
  return opened;
}

std::vector<ContentPage> content_pages(const std::string& path) {
  std::vector<ContentPage> pages;
  with_plain_reader(path, [&](QSqlDatabase& c) {
    QSqlQuery size(c);
    const int page_size =
        size.exec(QStringLiteral("PRAGMA page_size")) && size.next() ? size.value(0).toInt() : 0;
    QSqlQuery q(c);
    q.exec(
        QStringLiteral("SELECT pageno, payload, name FROM dbstat WHERE name IN "
                       "('motion_recordings', 'trials') AND pagetype = 'overflow'"));
    while (q.next()) {
      pages.push_back({q.value(0).toLongLong(), q.value(1).toInt(), page_size,
                       q.value(2).toString().toStdString()});
    }
  });
  return pages;
}

void damage_content(const std::string& path, const ContentPage& page, std::mt19937& rng,
                    int max_bytes) {
  const int length = 1 + static_cast<int>(rng() % static_cast<unsigned>(max_bytes));
  const int offset =
      4 + static_cast<int>(rng() % static_cast<unsigned>(std::max(1, page.payload - length)));
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  for (int i = 0; i < length; ++i) {
    const std::streamoff at = (page.number - 1) * page.page_size + offset + i;
    f.seekg(at);
    const int old = f.get();
    f.seekp(at);
    f.put(static_cast<char>(old ^ (1 + static_cast<int>(rng() % 255))));
  }
}

std::string copy_with_pending_log(const std::string& source, const std::string& dest,
                                  const std::vector<std::string>& pseudonyms) {
  static std::atomic<int> counter{0};
  const QString name = QStringLiteral("egoreach-test-log-%1").arg(counter.fetch_add(1));
  std::string error;
  {
    QSqlDatabase c = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
    c.setDatabaseName(QString::fromStdString(source));
    if (!c.open())
      return c.lastError().text().toStdString();
    QSqlQuery q(c);
    if (!q.exec(QStringLiteral("PRAGMA wal_autocheckpoint = 0")))
      error = q.lastError().text().toStdString();
    for (const std::string& pseudonym : pseudonyms) {
      if (error.empty() &&
          !q.exec(QStringLiteral("INSERT INTO patients (pseudonym, created_at_ms, updated_at_ms) "
                                 "VALUES ('%1', 0, 0)")
                      .arg(QString::fromStdString(pseudonym)))) {
        error = q.lastError().text().toStdString();
      }
    }
    for (const char* suffix : {"", "-wal", "-shm"}) {
      const QString to = QString::fromStdString(dest + suffix);
      QFile::remove(to);
      if (error.empty() && !QFile::copy(QString::fromStdString(source + suffix), to))
        error = "cannot copy " + source + suffix;
    }
    c.close();
  }
  QSqlDatabase::removeDatabase(name);
  return error;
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
