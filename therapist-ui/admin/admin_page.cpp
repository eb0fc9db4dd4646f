#include "admin/admin_page.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QStandardItemModel>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>

#include "admin/audit_log_model.h"
#include "admin/database_location_form.h"
#include "common/background_work.h"
#include "common/display_text.h"
#include "egoreach/db/accounts.h"
#include "egoreach/db/audit_log.h"
#include "egoreach/db/maintenance.h"
#include "egoreach/db/patients.h"

namespace egoreach::ui {

namespace {

QTableView* read_only_table(const QString& name, QAbstractItemModel* model) {
  auto* table = new QTableView;
  table->setAccessibleName(name);
  table->setModel(model);
  table->setTabKeyNavigation(false);  // Tab leaves the table; arrows move inside
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->setSelectionBehavior(QAbstractItemView::SelectRows);
  table->setSelectionMode(QAbstractItemView::SingleSelection);
  table->verticalHeader()->hide();
  table->horizontalHeader()->setStretchLastSection(true);
  return table;
}

}  // namespace

AdminPage::AdminPage(const DashboardContext& context, db::PasswordCost cost, QWidget* parent)
    : QWidget(parent), context_(context), cost_(cost) {
  auto* layout = new QVBoxLayout(this);
  tabs_ = new QTabWidget;
  tabs_->setAccessibleName(tr("Administration"));
  tabs_->addTab(build_accounts_tab(), tr("&Accounts"));
  tabs_->addTab(build_audit_tab(), tr("Audit &log"));
  tabs_->addTab(build_maintenance_tab(), tr("&Database"));
  layout->addWidget(tabs_);
  reload();
}

QWidget* AdminPage::build_accounts_tab() {
  auto* tab = new QWidget;
  auto* layout = new QVBoxLayout(tab);
  accounts_ = new QStandardItemModel(this);
  accounts_view_ = read_only_table(tr("Accounts"), accounts_);
  accounts_view_->setObjectName(QStringLiteral("accounts"));
  layout->addWidget(accounts_view_, 1);
  auto* unlock = new QPushButton(tr("&Unlock the selected account"));
  layout->addWidget(unlock);
  auto* box = new QGroupBox(tr("New account"));
  auto* form = new QFormLayout(box);
  new_username_ = new QLineEdit;
  new_username_->setObjectName(QStringLiteral("new_username"));
  new_display_name_ = new QLineEdit;
  new_role_ = new QComboBox;
  for (const char* code : {"therapist", "administrator", "patient_kiosk"})
    new_role_->addItem(role_text(code), QString::fromLatin1(code));
  new_password_ = new QLineEdit;
  new_password_->setEchoMode(QLineEdit::Password);
  new_patient_ = new QComboBox;
  account_errors_.add_row(form, QStringLiteral("username"), tr("User &name:"), new_username_);
  account_errors_.add_row(form, QStringLiteral("display_name"), tr("&Full name:"),
                          new_display_name_);
  account_errors_.add_row(form, QStringLiteral("role"), tr("&Role:"), new_role_);
  account_errors_.add_row(form, QStringLiteral("password"), tr("&Password:"), new_password_);
  account_errors_.add_row(form, QStringLiteral("patient"), tr("Kiosk's &patient:"), new_patient_);
  auto* create = new QPushButton(tr("&Create the account"));
  form->addRow(create);
  account_problem_ = new QLabel;
  account_problem_->setWordWrap(true);
  form->addRow(account_problem_);
  layout->addWidget(box);
  connect(create, &QPushButton::clicked, this, [this] {
    const QVariant patient = new_patient_->currentData();
    create_account(
        new_username_->text(), new_display_name_->text(), new_role_->currentData().toString(),
        new_password_->text(),
        patient.isValid() ? std::optional<std::int64_t>(patient.toLongLong()) : std::nullopt);
  });
  connect(unlock, &QPushButton::clicked, this, [this] {
    const QModelIndex current = accounts_view_->currentIndex();
    if (!current.isValid())
      return;
    const QString username = accounts_->index(current.row(), 0).data().toString();
    Status s = db::AccountRepository(*context_.database, cost_)
                   .unlock(context_.principal, username.toStdString());
    account_problem_->setText(s ? tr("%1 is unlocked.").arg(username) : qs(s.error()));
    reload();
  });
  return tab;
}

QWidget* AdminPage::build_audit_tab() {
  auto* tab = new QWidget;
  auto* layout = new QVBoxLayout(tab);
  auto* filters = new QFormLayout;
  audit_actor_ = new QLineEdit;
  audit_actor_->setAccessibleName(tr("Filter by user"));
  audit_patient_ = new QLineEdit;
  audit_patient_->setAccessibleName(tr("Filter by patient number"));
  audit_use_dates_ = new QCheckBox(tr("Only between these &dates"));
  audit_from_ = new QDateEdit(QDate::currentDate().addMonths(-1));
  audit_from_->setAccessibleName(tr("From"));
  audit_from_->setCalendarPopup(true);
  audit_to_ = new QDateEdit(QDate::currentDate());
  audit_to_->setAccessibleName(tr("To (inclusive)"));
  audit_to_->setCalendarPopup(true);
  filters->addRow(tr("&User:"), audit_actor_);
  filters->addRow(tr("&Patient number:"), audit_patient_);
  filters->addRow(audit_use_dates_);
  auto* dates = new QHBoxLayout;
  dates->addWidget(audit_from_);
  dates->addWidget(audit_to_);
  filters->addRow(tr("From / to:"), dates);
  layout->addLayout(filters);
  audit_ = new AuditLogModel(this);
  audit_filter_ = new AuditFilterModel(this);
  audit_filter_->setSourceModel(audit_);
  auto* table = read_only_table(tr("Audit log"), audit_filter_);
  table->setObjectName(QStringLiteral("audit_log"));
  layout->addWidget(table, 1);
  connect(audit_actor_, &QLineEdit::textChanged, this, &AdminPage::apply_audit_filter);
  connect(audit_patient_, &QLineEdit::textChanged, this, &AdminPage::apply_audit_filter);
  connect(audit_use_dates_, &QCheckBox::toggled, this, &AdminPage::apply_audit_filter);
  connect(audit_from_, &QDateEdit::dateChanged, this, &AdminPage::apply_audit_filter);
  connect(audit_to_, &QDateEdit::dateChanged, this, &AdminPage::apply_audit_filter);
  return tab;
}

QWidget* AdminPage::build_maintenance_tab() {
  auto* tab = new QWidget;
  auto* layout = new QVBoxLayout(tab);
  maintenance_ = new QLabel;
  maintenance_->setWordWrap(true);
  maintenance_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(maintenance_);
  auto* buttons = new QHBoxLayout;
  auto* backup = new QPushButton(tr("&Back up…"));
  auto* restore = new QPushButton(tr("&Restore…"));
  auto* check = new QPushButton(tr("&Check the database"));
  const bool sqlite = context_.database->location().backend == db::Backend::kSqlite;
  for (QPushButton* b : {backup, restore, check}) {
    b->setEnabled(sqlite);
    buttons->addWidget(b);
  }
  buttons->addStretch();
  layout->addLayout(buttons);

  location_form_ = new DatabaseLocationForm;
  layout->addWidget(location_form_);
  layout->addStretch();

  connect(backup, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Back up the database to"),
                                                      QString(), tr("SQLite (*.sqlite)"));
    if (path.isEmpty())
      return;
    Status s = backup_to(path);
    maintenance_->setText(s ? tr("Backed up to %1.").arg(path) : qs(s.error()));
  });
  connect(check, &QPushButton::clicked, this, [this] {
    QString report;
    Status s = check_now(&report);
    maintenance_->setText(s ? report : qs(s.error()));
  });
  connect(restore, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Restore the database from"),
                                                      QString(), tr("SQLite (*.sqlite)"));
    if (path.isEmpty())
      return;
    if (QMessageBox::warning(this, tr("Restore"),
                             tr("The database's content will be replaced by the backup %1. "
                                "Everyone must sign in again. Continue?")
                                 .arg(path),
                             QMessageBox::Yes | QMessageBox::No) != QMessageBox::Yes)
      return;
    emit restore_requested(path);
  });
  return tab;
}

void AdminPage::reload() {
  const db::Principal& who = context_.principal;
  accounts_->clear();
  accounts_->setHorizontalHeaderLabels(
      {tr("User name"), tr("Full name"), tr("Role"), tr("Patient"), tr("State")});
  auto accounts = db::AccountRepository(*context_.database, cost_).list(who);
  if (accounts) {
    for (const db::Account& a : accounts.value()) {
      const bool locked = a.locked_until_ms > QDateTime::currentMSecsSinceEpoch();
      accounts_->appendRow(
          {new QStandardItem(qs(a.username)), new QStandardItem(qs(a.display_name)),
           new QStandardItem(role_text(std::string(db::role_name(a.role)))),
           new QStandardItem(a.patient_id ? QString::number(*a.patient_id) : QString()),
           new QStandardItem(!a.active ? tr("inactive")
                             : locked  ? tr("locked")
                                       : tr("active"))});
    }
  } else {
    account_problem_->setText(qs(accounts.error()));
  }
  new_patient_->clear();
  new_patient_->addItem(tr("(none: staff account)"));
  auto patients = db::PatientRepository(*context_.database).list(who);
  if (patients) {
    for (const db::PatientSummary& p : patients.value())
      new_patient_->addItem(qs(p.pseudonym), QVariant::fromValue<qlonglong>(p.id));
  }
  auto log = db::AuditLog(*context_.database).list(who);
  audit_->set_entries(log ? std::move(log.value()) : std::vector<db::AuditEntry>{});
  maintenance_->setText(tr("Database: %1").arg(qs(context_.database->location().describe())));
}

bool AdminPage::create_account(const QString& username, const QString& display_name,
                               const QString& role_code, const QString& password,
                               std::optional<std::int64_t> kiosk_patient) {
  account_errors_.clear();
  account_problem_->clear();
  auto role = db::parse_role(role_code.toStdString());
  if (username.trimmed().isEmpty())
    account_errors_.set(QStringLiteral("username"), tr("Enter a user name."));
  if (display_name.trimmed().isEmpty())
    account_errors_.set(QStringLiteral("display_name"), tr("Enter the person's name."));
  if (!role)
    account_errors_.set(QStringLiteral("role"), tr("Choose a role."));
  if (static_cast<std::size_t>(password.size()) < db::kMinPasswordLength)
    account_errors_.set(
        QStringLiteral("password"),
        tr("The password needs at least %1 characters.").arg(db::kMinPasswordLength));
  if (role && role.value() == db::Role::kPatientKiosk && !kiosk_patient)
    account_errors_.set(QStringLiteral("patient"), tr("A kiosk account belongs to one patient."));
  if (role && role.value() != db::Role::kPatientKiosk && kiosk_patient)
    account_errors_.set(QStringLiteral("patient"),
                        tr("Only a kiosk account belongs to a patient."));
  if (!account_errors_.empty())
    return false;
  auto id = db::AccountRepository(*context_.database, cost_)
                .create(context_.principal,
                        {username.trimmed().toStdString(), display_name.trimmed().toStdString(),
                         role.value(), password.toStdString(), kiosk_patient});
  if (!id) {
    if (id.error().find("already") != std::string::npos)
      account_errors_.set(QStringLiteral("username"), tr("This user name is already taken."));
    else
      account_problem_->setText(qs(id.error()));
    return false;
  }
  new_password_->clear();
  account_problem_->setText(tr("Account %1 created.").arg(username.trimmed()));
  reload();
  return true;
}

void AdminPage::filter_audit(const QString& actor, std::optional<std::int64_t> patient_id,
                             std::optional<std::int64_t> from_ms,
                             std::optional<std::int64_t> to_ms) {
  audit_filter_->set_filter({actor.trimmed(), patient_id, from_ms, to_ms});
}

void AdminPage::apply_audit_filter() {
  bool ok = false;
  const qlonglong patient = audit_patient_->text().trimmed().toLongLong(&ok);
  std::optional<std::int64_t> from, to;
  if (audit_use_dates_->isChecked()) {
    from = audit_from_->date().startOfDay().toMSecsSinceEpoch();
    to = audit_to_->date().addDays(1).startOfDay().toMSecsSinceEpoch();
  }
  filter_audit(audit_actor_->text(), ok ? std::optional<std::int64_t>(patient) : std::nullopt, from,
               to);
}

Status AdminPage::backup_to(const QString& path) {
  const std::string source = context_.database->location().sqlite_path;
  return run_in_background(this, tr("Backing up the database…"),
                           [source, path](const auto& progress) {
                             return db::backup_database(source, path.toStdString(), progress);
                           });
}

Status AdminPage::check_now(QString* report) {
  const std::string path = context_.database->location().sqlite_path;
  auto shared = std::make_shared<QString>();
  Status s = run_in_background(this, tr("Checking the database…"), [path, shared](const auto&) {
    auto checked = db::check_database(path);
    if (!checked)
      return Status(Error{checked.error()});
    QStringList lines;
    lines << (checked.value().integrity_ok ? tr("The database is intact (schema version %1).")
                                                 .arg(checked.value().schema_version)
                                           : tr("The database has problems:"));
    for (const std::string& problem : checked.value().problems)
      lines << qs(problem);
    *shared = lines.join(QLatin1Char('\n'));
    return Status();
  });
  *report = *shared;
  return s;
}

QString AdminPage::maintenance_text() const {
  return maintenance_->text();
}

}  // namespace egoreach::ui
