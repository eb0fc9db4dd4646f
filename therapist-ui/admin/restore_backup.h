#pragma once
// Restoring a backup over the clinic's database file. The data layer never replaces a
// database that is open (by this dashboard, another one or a game), so the dashboard closes
// its own connection first, restores behind a progress dialog, then opens the file again.

#include <QString>

#include "egoreach/core/result.h"

class QWidget;

namespace egoreach::ui {

// Replaces the content of `database_path` by the backup at `backup_path` (db/maintenance.h:
// checked, migrated, the replaced database kept beside it). Gives where the replaced
// database was kept (empty when there was none). Nothing may hold the database open.
Result<QString> restore_backup(QWidget* parent, const QString& backup_path,
                               const QString& database_path);

}  // namespace egoreach::ui
