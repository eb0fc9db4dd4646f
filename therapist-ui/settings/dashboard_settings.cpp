#include "settings/dashboard_settings.h"

#include <QSettings>

namespace egoreach::ui {

namespace {

const QString kLegacyConninfo = QStringLiteral("database/pg_conninfo");

void write_location(QSettings& store, const DashboardSettings& s) {
  store.setValue(QStringLiteral("database/backend"), s.database_backend);
  store.setValue(QStringLiteral("database/sqlite_path"), s.sqlite_path);
  store.setValue(QStringLiteral("database/pg_host"), s.pg_host);
  store.setValue(QStringLiteral("database/pg_port"), s.pg_port);
  store.setValue(QStringLiteral("database/pg_database"), s.pg_database);
  store.setValue(QStringLiteral("database/pg_user"), s.pg_user);
  store.setValue(QStringLiteral("database/notice"), static_cast<int>(s.notice));
}

// The older single line, read into the fields; removed from the store.
void migrate_connection_line(QSettings& store, DashboardSettings& s) {
  const QString line = store.value(kLegacyConninfo).toString();
  store.remove(kLegacyConninfo);
  if (line.isEmpty())
    return;
  auto info = db::parse_pg_conninfo(line.toStdString());
  if (!info) {
    s.notice = SettingsNotice::kLineUnreadable;
  } else {
    s.pg_host = QString::fromStdString(info.value().host);
    s.pg_port = info.value().port;
    s.pg_database = QString::fromStdString(info.value().dbname);
    s.pg_user = QString::fromStdString(info.value().user);
    if (!info.value().password.empty())
      s.notice = SettingsNotice::kPasswordRemoved;
  }
  write_location(store, s);
  store.sync();
}

}  // namespace

DashboardSettings DashboardSettings::load() {
  QSettings store(QStringLiteral("EgoReach"), QStringLiteral("dashboard"));
  DashboardSettings s;
  s.language = store.value(QStringLiteral("language")).toString();
  s.idle_lock_minutes =
      store.value(QStringLiteral("idle_lock_minutes"), kDefaultIdleLockMinutes).toInt();
  s.database_backend =
      store.value(QStringLiteral("database/backend"), QStringLiteral("sqlite")).toString();
  s.sqlite_path = store.value(QStringLiteral("database/sqlite_path")).toString();
  s.pg_host = store.value(QStringLiteral("database/pg_host")).toString();
  s.pg_port = store.value(QStringLiteral("database/pg_port"), kDefaultPostgresPort).toInt();
  s.pg_database = store.value(QStringLiteral("database/pg_database")).toString();
  s.pg_user = store.value(QStringLiteral("database/pg_user")).toString();
  const int notice = store.value(QStringLiteral("database/notice"), 0).toInt();
  if (notice == static_cast<int>(SettingsNotice::kPasswordRemoved) ||
      notice == static_cast<int>(SettingsNotice::kLineUnreadable))
    s.notice = static_cast<SettingsNotice>(notice);
  if (store.contains(kLegacyConninfo))
    migrate_connection_line(store, s);
  return s;
}

void DashboardSettings::save() const {
  QSettings store(QStringLiteral("EgoReach"), QStringLiteral("dashboard"));
  store.setValue(QStringLiteral("language"), language);
  store.setValue(QStringLiteral("idle_lock_minutes"), idle_lock_minutes);
  write_location(store, *this);
}

db::DatabaseLocation DashboardSettings::database_location() const {
  if (database_backend == QStringLiteral("postgresql") && !pg_host.isEmpty() &&
      !pg_database.isEmpty()) {
    db::PgConnectionInfo info;
    info.host = pg_host.toStdString();
    info.port = pg_port;
    info.dbname = pg_database.toStdString();
    info.user = pg_user.toStdString();
    return db::DatabaseLocation::postgres(db::pg_conninfo_of(info));
  }
  return db::DatabaseLocation::sqlite(sqlite_path.isEmpty() ? db::default_database_path()
                                                            : sqlite_path.toStdString());
}

QList<std::pair<QString, QString>> dashboard_languages() {
  // Each language named in itself, so that anyone can find their own.
  return {{QStringLiteral("en"), QStringLiteral("English")},
          {QStringLiteral("fr"), QStringLiteral("Français")},
          {QStringLiteral("de"), QStringLiteral("Deutsch")},
          {QStringLiteral("it"), QStringLiteral("Italiano")}};
}

}  // namespace egoreach::ui
