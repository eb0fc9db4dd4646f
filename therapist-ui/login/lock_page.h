#pragma once
// The locked screen: names who is signed in and asks for their password; it shows no
// patient data (the pages behind it are hidden while it shows).

#include <QWidget>

#include "egoreach/db/database.h"
#include "egoreach/db/password_hasher.h"
#include "egoreach/db/principal.h"

class QLabel;
class QLineEdit;

namespace egoreach::ui {

class LockPage : public QWidget {
  Q_OBJECT

 public:
  LockPage(const db::Database& database, db::PasswordCost cost, QWidget* parent = nullptr);

  void lock_for(const db::Principal& who);
  bool unlock(const QString& password);

 signals:
  void unlocked();
  void switch_user_requested();

 private:
  const db::Database& database_;
  db::PasswordCost cost_;
  std::string username_;
  QLabel* who_ = nullptr;
  QLineEdit* password_ = nullptr;
  QLabel* error_ = nullptr;
};

}  // namespace egoreach::ui
