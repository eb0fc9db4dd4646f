#include "login/login_dialog.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "common/labels.h"
#include "egoreach/db/accounts.h"

namespace egoreach::ui {

QString sign_in_failure_text(const std::string& database_error) {
  if (database_error.find("locked") != std::string::npos)
    return LoginDialog::tr(
        "This account is locked after too many wrong passwords. Try again later or ask an "
        "administrator to unlock it.");
  return LoginDialog::tr("Wrong user name or password.");
}

LoginDialog::LoginDialog(const db::Database& database, db::PasswordCost cost, QWidget* parent)
    : QDialog(parent), database_(database), cost_(cost) {
  setWindowTitle(tr("EgoReach — sign in"));
  auto* layout = new QVBoxLayout(this);
  auto* intro = new QLabel(tr("Sign in with your EgoReach account."));
  layout->addWidget(intro);
  auto* form = new QFormLayout;
  username_ = new QLineEdit;
  username_->setObjectName(QStringLiteral("username"));
  username_->setAccessibleName(tr("User name"));
  password_ = new QLineEdit;
  password_->setObjectName(QStringLiteral("password"));
  password_->setEchoMode(QLineEdit::Password);
  password_->setAccessibleName(tr("Password"));
  form->addRow(tr("&User name:"), username_);
  form->addRow(tr("&Password:"), password_);
  layout->addLayout(form);
  error_ = error_label();
  error_->setObjectName(QStringLiteral("login_error"));
  layout->addWidget(error_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("&Sign in"));
  buttons->button(QDialogButtonBox::Cancel)->setText(tr("&Quit"));
  layout->addWidget(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &LoginDialog::attempt);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

bool LoginDialog::sign_in(const QString& username, const QString& password) {
  username_->setText(username);
  password_->setText(password);
  attempt();
  return principal_.has_value();
}

QString LoginDialog::error_text() const {
  return error_->text();
}

void LoginDialog::attempt() {
  db::AccountRepository accounts(database_, cost_);
  auto who =
      accounts.authenticate(username_->text().toStdString(), password_->text().toStdString());
  password_->clear();
  if (!who) {
    error_->setText(sign_in_failure_text(who.error()));
    password_->setFocus();
    return;
  }
  principal_ = who.value();
  error_->clear();
  accept();
}

}  // namespace egoreach::ui
