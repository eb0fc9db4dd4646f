#pragma once
// The dashboard's preferences, kept in QSettings: the language (empty: the system's), the
// idle time before the screen locks, and where the clinical database lives.

#include <QString>

#include "egoreach/db/database_location.h"

namespace egoreach::ui {

inline constexpr int kDefaultIdleLockMinutes = 10;

struct DashboardSettings {
  QString language;                                     // "", "en", "fr", "de", "it"
  int idle_lock_minutes = kDefaultIdleLockMinutes;      // 0: never
  QString database_backend = QStringLiteral("sqlite");  // sqlite, postgresql
  QString sqlite_path;                                  // empty: the default file
  QString pg_conninfo;  // "host=H;port=P;user=U;dbname=D" (no password stored)

  static DashboardSettings load();
  void save() const;
  // The database to open: the settings' one, or the default file in the user's data folder.
  db::DatabaseLocation database_location() const;
};

// The languages the dashboard is translated into: (code, name in that language).
QList<std::pair<QString, QString>> dashboard_languages();

}  // namespace egoreach::ui
