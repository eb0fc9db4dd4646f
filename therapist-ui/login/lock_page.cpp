#include "login/lock_page.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "common/display_text.h"
#include "common/labels.h"
#include "egoreach/db/accounts.h"
#include "login/login_dialog.h"

namespace egoreach::ui {

LockPage::LockPage(const db::Database& database, db::PasswordCost cost, QWidget* parent)
    : QWidget(parent), database_(database), cost_(cost) {
  auto* layout = new QVBoxLayout(this);
  layout->addStretch();
  auto* title = page_title(1.6);
  title->setText(tr("The screen is locked"));
  title->setAlignment(Qt::AlignCenter);
  layout->addWidget(title);
  who_ = new QLabel;
  who_->setAlignment(Qt::AlignCenter);
  layout->addWidget(who_);
  auto* form = new QFormLayout;
  password_ = new QLineEdit;
  password_->setObjectName(QStringLiteral("unlock_password"));
  password_->setEchoMode(QLineEdit::Password);
  password_->setAccessibleName(tr("Password"));
  form->addRow(tr("&Password:"), password_);
  layout->addLayout(form);
  error_ = error_label();
  error_->setAlignment(Qt::AlignCenter);
  layout->addWidget(error_);
  auto* buttons = new QHBoxLayout;
  auto* unlock_button = new QPushButton(tr("&Unlock"));
  unlock_button->setDefault(true);
  auto* switch_button = new QPushButton(tr("S&witch user"));
  buttons->addStretch();
  buttons->addWidget(unlock_button);
  buttons->addWidget(switch_button);
  buttons->addStretch();
  layout->addLayout(buttons);
  layout->addStretch();
  connect(unlock_button, &QPushButton::clicked, this, [this] { unlock(password_->text()); });
  connect(password_, &QLineEdit::returnPressed, this, [this] { unlock(password_->text()); });
  connect(switch_button, &QPushButton::clicked, this, &LockPage::switch_user_requested);
}

void LockPage::lock_for(const db::Principal& who) {
  username_ = who.username;
  who_->setText(tr("Signed in: %1").arg(qs(who.username)));
  password_->clear();
  error_->clear();
  password_->setFocus();
}

bool LockPage::unlock(const QString& password) {
  auto who =
      db::AccountRepository(database_, cost_).authenticate(username_, password.toStdString());
  password_->clear();
  if (!who) {
    error_->setText(sign_in_failure_text(who.error()));
    return false;
  }
  error_->clear();
  emit unlocked();
  return true;
}

}  // namespace egoreach::ui
