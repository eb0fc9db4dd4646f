#pragma once
// The dashboard's preferences, kept in QSettings: the language (empty: the system's), the
// idle time before the screen locks, and where the clinical database lives. A PostgreSQL
// server is kept as its host, port, database and user, never with a password (the
// password comes from libpq's password file or PGPASSWORD, or is typed for one run).

#include <QString>

#include "egoreach/db/database_location.h"

namespace egoreach::ui {

inline constexpr int kDefaultIdleLockMinutes = 10;
inline constexpr int kDefaultPostgresPort = 5432;

// What reading the settings of an older version changed, for the administrator.
enum class SettingsNotice {
  kNone,
  kPasswordRemoved,  // the stored connection line held a password: removed, fields kept
  kLineUnreadable,   // the stored connection line could not be read: removed
};

struct DashboardSettings {
  QString language;                                     // "", "en", "fr", "de", "it"
  int idle_lock_minutes = kDefaultIdleLockMinutes;      // 0: never
  QString database_backend = QStringLiteral("sqlite");  // sqlite, postgresql
  QString sqlite_path;                                  // empty: the default file
  QString pg_host;
  int pg_port = kDefaultPostgresPort;
  QString pg_database;
  QString pg_user;
  // Shown on the administration page until the location is saved again.
  SettingsNotice notice = SettingsNotice::kNone;

  // Reads the settings; the single connection line of older versions
  // ("host=H;port=P;user=U;dbname=D[;password=W]") is read into the fields and removed
  // from the store at once, so that a password in it is kept no longer.
  static DashboardSettings load();
  void save() const;
  // The database to open: the settings' one, or the default file in the user's data folder.
  db::DatabaseLocation database_location() const;
};

// The languages the dashboard is translated into: (code, name in that language).
QList<std::pair<QString, QString>> dashboard_languages();

}  // namespace egoreach::ui
