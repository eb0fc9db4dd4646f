#include "settings/dashboard_settings.h"

#include <QSettings>

namespace egoreach::ui {

DashboardSettings DashboardSettings::load() {
  QSettings store(QStringLiteral("EgoReach"), QStringLiteral("dashboard"));
  DashboardSettings s;
  s.language = store.value(QStringLiteral("language")).toString();
  s.idle_lock_minutes =
      store.value(QStringLiteral("idle_lock_minutes"), kDefaultIdleLockMinutes).toInt();
  s.database_backend =
      store.value(QStringLiteral("database/backend"), QStringLiteral("sqlite")).toString();
  s.sqlite_path = store.value(QStringLiteral("database/sqlite_path")).toString();
  s.pg_conninfo = store.value(QStringLiteral("database/pg_conninfo")).toString();
  return s;
}

void DashboardSettings::save() const {
  QSettings store(QStringLiteral("EgoReach"), QStringLiteral("dashboard"));
  store.setValue(QStringLiteral("language"), language);
  store.setValue(QStringLiteral("idle_lock_minutes"), idle_lock_minutes);
  store.setValue(QStringLiteral("database/backend"), database_backend);
  store.setValue(QStringLiteral("database/sqlite_path"), sqlite_path);
  store.setValue(QStringLiteral("database/pg_conninfo"), pg_conninfo);
}

db::DatabaseLocation DashboardSettings::database_location() const {
  if (database_backend == QStringLiteral("postgresql") && !pg_conninfo.isEmpty())
    return db::DatabaseLocation::postgres(pg_conninfo.toStdString());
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
