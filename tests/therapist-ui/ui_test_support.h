#pragma once
// Shared fixture of the dashboard tests: a clinic in a temporary SQLite file with an
// administrator, a therapist, one patient and that patient's kiosk account (passwords
// hashed at the lowest Argon2id cost, for speed), and the widget-tree helpers.

#include <cstdint>
#include <optional>
#include <vector>

#include <QStringList>
#include <QTemporaryDir>
#include <QWidget>

#include "common/dashboard_context.h"
#include "egoreach/db/database.h"
#include "egoreach/db/password_hasher.h"
#include "egoreach/db/principal.h"
#include "report/report_model.h"

namespace egoreach::ui::testing {

inline constexpr const char* kAdminPassword = "admin-pass-1";
inline constexpr const char* kTherapistPassword = "therapist-pass-1";
inline constexpr const char* kKioskPassword = "kiosk-pass-1";

class TestClinic {
 public:
  TestClinic();
  bool ok() const { return database_.has_value(); }
  const db::Database& database() const { return *database_; }
  QString path() const;
  DashboardContext context(const db::Principal& who) const;

  db::Principal admin;
  db::Principal therapist;
  db::Principal kiosk;
  std::int64_t patient_id = 0;

  static db::PasswordCost cost() { return db::PasswordCost::minimal(); }

 private:
  QTemporaryDir dir_;
  std::optional<db::Database> database_;
};

// A demonstration clinic (db/demo_clinic.h, lowest password cost) in a new SQLite file
// `path` of `patients` patients; empty, with the error printed, when it cannot be made.
struct DemoDatabase {
  db::Database database;
  std::vector<std::int64_t> patient_ids;
};
std::optional<DemoDatabase> demo_database(const QString& path, int patients,
                                          int sessions_per_patient, int trials_per_session);

// Every text a person can read in the visible part of `root`: labels, buttons, line edits,
// window titles, tab and group titles, table headers and cells.
QStringList visible_texts(QWidget* root);

// The progress report of `patient_id` over the last 30 days as its staff member `who` would
// export it: the gathered model and the text pdftotext reads in its PDF (empty text when
// either fails, with the reason printed).
struct ReportRead {
  report::ReportModel model;
  QString text;
};
std::optional<ReportRead> read_report(const db::Database& db, const db::Principal& who,
                                      std::int64_t patient_id);

// egoreach-play of this build.
QString play_executable();

// The dashboard's settings (QSettings) and libpq's password file (PGPASSFILE) kept in
// `folder` for this test process, so that no test reads or changes the user's own.
void use_private_settings(const QString& folder);
// The dashboard's settings file as stored, to show what it holds (and what it does not).
QString settings_file_text();

}  // namespace egoreach::ui::testing
