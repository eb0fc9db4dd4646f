// Sessions started from the dashboard and followed live: the therapist starts a session
// of the active program from the patient's page (a simulated patient, in its own
// egoreach-play process); the monitor lists every committed trial within a few seconds of
// its commit, its counts match the database, the gain in force and the current target are
// shown; the stop button ends the game cleanly mid-session (the session 'stopped', its
// trials listed); a game killed mid-session is reported, its session interrupted, its
// trials listed, and the dashboard stays up.
#include <QtTest>

#include <csignal>
#include <memory>

#include <QPushButton>

#include "common/display_text.h"
#include "common/game_process.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"
#include "main_window.h"
#include "patients/patient_page.h"
#include "sessions/session_monitor.h"
#include "sessions/trial_table_model.h"
#include "ui_test_support.h"

using namespace egoreach;
using namespace egoreach::ui;
using egoreach::ui::testing::TestClinic;

namespace {

bool prescribe(const TestClinic& clinic, int trials) {
  db::ProgramData program;
  program.patient_id = clinic.patient_id;
  program.name = "monitored";
  program.games = {"reaching"};
  program.trials_per_session = trials;
  program.gain_policy = "fixed";
  program.gain_db = 1.0;
  program.min_gain_db = -1.0;
  program.max_gain_db = 2.0;
  return db::ProgramRepository(clinic.database()).create(clinic.therapist, program).ok();
}

// The therapist's window on the patient's page, with a program of `trials` reaching trials.
std::unique_ptr<MainWindow> patient_window(const TestClinic& clinic, int trials) {
  if (!prescribe(clinic, trials))
    return nullptr;
  auto window = std::make_unique<MainWindow>(clinic.context(clinic.therapist), TestClinic::cost());
  window->show();
  window->open_patient(clinic.patient_id);
  return window;
}

std::vector<db::Trial> stored_trials(const TestClinic& clinic, std::int64_t session) {
  auto t = db::TrialRepository(clinic.database()).list_for_session(clinic.therapist, session);
  return t ? t.value() : std::vector<db::Trial>{};
}

// The monitor's rows against the stored trials: the same trials, in order, with the same
// outcome and gain.
void compare_with_database(const TrialTableModel& shown, const std::vector<db::Trial>& stored) {
  QVERIFY(shown.trials().size() <= stored.size());
  for (std::size_t i = 0; i < shown.trials().size(); ++i) {
    const db::TrialRecord& a = shown.trials()[i].record;
    const db::TrialRecord& b = stored[i].record;
    QCOMPARE(a.trial_index, b.trial_index);
    QCOMPARE(a.success, b.success);
    QCOMPARE(a.gain_db, b.gain_db);
  }
}

}  // namespace

class TestUiSessions : public QObject {
  Q_OBJECT

 private slots:
  void a_session_started_from_the_patient_page_is_followed_to_its_end() {
    TestClinic clinic;
    const auto window = patient_window(clinic, 5);
    QVERIFY(window);
    PatientPage* page = window->patient_page();
    SessionMonitor* monitor = page->monitor();
    QSignalSpy finished(monitor, &SessionMonitor::finished);
    QSignalSpy shown(monitor, &SessionMonitor::trial_shown);
    QVERIFY(page->start_session(QStringLiteral("reaching"), kModeHeadless));
    // Planned before the game exists, as the signed-in therapist, with the announced gain.
    auto planned =
        db::SessionRepository(clinic.database()).get(clinic.therapist, monitor->session_id());
    QVERIFY(planned);
    QCOMPARE(planned.value().started_by, clinic.therapist.describe());
    QCOMPARE(planned.value().planned_trials, std::optional<int>(5));
    QVERIFY(!page->start_session(QStringLiteral("reaching"), kModeHeadless));  // one at a time
    QVERIFY(finished.wait(120'000));
    QVERIFY2(finished.front().front().toBool(), qPrintable(monitor->status_text()));
    // Every trial shown, in order, each once.
    QCOMPARE(shown.size(), 5);
    for (int n = 0; n < shown.size(); ++n)
      QCOMPARE(shown.at(n).front().toInt(), n + 1);
    const std::vector<db::Trial> stored = stored_trials(clinic, monitor->session_id());
    QCOMPARE(stored.size(), std::size_t{5});
    QCOMPARE(monitor->trials()->rowCount(), 5);
    compare_with_database(*monitor->trials(), stored);
    int successes = 0;
    for (const db::Trial& t : stored)
      successes += t.record.success ? 1 : 0;
    QVERIFY2(monitor->counts_text().contains(QStringLiteral("5 of 5")),
             qPrintable(monitor->counts_text()));
    QVERIFY2(monitor->counts_text().contains(QLocale().toString(100.0 * successes / 5, 'f', 0) +
                                             QStringLiteral(" %")),
             qPrintable(monitor->counts_text()));
    QVERIFY2(monitor->gain_text().contains(gain_text(stored.back().record.gain_db)),
             qPrintable(monitor->gain_text()));
    QVERIFY2(!monitor->target_text().isEmpty(), "no current target was shown");
    QVERIFY2(monitor->status_text().contains(status_text("completed")),
             qPrintable(monitor->status_text()));
    QCOMPARE(db::SessionRepository(clinic.database())
                 .get(clinic.therapist, monitor->session_id())
                 .value()
                 .status,
             db::SessionStatus::kCompleted);
  }

  void the_stop_button_ends_the_game_cleanly_mid_session() {
    TestClinic clinic;
    const auto window = patient_window(clinic, 1000);
    QVERIFY(window);
    SessionMonitor* monitor = window->patient_page()->monitor();
    QSignalSpy finished(monitor, &SessionMonitor::finished);
    QVERIFY(window->patient_page()->start_session(QStringLiteral("reaching"), kModeHeadless));
    const std::int64_t session = monitor->session_id();
    // Each committed trial is listed within a bounded wait of a few seconds (generous: the
    // machine may be loaded), for several trials in a row.
    for (std::size_t want = 1; want <= 3; ++want) {
      std::size_t committed = 0;
      QTRY_VERIFY_WITH_TIMEOUT((committed = stored_trials(clinic, session).size()) >= want, 60'000);
      QTRY_VERIFY_WITH_TIMEOUT(static_cast<std::size_t>(monitor->trials()->rowCount()) >= committed,
                               5'000);
      compare_with_database(*monitor->trials(), stored_trials(clinic, session));
    }
    QVERIFY(monitor->running());
    QVERIFY(monitor->stop_button()->isEnabled());
    QTest::mouseClick(monitor->stop_button(), Qt::LeftButton);
    QVERIFY(finished.wait(60'000));
    QVERIFY2(finished.front().front().toBool(), qPrintable(monitor->status_text()));
    const db::Session ended =
        db::SessionRepository(clinic.database()).get(clinic.therapist, session).value();
    QCOMPARE(ended.status, db::SessionStatus::kStopped);
    QVERIFY2(monitor->status_text().contains(status_text("stopped")),
             qPrintable(monitor->status_text()));
    const std::vector<db::Trial> kept = stored_trials(clinic, session);
    QVERIFY(kept.size() >= 3 && kept.size() < 1000);
    QCOMPARE(monitor->trials()->rowCount(), static_cast<int>(kept.size()));
    compare_with_database(*monitor->trials(), kept);
    for (std::size_t i = 0; i < kept.size(); ++i)
      QCOMPARE(kept[i].record.trial_index, static_cast<int>(i));
    QVERIFY(!monitor->running());
    // The session is in the patient's list, stopped.
    QVERIFY(testing::visible_texts(window->patient_page()).contains(status_text("stopped")));
  }

  void a_killed_game_is_reported_in_the_monitor_and_the_dashboard_stays_up() {
    TestClinic clinic;
    const auto window = patient_window(clinic, 1000);
    QVERIFY(window);
    SessionMonitor* monitor = window->patient_page()->monitor();
    QSignalSpy finished(monitor, &SessionMonitor::finished);
    QVERIFY(window->patient_page()->start_session(QStringLiteral("reaching"), kModeHeadless));
    const std::int64_t session = monitor->session_id();
    QTRY_VERIFY_WITH_TIMEOUT(monitor->trials()->rowCount() >= 2, 60'000);
    QVERIFY(monitor->game_process_id() > 0);
    ::kill(static_cast<pid_t>(monitor->game_process_id()), SIGKILL);
    QVERIFY(finished.wait(30'000));
    QCOMPARE(finished.front().front().toBool(), false);
    QVERIFY2(monitor->status_text().contains(
                 GameProcess::tr("The game stopped unexpectedly (crashed or was killed).")),
             qPrintable(monitor->status_text()));
    QVERIFY2(monitor->status_text().contains(status_text("interrupted")),
             qPrintable(monitor->status_text()));
    QCOMPARE(db::SessionRepository(clinic.database()).get(clinic.therapist, session).value().status,
             db::SessionStatus::kInterrupted);
    const std::vector<db::Trial> kept = stored_trials(clinic, session);
    QVERIFY(kept.size() >= 2);
    QCOMPARE(monitor->trials()->rowCount(), static_cast<int>(kept.size()));
    // The dashboard is still up and can start the next session.
    QVERIFY(window->isVisible());
    QVERIFY(window->patient_page()->start_session(QStringLiteral("reaching"), kModeHeadless));
    monitor->stop();
    QVERIFY(finished.wait(60'000));
  }

  void a_session_that_cannot_be_planned_says_why_and_starts_nothing() {
    TestClinic clinic;
    db::ProgramData program;
    program.patient_id = clinic.patient_id;
    program.name = "needs a calibration";
    program.games = {"reaching"};
    program.trials_per_session = 5;
    program.gain_policy = "below_jnd";
    program.gain_db = 0.0;
    program.min_gain_db = 0.0;
    program.max_gain_db = 2.0;
    QVERIFY(db::ProgramRepository(clinic.database()).create(clinic.therapist, program));
    MainWindow window(clinic.context(clinic.therapist), TestClinic::cost());
    window.open_patient(clinic.patient_id);
    SessionMonitor* monitor = window.patient_page()->monitor();
    QVERIFY(!window.patient_page()->start_session(QStringLiteral("reaching"), kModeHeadless));
    QVERIFY(!monitor->running());
    QVERIFY2(monitor->status_text().contains(
                 SessionMonitor::tr("The session could not be planned: %1").arg(QString())),
             qPrintable(monitor->status_text()));
    QVERIFY(db::SessionRepository(clinic.database())
                .list_for_patient(clinic.therapist, clinic.patient_id)
                .value()
                .empty());
  }
};

QTEST_MAIN(TestUiSessions)
#include "test_ui_sessions.moc"
