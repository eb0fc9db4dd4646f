// The patient kiosk: only the prescribed session can be started; no therapist function is
// reachable, through the window or through the data layer. A session the kiosk planned
// that no game claimed is planned again at the next start, not left behind.

#include <QAction>
#include <QChart>
#include <QChartView>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QRadioButton>
#include <QXYSeries>
#include <QtTest>

#include <algorithm>

#include <csignal>

#include "admin/admin_page.h"
#include "common/game_process.h"
#include "egoreach/db/accounts.h"
#include "egoreach/db/audit_log.h"
#include "egoreach/db/calibrations.h"
#include "egoreach/db/patient_record.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/questionnaires.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"
#include "kiosk/due_questionnaires.h"
#include "kiosk/kiosk_page.h"
#include "kiosk/kiosk_questionnaire.h"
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

// A program of `per_week` sessions a week and `completed` completed sessions of it.
std::pair<std::int64_t, std::vector<std::int64_t>> program_with_sessions(const TestClinic& clinic,
                                                                         int per_week,
                                                                         int completed) {
  db::ProgramData program;
  program.patient_id = clinic.patient_id;
  program.name = "home";
  program.games = {"reaching"};
  program.sessions_per_week = per_week;
  program.trials_per_session = 3;
  auto id = db::ProgramRepository(clinic.database()).create(clinic.therapist, program);
  if (!id)
    qFatal("%s", id.error().c_str());
  std::vector<std::int64_t> sessions;
  db::SessionRepository repo(clinic.database());
  for (int k = 0; k < completed; ++k) {
    auto running = repo.start(clinic.therapist, clinic.patient_id, id.value(), "reaching",
                              1'750'000'000'000 + k * 86'400'000LL);
    if (!running)
      qFatal("%s", running.error().c_str());
    if (Status s = repo.finish(clinic.therapist, running.value(), db::SessionStatus::kCompleted);
        !s)
      qFatal("%s", s.error().c_str());
    sessions.push_back(running.value().id);
  }
  return {id.value(), sessions};
}

// On the indicator: a radio button takes clicks on its circle and text only.
void click(QRadioButton* button) {
  QTest::mouseClick(button, Qt::LeftButton, {}, QPoint(6, button->height() / 2));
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

  void after_a_completed_session_the_kiosk_asks_the_veq_one_item_per_screen() {
    TestClinic clinic;
    const auto [program, sessions] = program_with_sessions(clinic, 3, 1);
    MainWindow window(clinic.context(clinic.kiosk), TestClinic::cost());
    window.show();
    KioskQuestionnaire* q = window.kiosk_page()->questionnaire();
    QVERIFY(q);
    QCOMPARE(q->instrument().id, std::string("veq"));
    // Still nothing of the therapist's: no menu, no page, only the questionnaire's buttons.
    QVERIFY(window.findChildren<QMenu*>().isEmpty());
    for (const char* page :
         {"patients", "patient", "program", "progress", "session", "questionnaires", "admin"})
      QVERIFY2(!window.show_page(QString::fromLatin1(page)), page);
    const QStringList own = {QStringLiteral("questionnaire_back"),
                             QStringLiteral("questionnaire_next"),
                             QStringLiteral("questionnaire_confirm")};
    for (QAbstractButton* b : q->findChildren<QAbstractButton*>())
      QVERIFY2(qobject_cast<QRadioButton*>(b) || own.contains(b->objectName()),
               qPrintable(b->text()));
    auto* next = q->findChild<QPushButton*>(QStringLiteral("questionnaire_next"));
    auto* back = q->findChild<QPushButton*>(QStringLiteral("questionnaire_back"));
    auto* send = q->findChild<QPushButton*>(QStringLiteral("questionnaire_confirm"));
    // Next refuses an unanswered item, saying so; nothing is stored.
    QTest::mouseClick(next, Qt::LeftButton);
    QCOMPARE(q->screen(), 0);
    QCOMPARE(q->problem_text(), KioskQuestionnaire::tr("Please choose an answer."));
    const int x[] = {7, 6, 5, 4, 1, 2, 3, 4, 7, 7, 7, 6};
    const auto& items = q->instrument().items;
    QCOMPARE(items.size(), std::size_t{12});
    for (int k = 0; k < 12; ++k) {
      QCOMPARE(q->screen(), k);
      // One item per screen: only this item's buttons are visible.
      for (QRadioButton* b : q->findChildren<QRadioButton*>())
        QCOMPARE(b->isVisible(), b->objectName().startsWith(QString::fromStdString(items[k].id) +
                                                            QLatin1Char('_')));
      click(q->findChild<QRadioButton*>(QString::fromStdString(items[k].id) +
                                        QStringLiteral("_%1").arg(k == 4 ? 2 : x[k])));
      QTest::mouseClick(next, Qt::LeftButton);
    }
    QCOMPARE(q->screen(), 12);
    QVERIFY(send->isVisible() && !next->isVisible());
    // Back to item 5 to change its answer, then forward again.
    for (int k = 12; k > 4; --k)
      QTest::mouseClick(back, Qt::LeftButton);
    QCOMPARE(q->screen(), 4);
    click(q->findChild<QRadioButton*>(QStringLiteral("ag1_1")));
    for (int k = 4; k < 12; ++k)
      QTest::mouseClick(next, Qt::LeftButton);
    QVERIFY(db::QuestionnaireRepository(clinic.database())
                .list_for_patient(clinic.therapist, clinic.patient_id)
                .value()
                .empty());
    QTest::mouseClick(send, Qt::LeftButton);
    QCOMPARE(window.kiosk_page()->questionnaire(), nullptr);
    QCOMPARE(window.kiosk_page()->status_text(),
             KioskPage::tr("Thank you, your answers are saved."));

    auto responses = db::QuestionnaireRepository(clinic.database())
                         .list_for_patient(clinic.therapist, clinic.patient_id)
                         .value();
    QCOMPARE(responses.size(), std::size_t{1});
    const db::QuestionnaireResponse& r = responses.front();
    QCOMPARE(r.data.session_id, std::optional<std::int64_t>(sessions.front()));
    QCOMPARE(r.data.instrument, std::string("veq"));
    // Means of items 1-4, 5-8 and 9-12 (Roth & Latoschik 2020).
    QCOMPARE(r.data.scores, (std::map<std::string, double>{
                                {"ownership", 5.5}, {"agency", 2.5}, {"change", 6.75}}));
    // Stored by the kiosk account.
    auto audit = db::AuditLog(clinic.database()).list(clinic.admin);
    QVERIFY(audit);
    bool by_kiosk = false;
    for (const db::AuditEntry& e : audit.value()) {
      if (e.table_name == "questionnaire_responses")
        by_kiosk = e.actor_user_id == clinic.kiosk.user_id;
    }
    QVERIFY(by_kiosk);
    // Answered: not asked again.
    KioskPage again(clinic.context(clinic.kiosk));
    QCOMPARE(again.questionnaire(), nullptr);

    // In the therapist's charts.
    MainWindow staff(clinic.context(clinic.therapist), TestClinic::cost());
    QVERIFY(staff.show_page(QStringLiteral("progress")));
    QVERIFY(staff.progress_page()->score_charts().count("veq"));
    QChart* chart = staff.progress_page()->score_charts().at("veq")->chart();
    std::map<QString, double> last;
    for (QAbstractSeries* s : chart->series())
      last[s->name()] = static_cast<QXYSeries*>(s)->points().back().y();
    QCOMPARE(last.size(), std::size_t{3});
    QCOMPARE(last.begin()->second, 2.5);  // Agency, first by name in English

    // And in the progress report, in the model and in the PDF's text.
    const auto report =
        testing::read_report(clinic.database(), clinic.therapist, clinic.patient_id);
    QVERIFY(report);
    const auto veq =
        std::find_if(report->model.instruments.begin(), report->model.instruments.end(),
                     [](const report::ReportInstrument& i) { return i.id == "veq"; });
    QVERIFY(veq != report->model.instruments.end());
    QCOMPARE(veq->history.size(), std::size_t{1});
    QCOMPARE(veq->history.front().scores.size(), std::size_t{3});
    QVERIFY2(report->text.contains(veq->title), qPrintable(report->text.left(3000)));
  }

  void the_sus_is_asked_once_per_program_after_a_week_of_sessions() {
    TestClinic clinic;
    const auto [program, sessions] = program_with_sessions(clinic, 2, 1);
    const auto due = [&] {
      std::vector<std::pair<std::string, std::int64_t>> out;
      auto d = due_questionnaires(clinic.database(), clinic.kiosk, clinic.patient_id);
      if (!d)
        qFatal("%s", d.error().c_str());
      for (const DueQuestionnaire& q : d.value())
        out.emplace_back(q.instrument, q.session_id);
      return out;
    };
    using Due = std::vector<std::pair<std::string, std::int64_t>>;
    QCOMPARE(due(), (Due{{"veq", sessions[0]}}));
    // A stopped session counts for nothing; a second completed one makes a week.
    db::SessionRepository repo(clinic.database());
    auto stopped =
        repo.start(clinic.therapist, clinic.patient_id, program, "reaching", 1'760'000'000'000);
    QVERIFY(stopped);
    QVERIFY(repo.finish(clinic.therapist, stopped.value(), db::SessionStatus::kStopped));
    QCOMPARE(due(), (Due{{"veq", sessions[0]}}));
    auto second =
        repo.start(clinic.therapist, clinic.patient_id, program, "reaching", 1'770'000'000'000);
    QVERIFY(second);
    QVERIFY(repo.finish(clinic.therapist, second.value(), db::SessionStatus::kCompleted));
    QCOMPARE(due(), (Due{{"veq", second.value().id}, {"sus", second.value().id}}));
    db::QuestionnaireResponseData sus;
    sus.patient_id = clinic.patient_id;
    sus.session_id = second.value().id;
    sus.instrument = "sus";
    sus.instrument_version = "1.0";
    for (int i = 1; i <= 10; ++i)
      sus.answers["q" + std::to_string(i)] = 3;
    QVERIFY(db::QuestionnaireRepository(clinic.database()).create(clinic.kiosk, sus));
    QCOMPARE(due(), (Due{{"veq", second.value().id}}));
    // The SUS belongs to the program: not asked again after later sessions.
    auto third =
        repo.start(clinic.therapist, clinic.patient_id, program, "reaching", 1'780'000'000'000);
    QVERIFY(third);
    QVERIFY(repo.finish(clinic.therapist, third.value(), db::SessionStatus::kCompleted));
    QCOMPARE(due(), (Due{{"veq", third.value().id}}));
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
