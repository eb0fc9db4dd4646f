// A calibration session played by a simulated patient stores the patient's threshold: a
// staircase run holding every presented level and answer, and a calibration row with the
// JND, which the next session's JND-relative gain policy then uses.
#include <QtTest>

#include <QProcess>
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
};

void TestCliCalibrationSession::calibration_is_stored_and_drives_the_next_gain() {
  QTemporaryDir dir;
  const QString path = dir.filePath("clinic.sqlite");
  const db::Principal op = db::Principal::local_operator();
  std::int64_t patient_id = 0;
  {
    auto database = db::Database::open(db::DatabaseLocation::sqlite(path.toStdString()));
    QVERIFY2(database.ok(), database.ok() ? "" : database.error().c_str());
    db::PatientData patient;
    patient.pseudonym = "C001";
    patient.handedness = "right";
    patient.affected_side = "right";
    patient.height_m = 1.7;
    auto id = db::PatientRepository(database.value()).create(op, patient);
    QVERIFY(id.ok());
    patient_id = id.value();
    db::ProgramData program;
    program.patient_id = patient_id;
    program.name = "below the threshold";
    program.games = {"calibration", "reaching"};
    program.trials_per_session = 40;
    program.gain_policy = "below_jnd";  // 80 % of the amplification JND
    program.gain_db = 0.0;
    program.min_gain_db = -3.0;
    program.max_gain_db = 6.0;
    auto program_id = db::ProgramRepository(database.value()).create(op, program);
    QVERIFY2(program_id.ok(), program_id.ok() ? "" : program_id.error().c_str());
  }

  const auto cli = [&](const QStringList& args) {
    QProcess process;
    process.start(QStringLiteral(EGOREACH_BIN_DIR "/egoreach-cli"), args);
    process.waitForFinished(120000);
    return std::pair{process.exitCode(), QString::fromUtf8(process.readAllStandardOutput() +
                                                           process.readAllStandardError())};
  };
  const QString patient = QString::number(patient_id);
  const auto [code, out] = cli({"simulate-session", "--db", path, "--patient", patient, "--game",
                                "calibration", "--trials", "40", "--seed", "5"});
  QVERIFY2(code == 0, qPrintable(out));
  QVERIFY2(out.contains("stored calibration"), qPrintable(out));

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
  const auto [code2, out2] = cli({"simulate-session", "--db", path, "--patient", patient, "--game",
                                  "reaching", "--trials", "2", "--seed", "6"});
  QVERIFY2(code2 == 0, qPrintable(out2));
  auto all = db::TrialRepository(database.value()).list_for_patient(op, patient_id);
  QVERIFY(all.ok());
  const double gain = all.value().back().record.gain_db;
  QVERIFY2(gain > 0.0 && gain <= 0.8 * run.jnd_db + 1e-9,
           qPrintable(QString("gain %1 dB, JND %2 dB").arg(gain).arg(run.jnd_db)));
}

QTEST_GUILESS_MAIN(TestCliCalibrationSession)
#include "test_cli_calibration_session.moc"
