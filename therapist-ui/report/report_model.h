#pragma once
// The clinician's progress report of one patient over a period, gathered read-only from
// the repositories (what the PDF shows, without any painting): the prescription, each
// session of the period with its trials' summary, the JND runs with each sign's fit, the
// questionnaire and clinical scores with their history, and the clinician's free text.
// Pseudonymised unless `identified` (then the patient's name too). Staff only, like every
// export (db/patient_record.h). Times are UTC milliseconds; dates are the local calendar
// days of the machine that gathers.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <QDate>
#include <QDateTime>
#include <QString>

#include "egoreach/core/calibration/jnd_estimate.h"
#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/sessions.h"

namespace egoreach::report {

struct ReportRequest {
  std::int64_t patient_id = 0;
  QDate from, to;  // inclusive; from <= to
  bool identified = false;
  QString language = QStringLiteral("en");  // instrument titles: "en", "fr", "de", "it"
  QString assessment, plan;                 // the clinician's text; empty: boxes to write in
  QString signer_name, signer_role;         // empty: lines to write on
};

// A session of the period and what its trials say.
struct ReportSession {
  db::Session session;
  int trials = 0;
  int successes = 0;
  std::optional<double> gain_db;          // the session's, else its trials' mean
  std::optional<double> movement_time_s;  // means over the trials
  std::optional<double> sparc;            // smoothness (SPARC, dimensionless, <= 0)
};

// One sign's JND of a staircase run: the fit on that sign's answers.
struct SignJnd {
  std::optional<double> jnd_db, se_db;
  calibration::Censoring censoring = calibration::Censoring::none;
  int answers = 0;
};

struct ReportJnd {
  std::int64_t at_ms = 0;
  std::string method;
  double stored_jnd_db = 0.0;  // what the calibration stored (the gain policy uses it)
  std::optional<double> stored_se_db;
  calibration::Censoring stored_censoring = calibration::Censoring::none;
  SignJnd amplify, hinder;
};

struct ReportScore {
  std::int64_t at_ms = 0;
  std::vector<std::pair<std::string, double>> scores;  // scale id -> score
};

// One instrument's (or one side of a clinical scale's) results in the period, oldest first.
struct ReportInstrument {
  std::string id;
  QString title;        // from the catalogue, in the report's language
  std::string version;  // of the definition the answers were scored with
  QString side;         // a clinical scale's side ("left", "right"); empty for questionnaires
  QString range;        // "0..66"; empty when unknown
  bool clinical = false;
  std::vector<std::string> unconfirmed;  // the catalogue's unconfirmed facts
  std::vector<ReportScore> history;
};

struct ReportModel {
  ReportRequest request;
  QDateTime generated_at;
  QString product_version;
  std::string pseudonym;
  std::optional<std::string> full_name;  // only when identified
  std::optional<int> birth_year;
  std::string affected_side;
  std::vector<db::Program> programs;  // in force during the period, oldest first
  std::vector<ReportSession> sessions;
  std::vector<ReportJnd> jnds;
  std::vector<ReportInstrument> instruments;
};

// The local calendar day of a UTC time.
QDate local_date(std::int64_t ms);

// Errors: no such patient, a period whose start is after its end, a principal who is not
// staff, unreadable rows.
Result<ReportModel> gather_report(const db::Database& db, const db::Principal& who,
                                  const ReportRequest& request);

// The default period's start: the active program's start or the first session's day,
// whichever is earlier (no session of the patient left out), else `today`.
Result<QDate> default_period_start(const db::Database& db, const db::Principal& who,
                                   std::int64_t patient_id, QDate today);

}  // namespace egoreach::report
