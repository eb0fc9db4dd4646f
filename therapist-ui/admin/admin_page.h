#pragma once
// Administration (administrators only; the data layer refuses everyone else): accounts
// and roles, the audit log filtered by user, patient and dates, backup, restore and check
// of the database file (in a worker thread behind a progress dialog), and where the
// database lives.

#include <QWidget>

#include "common/dashboard_context.h"
#include "common/form_errors.h"
#include "egoreach/core/result.h"
#include "egoreach/db/password_hasher.h"

class QCheckBox;
class QComboBox;
class QDateEdit;
class QLabel;
class QLineEdit;
class QStandardItemModel;
class QTableView;
class QTabWidget;

namespace egoreach::ui {

class AuditLogModel;
class AuditFilterModel;
class DatabaseLocationForm;

class AdminPage : public QWidget {
  Q_OBJECT

 public:
  AdminPage(const DashboardContext& context, db::PasswordCost cost, QWidget* parent = nullptr);

  void reload();
  bool create_account(const QString& username, const QString& display_name,
                      const QString& role_code, const QString& password,
                      std::optional<std::int64_t> kiosk_patient);
  const FormErrors& account_errors() const { return account_errors_; }
  QStandardItemModel* accounts() const { return accounts_; }
  AuditFilterModel* audit() const { return audit_filter_; }
  void filter_audit(const QString& actor, std::optional<std::int64_t> patient_id,
                    std::optional<std::int64_t> from_ms, std::optional<std::int64_t> to_ms);

  // What the maintenance buttons run (SQLite files only).
  Status backup_to(const QString& path);
  Status check_now(QString* report);
  QString maintenance_text() const;
  DatabaseLocationForm* location_form() const { return location_form_; }

 signals:
  // Confirmed by the administrator: replace the database's content by the backup at `path`.
  // The database must be closed first (a database in use is never replaced), so the
  // application does it (restore_into_closed_database).
  void restore_requested(const QString& path);

 private:
  QWidget* build_accounts_tab();
  QWidget* build_audit_tab();
  QWidget* build_maintenance_tab();
  void apply_audit_filter();

  const DashboardContext& context_;
  db::PasswordCost cost_;
  QTabWidget* tabs_ = nullptr;
  QStandardItemModel* accounts_ = nullptr;
  QTableView* accounts_view_ = nullptr;
  FormErrors account_errors_;
  QLineEdit* new_username_ = nullptr;
  QLineEdit* new_display_name_ = nullptr;
  QComboBox* new_role_ = nullptr;
  QLineEdit* new_password_ = nullptr;
  QComboBox* new_patient_ = nullptr;
  QLabel* account_problem_ = nullptr;
  AuditLogModel* audit_ = nullptr;
  AuditFilterModel* audit_filter_ = nullptr;
  QLineEdit* audit_actor_ = nullptr;
  QLineEdit* audit_patient_ = nullptr;
  QCheckBox* audit_use_dates_ = nullptr;
  QDateEdit* audit_from_ = nullptr;
  QDateEdit* audit_to_ = nullptr;
  QLabel* maintenance_ = nullptr;
  DatabaseLocationForm* location_form_ = nullptr;
};

}  // namespace egoreach::ui
