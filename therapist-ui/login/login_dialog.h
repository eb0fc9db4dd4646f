#pragma once
// Sign-in with the database's accounts: the data layer checks the Argon2id hash, counts
// wrong passwords and locks the account after kMaxFailedLogins of them (accounts.h).

#include <optional>

#include <QDialog>

#include "egoreach/db/database.h"
#include "egoreach/db/password_hasher.h"
#include "egoreach/db/principal.h"

class QLabel;
class QLineEdit;

namespace egoreach::ui {

class LoginDialog : public QDialog {
  Q_OBJECT

 public:
  LoginDialog(const db::Database& database, db::PasswordCost cost, QWidget* parent = nullptr);

  const std::optional<db::Principal>& principal() const { return principal_; }
  // Fills the fields and signs in, as the Sign in button does; false when refused.
  bool sign_in(const QString& username, const QString& password);
  QString error_text() const;

 private:
  void attempt();

  const db::Database& database_;
  db::PasswordCost cost_;
  QLineEdit* username_ = nullptr;
  QLineEdit* password_ = nullptr;
  QLabel* error_ = nullptr;
  std::optional<db::Principal> principal_;
};

// The translated reason an authentication failed (locked account or wrong credentials).
QString sign_in_failure_text(const std::string& database_error);

}  // namespace egoreach::ui
