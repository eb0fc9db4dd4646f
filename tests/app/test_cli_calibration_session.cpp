// A calibration session played by a simulated patient stores the patient's threshold: a
// staircase run holding every presented level and answer, and a calibration row with the
// JND, which the next session's JND-relative gain policy then uses; a patient who notices
// no amplification at all gets a JND stored as a bound, flagged, used conservatively. The
// summary line gives the JND's standard error, or says it was not estimated (a short
// session's fit only bounds the JND), never a non-finite number.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <optional>

#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include "egoreach/db/calibrations.h"
#include "egoreach/db/database.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/staircase_runs.h"
#include "egoreach/db/trials.h"

using namespace egoreach;

class TestCliCalibrationSession : public QObject {
  Q_OBJECT
 private slots:
  void calibration_is_stored_and_drives_the_next_gain();
  void unnoticed_amplification_is_stored_as_a_bound();
  void short_session_reports_no_standard_error_as_such();
};

namespace {

std::pair<int, QString> cli(const QStringList& args) {
  QProcess process;
  process.start(QStringLiteral(EGOREACH_BIN_DIR "/egoreach-cli"), args);
  process.waitForFinished(120000);
  return {process.exitCode(),
          QString::fromUtf8(process.readAllStandardOutput() + process.readAllStandardError())};
}

// A right-handed patient (affected right arm) of 1.70 m with a program of calibration and
// reaching, 80 % of the amplification JND ("below_jnd"), gains from -3 to +6 dB; and, when
// given, an earlier calibration with that JND. Returns the patient's id (0 on failure).
std::int64_t create_patient(const QString& path, const char* pseudonym,
                            std::optional<double> earlier_jnd_db = std::nullopt) {
  const db::Principal op = db::Principal::local_operator();
  auto database = db::Database::open(db::DatabaseLocation::sqlite(path.toStdString()));
  if (!database)
    return 0;
  db::PatientData patient;
  patient.pseudonym = pseudonym;
  patient.handedness = "right";
  patient.affected_side = "right";
  patient.height_m = 1.7;
  auto id = db::PatientRepository(database.value()).create(op, patient);
  if (!id)
    return 0;
  db::ProgramData program;
  program.patient_id = id.value();
  program.name = "below the threshold";
  program.games = {"calibration", "reaching"};
  program.trials_per_session = 40;
  program.gain_policy = "below_jnd";  // 80 % of the amplification JND
  program.gain_db = 0.0;
  program.min_gain_db = -3.0;
  program.max_gain_db = 6.0;
  if (!db::ProgramRepository(database.value()).create(op, program))
    return 0;
  if (earlier_jnd_db) {
    const db::CalibrationData earlier{id.value(), 0.44, 0.56, 0.56, 1.59, earlier_jnd_db, ""};
    if (!db::CalibrationRepository(database.value()).create(op, earlier))
      return 0;
  }
  return id.value();
}

// Plays a 2-trial reaching session for the patient and returns the gain of its last trial
// (NaN when the session or the database fails).
double next_session_gain(const QString& path, std::int64_t patient_id, int seed) {
  const auto [code, out] =
      cli({"simulate-session", "--db", path, "--patient", QString::number(patient_id), "--game",
           "reaching", "--trials", "2", "--seed", QString::number(seed)});
  if (code != 0) {
    qWarning("%s", qPrintable(out));
    return std::nan("");
  }
  auto database = db::Database::open(db::DatabaseLocation::sqlite(path.toStdString()));
  if (!database)
    return std::nan("");
  auto all = db::TrialRepository(database.value())
                 .list_for_patient(db::Principal::local_operator(), patient_id);
  return all && !all.value().empty() ? all.value().back().record.gain_db : std::nan("");
}

}  // namespace

void TestCliCalibrationSession::calibration_is_stored_and_drives_the_next_gain() {
  QTemporaryDir dir;
  const QString path = dir.filePath("clinic.sqlite");
  const db::Principal op = db::Principal::local_operator();
  const std::int64_t patient_id = create_patient(path, "C001");
  QVERIFY(patient_id > 0);

  const QString patient = QString::number(patient_id);
  const auto [code, out] = cli({"simulate-session", "--db", path, "--patient", patient, "--game",
                                "calibration", "--trials", "40", "--seed", "5"});
  QVERIFY2(code == 0, qPrintable(out));
  QVERIFY2(out.contains(QRegularExpression("stored calibration \\d+: jnd [-0-9.]+ dB "
                                           "\\(x[0-9.]+\\) se [0-9.e-]+ dB\n")),
           qPrintable(out));

  auto database = db::Database::open(db::DatabaseLocation::sqlite(path.toStdString()));
  QVERIFY(database.ok());
  auto runs = db::StaircaseRunRepository(database.value()).list_for_patient(op, patient_id);
  QVERIFY(runs.ok());
  QCOMPARE(int(runs.value().size()), 1);
  const db::StaircaseRunData& run = runs.value()[0].data;
  QVERIFY(run.session_id.has_value());
  auto trials = db::TrialRepository(database.value()).list_for_session(op, *run.session_id);
  QVERIFY(trials.ok());
  QCOMPARE(run.steps.size(), trials.value().size());  // every presented trial
  for (std::size_t i = 0; i < run.steps.size(); ++i) {
    QCOMPARE(run.steps[i].level_db, trials.value()[i].record.gain_db);
  }
  // A plausible threshold (the simulated patients' are a few dB), with its error.
  QVERIFY2(run.jnd_db > 0.0 && run.jnd_db < 9.0, qPrintable(QString::number(run.jnd_db)));
  auto calibration = db::CalibrationRepository(database.value()).latest(op, patient_id);
  QVERIFY(calibration.ok() && calibration.value().has_value());
  QVERIFY(calibration.value()->data.jnd_db.has_value());
  QCOMPARE(*calibration.value()->data.jnd_db, run.jnd_db);

  // The next session's gain comes from that JND: positive, at most 80 % of it.
  const double gain = next_session_gain(path, patient_id, 6);
  QVERIFY2(gain > 0.0 && gain <= 0.8 * run.jnd_db + 1e-9,
           qPrintable(QString("gain %1 dB, JND %2 dB").arg(gain).arg(run.jnd_db)));
}

void TestCliCalibrationSession::unnoticed_amplification_is_stored_as_a_bound() {
  // The simulated patient's threshold is the latest calibrated JND: 30 dB, far above the
  // program's +6 dB limit, which caps the staircases. The amplification staircases climb
  // with "yes" answers (a rare false alarm aside): the fit can only say the JND is above a
  // bound, and both rows store that bound with the flag "above".
  QTemporaryDir dir;
  const QString path = dir.filePath("clinic.sqlite");
  const db::Principal op = db::Principal::local_operator();
  const std::int64_t patient_id = create_patient(path, "C002", 30.0);
  QVERIFY(patient_id > 0);
  const QString patient = QString::number(patient_id);
  const auto [code, out] = cli({"simulate-session", "--db", path, "--patient", patient, "--game",
                                "calibration", "--trials", "40", "--seed", "3"});
  QVERIFY2(code == 0, qPrintable(out));
  QVERIFY2(out.contains(QRegularExpression("stored calibration \\d+: jnd .* censored above")),
           qPrintable(out));

  auto database = db::Database::open(db::DatabaseLocation::sqlite(path.toStdString()));
  QVERIFY(database.ok());
  auto runs = db::StaircaseRunRepository(database.value()).list_for_patient(op, patient_id);
  QVERIFY(runs.ok());
  QCOMPARE(int(runs.value().size()), 1);
  const db::StaircaseRunData& run = runs.value()[0].data;
  QCOMPARE(run.jnd_censoring, calibration::Censoring::above);
  QVERIFY(!run.se_db.has_value());  // a bound has no standard error
  // The bound lies near the highest amplification presented, within the +6 dB limit.
  double highest = 0.0;
  for (const db::StaircaseStep& step : run.steps)
    highest = std::max(highest, step.level_db);
  QVERIFY2(run.jnd_db > 0.0 && run.jnd_db <= highest + 0.5,
           qPrintable(QString("bound %1 dB, highest level %2 dB").arg(run.jnd_db).arg(highest)));
  auto calibration = db::CalibrationRepository(database.value()).latest(op, patient_id);
  QVERIFY(calibration.ok() && calibration.value().has_value());
  QCOMPARE(*calibration.value()->data.jnd_db, run.jnd_db);
  QCOMPARE(calibration.value()->data.jnd_censoring, calibration::Censoring::above);

  // The next session uses 80 % of the bound at most (within the 1 dB change limit).
  const double gain = next_session_gain(path, patient_id, 4);
  QVERIFY2(gain > 0.0 && gain <= 0.8 * run.jnd_db + 1e-9,
           qPrintable(QString("gain %1 dB, bound %2 dB").arg(gain).arg(run.jnd_db)));
}

void TestCliCalibrationSession::short_session_reports_no_standard_error_as_such() {
  // Five staircase trials after the three of familiarisation: too few for the fit to locate
  // the JND, which it reports as a bound without a standard error.
  QTemporaryDir dir;
  const QString path = dir.filePath("clinic.sqlite");
  const std::int64_t patient_id = create_patient(path, "C003");
  QVERIFY(patient_id > 0);
  int not_estimated = 0;
  for (const char* seed : {"3", "4", "5"}) {
    const auto [code, out] =
        cli({"simulate-session", "--db", path, "--patient", QString::number(patient_id), "--game",
             "calibration", "--trials", "8", "--seed", seed});
    QVERIFY2(code == 0, qPrintable(out));
    const QRegularExpressionMatch line = QRegularExpression("stored calibration [^\n]*").match(out);
    QVERIFY2(line.hasMatch(), qPrintable(out));
    QVERIFY2(!line.captured().contains("nan") && !line.captured().contains("inf"),
             qPrintable(line.captured()));
    not_estimated += line.captured().contains(QRegularExpression(
                         ": jnd [-0-9.]+ dB \\(x[0-9.]+\\) se not estimated censored "))
                         ? 1
                         : 0;
  }
  QVERIFY(not_estimated > 0);
}

QTEST_GUILESS_MAIN(TestCliCalibrationSession)
#include "test_cli_calibration_session.moc"
