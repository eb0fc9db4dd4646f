#include "admin/restore_backup.h"

#include <memory>

#include <QCoreApplication>

#include "common/background_work.h"
#include "egoreach/db/maintenance.h"

namespace egoreach::ui {

Result<QString> restore_backup(QWidget* parent, const QString& backup_path,
                               const QString& database_path) {
  auto kept = std::make_shared<QString>();
  const std::string backup = backup_path.toStdString();
  const std::string target = database_path.toStdString();
  Status s = run_in_background(
      parent, QCoreApplication::translate("egoreach::ui", "Restoring the database…"),
      [backup, target, kept](const auto& progress) {
        auto report = db::restore_database(backup, target, progress);
        if (!report)
          return Status(Error{report.error()});
        if (report.value().safety_copy)
          *kept = QString::fromStdString(*report.value().safety_copy);
        return Status();
      });
  if (!s)
    return Error{s.error()};
  return *kept;
}

}  // namespace egoreach::ui
