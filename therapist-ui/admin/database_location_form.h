#pragma once
// Where the clinical database lives (administration): the SQLite file on this computer, or
// a PostgreSQL server shared by the clinic's workstations, given as host, port, database
// and user, each checked under its field. "Test connection" connects in a worker thread
// and reports the server's schema version: the same as this build's, older (the next
// start migrates it), empty (the next start sets up a new clinic), or newer (refused, as
// a newer SQLite file is). Only a server that passed the test with the fields as they are
// can be switched to; the file can always be switched back to. The change takes effect at
// the next start, so that no page works on two databases.
//
// The password is never written to the settings or to a message: it is used for the test,
// and kept, if the administrator asks, in libpq's password file (db/pg_password_file.h),
// where the dashboard and its games find it; else libpq's PGPASSWORD gives it.

#include <optional>

#include <QGroupBox>

#include "common/form_errors.h"
#include "egoreach/db/database_location.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace egoreach::ui {

class DatabaseLocationForm : public QGroupBox {
  Q_OBJECT

 public:
  explicit DatabaseLocationForm(QWidget* parent = nullptr);

  // What the fields and buttons do, for the tests as for the administrator.
  void set_backend(const QString& code);  // "sqlite" or "postgresql"
  void set_sqlite_path(const QString& path);
  void set_server(const QString& host, const QString& port, const QString& database,
                  const QString& user);
  void set_password(const QString& password, bool remember);
  bool test_connection();
  bool switch_location();
  bool can_switch() const;
  QString status_text() const;
  const FormErrors& errors() const { return errors_; }

 private:
  bool postgres() const;
  // The server of the fields (with the typed password), or nothing when a field is refused.
  std::optional<db::DatabaseLocation> checked_server();
  void fields_changed();

  FormErrors errors_;
  QComboBox* backend_ = nullptr;
  QLineEdit* path_ = nullptr;
  QLineEdit* host_ = nullptr;
  QLineEdit* port_ = nullptr;
  QLineEdit* database_ = nullptr;
  QLineEdit* user_ = nullptr;
  QLineEdit* password_ = nullptr;
  QCheckBox* remember_ = nullptr;
  QPushButton* test_ = nullptr;
  QPushButton* switch_ = nullptr;
  QLabel* status_ = nullptr;
  bool tested_ = false;  // the server of the fields as they are passed the test
};

}  // namespace egoreach::ui
