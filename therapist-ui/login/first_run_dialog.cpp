#include "login/first_run_dialog.h"

#include <QEventLoop>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include "common/database_probe.h"
#include "common/display_text.h"
#include "common/labels.h"
#include "egoreach/db/accounts.h"
#include "egoreach/db/database.h"
#include "egoreach/db/demo_clinic.h"

namespace egoreach::ui {

Result<QString> build_demo_clinic(const db::DatabaseLocation& location, db::PasswordCost cost) {
  auto database = db::Database::open(location);
  if (!database)
    return Error{database.error()};
  db::DemoOptions options;
  options.password_cost = cost;
  auto demo = db::create_demo_clinic(database.value(), options);
  if (!demo)
    return Error{demo.error()};
  QString accounts;
  for (const db::DemoAccount& a : demo.value().accounts) {
    if (a.role != "patient_kiosk" || accounts.count(QLatin1Char('\n')) < 3)
      accounts += qs(a.username) + QStringLiteral(" / ") + qs(a.password) + QStringLiteral(" (") +
                  role_text(a.role) + QStringLiteral(")\n");
  }
  return accounts;
}

bool needs_first_run(const db::DatabaseLocation& location) {
  auto version = stored_schema_version(location);
  return version && version.value() == 0;
}

FirstRunDialog::FirstRunDialog(db::DatabaseLocation location, db::PasswordCost cost,
                               QWidget* parent)
    : QDialog(parent), location_(std::move(location)), cost_(cost) {
  setWindowTitle(tr("Welcome to EgoReach"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("There is no clinical database yet. It will be created at:")));
  auto* where = new QLabel(qs(location_.describe()));
  where->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(where);

  auto* create_box = new QGroupBox(tr("A new clinic with its first administrator"));
  auto* form = new QFormLayout(create_box);
  username_ = new QLineEdit;
  username_->setObjectName(QStringLiteral("admin_username"));
  password_ = new QLineEdit;
  password_->setObjectName(QStringLiteral("admin_password"));
  password_->setEchoMode(QLineEdit::Password);
  confirm_ = new QLineEdit;
  confirm_->setObjectName(QStringLiteral("admin_confirm"));
  confirm_->setEchoMode(QLineEdit::Password);
  errors_.add_row(form, QStringLiteral("username"), tr("&User name:"), username_);
  errors_.add_row(form, QStringLiteral("password"), tr("&Password:"), password_);
  errors_.add_row(form, QStringLiteral("confirm"), tr("&Repeat the password:"), confirm_);
  auto* create_button = new QPushButton(tr("&Create the clinic"));
  form->addRow(create_button);
  layout->addWidget(create_box);

  auto* demo_box = new QGroupBox(tr("Or try the product first"));
  auto* demo_layout = new QVBoxLayout(demo_box);
  demo_layout->addWidget(
      new QLabel(tr("The demonstration clinic has patients with simulated sessions.")));
  auto* demo_button = new QPushButton(tr("Open the &demonstration clinic"));
  demo_layout->addWidget(demo_button);
  layout->addWidget(demo_box);

  problem_ = error_label();
  layout->addWidget(problem_);

  connect(create_button, &QPushButton::clicked, this, [this] {
    if (create_clinic(username_->text(), password_->text(), confirm_->text()))
      accept();
  });
  connect(demo_button, &QPushButton::clicked, this, [this] {
    if (open_demo()) {
      QMessageBox::information(this, tr("Demonstration clinic"),
                               tr("Sign in with one of these accounts:\n%1").arg(demo_accounts_));
      accept();
    }
  });
}

bool FirstRunDialog::create_clinic(const QString& username, const QString& password,
                                   const QString& confirm) {
  errors_.clear();
  problem_->clear();
  if (username.trimmed().isEmpty())
    errors_.set(QStringLiteral("username"), tr("Enter a user name."));
  if (static_cast<std::size_t>(password.size()) < db::kMinPasswordLength)
    errors_.set(QStringLiteral("password"),
                tr("The password needs at least %1 characters.").arg(db::kMinPasswordLength));
  if (confirm != password)
    errors_.set(QStringLiteral("confirm"), tr("The two passwords differ."));
  if (!errors_.empty())
    return false;
  auto database = db::Database::open(location_);
  if (!database) {
    problem_->setText(qs(database.error()));
    return false;
  }
  db::AccountRepository accounts(database.value(), cost_);
  auto id = accounts.create(db::Principal::local_operator(),
                            {username.trimmed().toStdString(), username.trimmed().toStdString(),
                             db::Role::kAdministrator, password.toStdString(), std::nullopt});
  if (!id) {
    problem_->setText(qs(id.error()));
    return false;
  }
  return true;
}

bool FirstRunDialog::open_demo() {
  problem_->clear();
  QProgressDialog progress(tr("Building the demonstration clinic…"), QString(), 0, 0, this);
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(0);
  // (accounts, error): a future's value must be default-constructible.
  using Built = std::pair<QString, QString>;
  QFutureWatcher<Built> watcher;
  QEventLoop loop;
  connect(&watcher, &QFutureWatcher<Built>::finished, &loop, &QEventLoop::quit);
  watcher.setFuture(QtConcurrent::run([location = location_, cost = cost_] {
    auto built = build_demo_clinic(location, cost);
    return built ? Built{built.value(), QString()} : Built{QString(), qs(built.error())};
  }));
  progress.show();
  loop.exec();
  progress.close();
  const Built built = watcher.result();
  if (!built.second.isEmpty()) {
    problem_->setText(built.second);
    return false;
  }
  demo_accounts_ = built.first;
  return true;
}

}  // namespace egoreach::ui
