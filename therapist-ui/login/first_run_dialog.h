#pragma once
// First start, when the database file does not exist yet or the server's database is
// empty: create an empty clinic with its first administrator, or open the demonstration
// clinic (simulated patients and sessions, built in a worker thread behind a progress
// dialog).

#include <QDialog>
#include <QString>

#include "common/form_errors.h"
#include "egoreach/core/result.h"
#include "egoreach/db/database_location.h"
#include "egoreach/db/password_hasher.h"

class QLineEdit;
class QLabel;

namespace egoreach::ui {

class FirstRunDialog : public QDialog {
  Q_OBJECT

 public:
  FirstRunDialog(db::DatabaseLocation location, db::PasswordCost cost, QWidget* parent = nullptr);

  // What the buttons do; false (and the reason shown) when refused.
  bool create_clinic(const QString& username, const QString& password, const QString& confirm);
  bool open_demo();
  const FormErrors& errors() const { return errors_; }
  // The demonstration accounts, for the message after open_demo().
  const QString& demo_accounts() const { return demo_accounts_; }

 private:
  db::DatabaseLocation location_;
  db::PasswordCost cost_;
  FormErrors errors_;
  QLineEdit* username_ = nullptr;
  QLineEdit* password_ = nullptr;
  QLineEdit* confirm_ = nullptr;
  QLabel* problem_ = nullptr;
  QString demo_accounts_;
};

// Builds the demonstration clinic into a new database (any thread).
Result<QString> build_demo_clinic(const db::DatabaseLocation& location, db::PasswordCost cost);

// Whether `location` has no clinic yet: a missing SQLite file, or a server database
// without tables (an unreachable server is not: opening it reports why).
bool needs_first_run(const db::DatabaseLocation& location);

}  // namespace egoreach::ui
