#include "admin/database_location_form.h"

#include <memory>

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

#include "common/background_work.h"
#include "common/database_probe.h"
#include "common/display_text.h"
#include "egoreach/db/pg_password_file.h"
#include "egoreach/db/schema.h"
#include "settings/dashboard_settings.h"

namespace egoreach::ui {

namespace {

// libpq takes names up to the first space or quote; our connection line also splits on
// ';' and '='.
bool valid_name(const QString& name) {
  for (QChar c : name) {
    if (c.isSpace() || c == QLatin1Char(';') || c == QLatin1Char('=') || c == QLatin1Char('\'') ||
        c == QLatin1Char('"') || c == QLatin1Char('/'))
      return false;
  }
  return true;
}

}  // namespace

DatabaseLocationForm::DatabaseLocationForm(QWidget* parent)
    : QGroupBox(tr("Database location (used at the next start)"), parent) {
  auto* form = new QFormLayout(this);
  backend_ = new QComboBox;
  backend_->addItem(tr("SQLite file on this computer"), QStringLiteral("sqlite"));
  backend_->addItem(tr("PostgreSQL server (several workstations)"), QStringLiteral("postgresql"));
  path_ = new QLineEdit;
  path_->setPlaceholderText(qs(db::default_database_path()));
  host_ = new QLineEdit;
  port_ = new QLineEdit;
  database_ = new QLineEdit;
  user_ = new QLineEdit;
  password_ = new QLineEdit;
  password_->setEchoMode(QLineEdit::Password);
  remember_ = new QCheckBox(
      tr("Keep the password in this user's password file (%1), readable by this user only")
          .arg(qs(db::pg_password_file_path())));
  errors_.add_row(form, QStringLiteral("backend"), tr("&Kind:"), backend_);
  errors_.add_row(form, QStringLiteral("path"), tr("SQLite &file:"), path_);
  errors_.add_row(form, QStringLiteral("host"), tr("&Server:"), host_);
  errors_.add_row(form, QStringLiteral("port"), tr("P&ort:"), port_);
  errors_.add_row(form, QStringLiteral("database"), tr("Database &name:"), database_);
  errors_.add_row(form, QStringLiteral("user"), tr("&User:"), user_);
  errors_.add_row(form, QStringLiteral("password"), tr("&Password:"), password_);
  form->addRow(remember_);
  test_ = new QPushButton(tr("&Test connection"));
  switch_ = new QPushButton(tr("S&witch to this database"));
  form->addRow(test_);
  form->addRow(switch_);
  status_ = new QLabel;
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  form->addRow(status_);

  const DashboardSettings settings = DashboardSettings::load();
  backend_->setCurrentIndex(std::max(0, backend_->findData(settings.database_backend)));
  path_->setText(settings.sqlite_path);
  host_->setText(settings.pg_host);
  port_->setText(QString::number(settings.pg_port));
  database_->setText(settings.pg_database);
  user_->setText(settings.pg_user);
  if (settings.notice == SettingsNotice::kPasswordRemoved)
    status_->setText(
        tr("The stored PostgreSQL connection held a password: it was removed from "
           "the settings. Give the password below and keep it in the password "
           "file, or set PGPASSWORD, then test the connection."));
  else if (settings.notice == SettingsNotice::kLineUnreadable)
    status_->setText(
        tr("The stored PostgreSQL connection could not be read and was removed: "
           "enter the server again."));
  fields_changed();

  for (QLineEdit* field : {path_, host_, port_, database_, user_, password_})
    connect(field, &QLineEdit::textChanged, this, &DatabaseLocationForm::fields_changed);
  connect(backend_, &QComboBox::currentIndexChanged, this, &DatabaseLocationForm::fields_changed);
  connect(test_, &QPushButton::clicked, this, &DatabaseLocationForm::test_connection);
  connect(switch_, &QPushButton::clicked, this, &DatabaseLocationForm::switch_location);
}

void DatabaseLocationForm::set_backend(const QString& code) {
  backend_->setCurrentIndex(std::max(0, backend_->findData(code)));
}

void DatabaseLocationForm::set_sqlite_path(const QString& path) {
  path_->setText(path);
}

void DatabaseLocationForm::set_server(const QString& host, const QString& port,
                                      const QString& database, const QString& user) {
  host_->setText(host);
  port_->setText(port);
  database_->setText(database);
  user_->setText(user);
}

void DatabaseLocationForm::set_password(const QString& password, bool remember) {
  password_->setText(password);
  remember_->setChecked(remember);
}

bool DatabaseLocationForm::postgres() const {
  return backend_->currentData().toString() == QStringLiteral("postgresql");
}

void DatabaseLocationForm::fields_changed() {
  tested_ = false;
  const bool server = postgres();
  path_->setEnabled(!server);
  for (QWidget* w :
       std::initializer_list<QWidget*>{host_, port_, database_, user_, password_, remember_, test_})
    w->setEnabled(server);
  switch_->setEnabled(can_switch());
}

bool DatabaseLocationForm::can_switch() const {
  return !postgres() || tested_;
}

QString DatabaseLocationForm::status_text() const {
  return status_->text();
}

std::optional<db::DatabaseLocation> DatabaseLocationForm::checked_server() {
  errors_.clear();
  const QString host = host_->text().trimmed();
  const QString database = database_->text().trimmed();
  const QString user = user_->text().trimmed();
  if (host.isEmpty())
    errors_.set(QStringLiteral("host"), tr("Enter the server's name or address."));
  else if (!valid_name(host))
    errors_.set(QStringLiteral("host"),
                tr("A server name has no spaces, quotes, ';', '=' or '/'."));
  bool number = false;
  const int port = port_->text().trimmed().toInt(&number);
  if (!number || port < 1 || port > 65535)
    errors_.set(QStringLiteral("port"), tr("A port is a number from 1 to 65535 (usually 5432)."));
  if (database.isEmpty())
    errors_.set(QStringLiteral("database"), tr("Enter the database's name."));
  else if (!valid_name(database))
    errors_.set(QStringLiteral("database"),
                tr("A database name has no spaces, quotes, ';', '=' or '/'."));
  if (user.isEmpty())
    errors_.set(QStringLiteral("user"), tr("Enter the user the workstation connects as."));
  else if (!valid_name(user))
    errors_.set(QStringLiteral("user"), tr("A user name has no spaces, quotes, ';', '=' or '/'."));
  if (password_->text().contains(QLatin1Char('\n')))
    errors_.set(QStringLiteral("password"), tr("A password has no line break."));
  if (remember_->isChecked() && password_->text().isEmpty())
    errors_.set(QStringLiteral("password"), tr("Enter the password to keep."));
  if (!errors_.empty())
    return std::nullopt;
  db::PgConnectionInfo info;
  info.host = host.toStdString();
  info.port = port;
  info.dbname = database.toStdString();
  info.user = user.toStdString();
  db::DatabaseLocation location = db::DatabaseLocation::postgres(db::pg_conninfo_of(info));
  location.pg_password = password_->text().toStdString();
  return location;
}

bool DatabaseLocationForm::test_connection() {
  if (!postgres())
    return false;
  const auto location = checked_server();
  if (!location) {
    status_->setText(tr("Correct the fields marked above."));
    return false;
  }
  auto found = std::make_shared<int>(0);
  Status s = run_in_background(this, tr("Connecting to %1…").arg(qs(location->describe())),
                               [location = *location, found](const auto&) {
                                 auto version = stored_schema_version(location);
                                 if (!version)
                                   return Status(Error{version.error()});
                                 *found = version.value();
                                 return Status();
                               });
  const int latest = db::latest_schema_version();
  if (!s) {
    status_->setText(tr("The connection failed: %1").arg(qs(s.error())));
  } else if (*found == 0) {
    status_->setText(
        tr("Connected. The database is empty: the next start sets up a new clinic "
           "in it (its first administrator, or the demonstration clinic)."));
  } else if (*found < latest) {
    status_->setText(tr("Connected. The database is at schema version %1: the next start "
                        "migrates it to version %2, keeping every row. Back it up first.")
                         .arg(*found)
                         .arg(latest));
  } else {
    status_->setText(
        tr("Connected. The database is at schema version %1, this build's.").arg(latest));
  }
  tested_ = s.ok();
  switch_->setEnabled(can_switch());
  return tested_;
}

bool DatabaseLocationForm::switch_location() {
  DashboardSettings settings = DashboardSettings::load();
  if (postgres()) {
    if (!tested_) {
      status_->setText(tr("Test the connection first."));
      return false;
    }
    const auto location = checked_server();
    if (!location)
      return false;
    if (remember_->isChecked()) {
      auto info = db::parse_pg_conninfo(location->pg_conninfo);
      Status kept = db::remember_pg_password(db::pg_password_file_path(), info.value(),
                                             location->pg_password);
      if (!kept) {
        status_->setText(tr("The password could not be kept: %1").arg(qs(kept.error())));
        return false;
      }
    }
    settings.database_backend = QStringLiteral("postgresql");
    settings.pg_host = host_->text().trimmed();
    settings.pg_port = port_->text().trimmed().toInt();
    settings.pg_database = database_->text().trimmed();
    settings.pg_user = user_->text().trimmed();
  } else {
    settings.database_backend = QStringLiteral("sqlite");
    settings.sqlite_path = path_->text().trimmed();
  }
  settings.notice = SettingsNotice::kNone;
  settings.save();
  password_->clear();
  status_->setText(tr("Saved: the dashboard opens %1 at its next start.")
                       .arg(qs(settings.database_location().describe())));
  return true;
}

}  // namespace egoreach::ui
