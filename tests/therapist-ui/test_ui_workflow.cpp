// The therapist's day, end to end on the real widgets and the real game process: sign in,
// create a patient, calibrate with a simulated patient in its own egoreach-play process,
// prescribe from the JND, run a session, read both in the charts and the session page.
// And a game killed mid-session: reported, the session interrupted, its trials kept.

#include <QLineEdit>
#include <QSignalSpy>
#include <QtTest>
#include <csignal>

#include "calibration/calibration_page.h"
#include "common/display_text.h"
#include "common/game_process.h"
#include "egoreach/db/calibrations.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"
#include "login/login_dialog.h"
#include "main_window.h"
#include "patients/patient_form.h"
#include "patients/patient_page.h"
#include "programs/program_page.h"
#include "progress/progress_page.h"
#include "sessions/session_page.h"
#include "sessions/trial_table_model.h"
#include "ui_test_support.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QStandardItemModel>
#include <QXYSeries>

using namespace egoreach;
using namespace egoreach::ui;
using egoreach::ui::testing::TestClinic;

namespace {

// Plays `game` for the patient in its own process and waits for its end.
std::pair<bool, QString> play(const TestClinic& clinic, std::int64_t patient, const QString& game,
                              int trials) {
  GameProcess process(testing::play_executable());
  QSignalSpy ended(&process, &GameProcess::ended);
  process.start(
      {game, clinic.database().location(), patient, trials, QStringLiteral("--headless")});
  if (!ended.wait(60'000))
    return {false, QStringLiteral("no end")};
  return {ended.front().at(0).toBool(), ended.front().at(1).toString()};
}

}  // namespace

class TestUiWorkflow : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void a_therapist_calibrates_prescribes_runs_and_reads_the_results() {
    TestClinic clinic;
    LoginDialog login(clinic.database(), TestClinic::cost());
    QVERIFY(login.sign_in(QStringLiteral("thera"), testing::kTherapistPassword));
    MainWindow window(clinic.context(*login.principal()), TestClinic::cost());
    window.show();
    const DashboardContext& context = window.context();

    PatientForm form(context, std::nullopt);
    form.pseudonym_field()->setText(QStringLiteral("WF-1"));
    form.height_field()->setText(QStringLiteral("1.75"));
    QVERIFY(form.save());
    const std::int64_t patient = *form.patient_id();

    // Calibration: the calibration game, played headlessly by a simulated patient in its own
    // process, started and followed from the calibration page.
    window.open_patient(patient);
    QVERIFY(window.show_page(QStringLiteral("calibration")));
    QSignalSpy calibrated(window.calibration_page(), &CalibrationPage::finished);
    QVERIFY(window.calibration_page()->start(40));
    QVERIFY(calibrated.wait(60'000));
    QVERIFY2(calibrated.front().front().toBool(),
             qPrintable(window.calibration_page()->log_text()));
    auto cal = db::CalibrationRepository(clinic.database()).latest(context.principal, patient);
    QVERIFY(cal && cal.value() && cal.value()->data.jnd_db);
    const double jnd_db = *cal.value()->data.jnd_db;
    window.open_patient(patient);
    QVERIFY2(window.patient_page()->jnd_text().contains(gain_text(jnd_db)),
             qPrintable(window.patient_page()->jnd_text()));

    // Prescribe from the JND: 80 % of it, limits around it.
    QVERIFY(window.show_page(QStringLiteral("program")));
    ProgramPage* program = window.program_page();
    for (int r = 0; r < program->games_model()->rowCount(); ++r) {
      if (program->games_model()->item(r)->text() == QStringLiteral("reaching"))
        program->games_model()->item(r)->setCheckState(Qt::Checked);
    }
    program->policy_field()->setCurrentIndex(
        program->policy_field()->findData(QStringLiteral("below_jnd")));
    program->trials_field()->setValue(8);
    program->max_gain_field()->setValue(std::floor(jnd_db));
    QVERIFY(program->save());
    window.open_patient(patient);
    const QString announced = window.patient_page()->next_gain_text();

    // The session, in its own process, with the prescription of the program.
    const auto [played, session_problem] = play(clinic, patient, "reaching", 0);
    QVERIFY2(played, qPrintable(session_problem));
    auto sessions =
        db::SessionRepository(clinic.database()).list_for_patient(context.principal, patient);
    QVERIFY(sessions);
    QCOMPARE(sessions.value().size(), std::size_t{2});
    const db::Session& reaching = sessions.value().back();
    QCOMPARE(reaching.game, std::string("reaching"));
    QCOMPARE(reaching.status, db::SessionStatus::kCompleted);
    auto trials =
        db::TrialRepository(clinic.database()).list_for_session(context.principal, reaching.id);
    QCOMPARE(trials.value().size(), std::size_t{8});
    // The game used the gain the dashboard announced.
    QCOMPARE(gain_text(trials.value().front().record.gain_db), announced);

    // Progress: both sessions in the gain chart, the JND in its curve.
    QVERIFY(window.show_page(QStringLiteral("progress")));
    const auto& charts = window.progress_page()->charts();
    const auto gain_points = static_cast<QXYSeries*>(charts[0]->chart()->series().at(1))->points();
    QCOMPARE(gain_points.size(), 2);
    const auto jnd_points = static_cast<QXYSeries*>(charts[0]->chart()->series().at(3))->points();
    QCOMPARE(jnd_points.size(), 1);
    QCOMPARE(jnd_points.front().y(), jnd_db);
    // One click from the reaching session's point to its page.
    emit static_cast<QXYSeries*>(charts[0]->chart()->series().at(1))->clicked(gain_points.back());
    QCOMPARE(window.current_page(), QStringLiteral("session"));
    QCOMPARE(window.session_page()->session_id(), reaching.id);
    QCOMPARE(window.session_page()->trials()->rowCount(), 8);
    // The real hand from the motion recording, the displayed hand from the trial details.
    QVERIFY(window.session_page()->real_path_points() > 10);
    QVERIFY(window.session_page()->displayed_path_points() > 10);
  }

  void a_killed_game_is_reported_its_session_interrupted_and_its_trials_kept() {
    TestClinic clinic;
    GameProcess process(testing::play_executable());
    QSignalSpy ended(&process, &GameProcess::ended);
    process.start({QStringLiteral("reaching"), clinic.database().location(), clinic.patient_id,
                   1000, QStringLiteral("--headless")});
    db::TrialRepository trials(clinic.database());
    std::size_t committed = 0;
    QTRY_VERIFY_WITH_TIMEOUT(
        (committed = trials.list_for_patient(clinic.therapist, clinic.patient_id).value().size()) >=
            3,
        30'000);
    QVERIFY(process.running());
    ::kill(static_cast<pid_t>(process.process_id()), SIGKILL);
    QVERIFY(ended.wait(10'000));
    QCOMPARE(ended.front().at(0).toBool(), false);
    QCOMPARE(ended.front().at(1).toString(),
             GameProcess::tr("The game stopped unexpectedly (crashed or was killed)."));
    // The next look at the database finds the session abandoned.
    auto marked = db::mark_interrupted_sessions(clinic.database());
    QVERIFY(marked);
    QCOMPARE(marked.value().size(), std::size_t{1});
    auto session =
        db::SessionRepository(clinic.database()).get(clinic.therapist, marked.value()[0]);
    QCOMPARE(session.value().status, db::SessionStatus::kInterrupted);
    const auto kept = trials.list_for_session(clinic.therapist, session.value().id).value();
    QVERIFY(kept.size() >= committed);
    QVERIFY(kept.size() < 1000);
    for (std::size_t i = 0; i < kept.size(); ++i)
      QCOMPARE(kept[i].record.trial_index, static_cast<int>(i));  // none lost in between
  }
};

QTEST_MAIN(TestUiWorkflow)
#include "test_ui_workflow.moc"
