// The patient kiosk: only the prescribed session can be started; no therapist function is
// reachable, through the window or through the data layer. A session the kiosk planned
// that no game claimed is planned again at the next start, not left behind.

#include <QAction>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QtTest>

#include <csignal>

#include "admin/admin_page.h"
#include "common/game_process.h"
#include "egoreach/db/accounts.h"
#include "egoreach/db/audit_log.h"
#include "egoreach/db/calibrations.h"
#include "egoreach/db/patient_record.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"
#include "kiosk/kiosk_page.h"
#include "main_window.h"
#include "patients/patient_list_page.h"
#include "patients/patient_page.h"
#include "programs/program_page.h"
#include "progress/progress_page.h"
#include "sessions/session_page.h"
#include "ui_test_support.h"

using namespace egoreach;
using namespace egoreach::ui;
using egoreach::ui::testing::TestClinic;

namespace {

// An active program of the reaching game for the clinic's patient.
bool prescribe_reaching(const TestClinic& clinic, const char* name, int trials) {
  db::ProgramData program;
  program.patient_id = clinic.patient_id;
  program.name = name;
  program.games = {"reaching"};
  program.trials_per_session = trials;
  return db::ProgramRepository(clinic.database()).create(clinic.therapist, program).ok();
}

}  // namespace

class TestUiKiosk : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void the_window_has_nothing_but_the_prescribed_session() {
    TestClinic clinic;
    QVERIFY(prescribe_reaching(clinic, "home", 3));
    MainWindow window(clinic.context(clinic.kiosk), TestClinic::cost());
    window.show();
    QCOMPARE(window.current_page(), QStringLiteral("kiosk"));
    QVERIFY(!window.menuBar()->isVisible());
    QVERIFY(window.findChildren<PatientListPage*>().isEmpty());
    QVERIFY(window.findChildren<PatientPage*>().isEmpty());
    QVERIFY(window.findChildren<ProgramPage*>().isEmpty());
    QVERIFY(window.findChildren<ProgressPage*>().isEmpty());
    QVERIFY(window.findChildren<SessionPage*>().isEmpty());
    QVERIFY(window.findChildren<AdminPage*>().isEmpty());
    for (const char* page :
         {"patients", "patient", "program", "progress", "session", "questionnaires", "admin"})
      QVERIFY2(!window.show_page(QString::fromLatin1(page)), page);
    QCOMPARE(window.current_page(), QStringLiteral("kiosk"));
    // No menu action and no shortcut lead anywhere else.
    QVERIFY(window.findChildren<QMenu*>().isEmpty());
    for (QAction* action : window.findChildren<QAction*>())
      QVERIFY2(action->shortcut().isEmpty(), qPrintable(action->text()));
    // The only buttons start the prescribed games.
    QStringList buttons;
    for (QPushButton* b : window.kiosk_page()->findChildren<QPushButton*>())
      buttons << b->text();
    QCOMPARE(buttons, QStringList{KioskPage::tr("Start: %1").arg(QStringLiteral("reaching"))});
    QCOMPARE(window.kiosk_page()->prescribed_games(), QStringList{QStringLiteral("reaching")});
    QVERIFY(!window.kiosk_page()->start(QStringLiteral("calibration")));  // not prescribed
  }

  void a_killed_game_is_reported_and_its_session_interrupted_at_once() {
    TestClinic clinic;
    QVERIFY(prescribe_reaching(clinic, "long", 1000));
    MainWindow window(clinic.context(clinic.kiosk), TestClinic::cost());
    KioskPage* kiosk = window.kiosk_page();
    QVERIFY(kiosk->start(QStringLiteral("reaching")));
    db::TrialRepository trials(clinic.database());
    QTRY_VERIFY_WITH_TIMEOUT(
        trials.list_for_patient(clinic.therapist, clinic.patient_id).value().size() >= 3, 30'000);
    QVERIFY(kiosk->game_process_id() > 0);
    ::kill(static_cast<pid_t>(kiosk->game_process_id()), SIGKILL);
    QTRY_COMPARE_WITH_TIMEOUT(
        kiosk->status_text(),
        GameProcess::tr("The game stopped unexpectedly (crashed or was killed)."), 10'000);
    // Marked by the dashboard itself, without waiting for another opening of the database.
    auto sessions = db::SessionRepository(clinic.database())
                        .list_for_patient(clinic.therapist, clinic.patient_id);
    QCOMPARE(sessions.value().size(), std::size_t{1});
    QCOMPARE(sessions.value().front().status, db::SessionStatus::kInterrupted);
    QVERIFY(trials.list_for_session(clinic.therapist, sessions.value().front().id).value().size() >=
            3);
    // The kiosk can start again.
    QVERIFY(kiosk->game_process_id() == 0);
  }

  void a_session_no_game_claimed_is_planned_again_not_added() {
    TestClinic clinic;
    QVERIFY(prescribe_reaching(clinic, "home", 3));
    // A game that cannot start never claims the session the kiosk planned.
    DashboardContext context = clinic.context(clinic.kiosk);
    context.play_executable = QStringLiteral("/nonexistent/egoreach-play");
    KioskPage kiosk(context);
    const QString failed =
        GameProcess::tr("The game could not be started (%1).").arg(context.play_executable);
    for (int attempt = 0; attempt < 3; ++attempt) {
      QVERIFY(kiosk.start(QStringLiteral("reaching")));
      QTRY_COMPARE_WITH_TIMEOUT(kiosk.status_text(), failed, 10'000);
    }
    auto sessions = db::SessionRepository(clinic.database())
                        .list_for_patient(clinic.therapist, clinic.patient_id);
    QCOMPARE(sessions.value().size(), std::size_t{1});
    QCOMPARE(sessions.value().front().status, db::SessionStatus::kPlanned);
    QCOMPARE(sessions.value().front().started_by, clinic.kiosk.describe());
    // The real game then plays that very session.
    context.play_executable = testing::play_executable();
    KioskPage working(context);
    QVERIFY(working.start(QStringLiteral("reaching")));
    QTRY_COMPARE_WITH_TIMEOUT(working.status_text(),
                              KioskPage::tr("Well done, the session is over."), 60'000);
    sessions = db::SessionRepository(clinic.database())
                   .list_for_patient(clinic.therapist, clinic.patient_id);
    QCOMPARE(sessions.value().size(), std::size_t{1});
    QCOMPARE(sessions.value().front().status, db::SessionStatus::kCompleted);
  }

  void without_a_program_the_kiosk_can_start_nothing() {
    TestClinic clinic;
    MainWindow window(clinic.context(clinic.kiosk), TestClinic::cost());
    QVERIFY(window.kiosk_page()->prescribed_games().isEmpty());
    QVERIFY(window.kiosk_page()->findChildren<QPushButton*>().isEmpty());
    QVERIFY(!window.kiosk_page()->start(QStringLiteral("reaching")));
  }

  void the_data_layer_refuses_the_kiosk_every_therapist_function() {
    TestClinic clinic;
    const db::Database& d = clinic.database();
    const db::Principal& k = clinic.kiosk;
    db::PatientData other;
    other.pseudonym = "OTHER";
    auto other_id = db::PatientRepository(d).create(clinic.therapist, other);
    QVERIFY(other_id);
    QVERIFY(!db::PatientRepository(d).list(k));
    QVERIFY(!db::PatientRepository(d).create(k, other));
    QVERIFY(!db::PatientRepository(d).get(k, other_id.value()));
    QVERIFY(!db::PatientRepository(d).update(k, clinic.patient_id, other));
    db::ProgramData program;
    program.patient_id = clinic.patient_id;
    program.name = "self-prescribed";
    program.games = {"reaching"};
    QVERIFY(!db::ProgramRepository(d).create(k, program));
    db::CalibrationData cal{clinic.patient_id,           0.4, 0.6, 0.6, 1.6, 9.0, "",
                            calibration::Censoring::none};
    QVERIFY(!db::CalibrationRepository(d).create(k, cal));
    QVERIFY(!db::AuditLog(d).list(k));
    QVERIFY(!db::AccountRepository(d, TestClinic::cost()).list(k));
    QVERIFY(!db::load_patient_record(d, k, clinic.patient_id));
    // Its own patient it may read.
    QVERIFY(db::PatientRepository(d).get(k, clinic.patient_id));
  }
};

QTEST_MAIN(TestUiKiosk)
#include "test_ui_kiosk.moc"
