// The dashboard on a PostgreSQL server (runs when EGOREACH_TEST_PGSQL names one, skips
// otherwise; CI always sets it). Through the administration's location form, not a back
// door: a fresh server database is tested (empty), switched to and set up by the first-run
// dialog; a therapist signs in, creates and edits a patient with a measured body,
// prescribes, runs a planned headless session in its own egoreach-play process against
// the same server, reads its trials on the session page and in the progress charts, and
// archives the patient. Two dashboards on the server see each other's new patient after a
// refresh. The form reports an older schema (migrated at the next start) and refuses a
// newer one, and keeps a password only in the password file.

#include <QFile>
#include <QLineEdit>
#include <QSettings>
#include <QSignalSpy>
#include <QSqlQuery>
#include <QStandardItemModel>
#include <QtTest>

#include <sys/stat.h>

#include "admin/database_location_form.h"
#include "db_test_support.h"
#include "egoreach/db/accounts.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/schema.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"
#include "login/first_run_dialog.h"
#include "login/login_dialog.h"
#include "main_window.h"
#include "patients/patient_filter_model.h"
#include "patients/patient_form.h"
#include "patients/patient_list_page.h"
#include "patients/patient_page.h"
#include "programs/program_page.h"
#include "progress/progress_page.h"
#include "sessions/session_monitor.h"
#include "sessions/session_page.h"
#include "sessions/trial_table_model.h"
#include "settings/dashboard_settings.h"
#include "ui_test_support.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QSpinBox>
#include <QXYSeries>

using namespace egoreach;
using namespace egoreach::ui;
using egoreach::db::testing::ScratchDatabase;

namespace {

const db::PasswordCost kCost = db::PasswordCost::minimal();

// Fills the form with the server of `location` (EGOREACH_TEST_PGSQL's, a database of its own).
void fill(DatabaseLocationForm& form, const db::DatabaseLocation& location) {
  const db::PgConnectionInfo info = db::parse_pg_conninfo(location.pg_conninfo).value();
  form.set_backend(QStringLiteral("postgresql"));
  form.set_server(QString::fromStdString(info.host), QString::number(info.port),
                  QString::fromStdString(info.dbname), QString::fromStdString(info.user));
}

}  // namespace

class TestUiPostgresql : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    testing::use_private_settings(settings_dir_.path());
  }
  void init() { QSettings(QStringLiteral("EgoReach"), QStringLiteral("dashboard")).clear(); }

  void the_form_reports_each_schema_and_refuses_a_newer_one() {
    ScratchDatabase server(db::Backend::kPostgres);
    EGOREACH_REQUIRE_BACKEND(server);
    DatabaseLocationForm form;
    fill(form, server.location());
    QVERIFY2(form.test_connection(), qPrintable(form.status_text()));
    QVERIFY2(form.status_text().contains(QStringLiteral("empty")), qPrintable(form.status_text()));
    const int latest = db::latest_schema_version();
    {
      db::OpenOptions older;
      older.target_version = latest - 1;
      QVERIFY(db::Database::open(server.location(), older).ok());
    }
    QVERIFY2(form.test_connection(), qPrintable(form.status_text()));
    QVERIFY2(form.status_text().contains(QStringLiteral("version %1: the next start migrates it "
                                                        "to version %2")
                                             .arg(latest - 1)
                                             .arg(latest)),
             qPrintable(form.status_text()));
    {
      auto db = db::Database::open(server.location());  // migrated to this build's
      QVERIFY(db.ok());
    }
    QVERIFY2(form.test_connection(), qPrintable(form.status_text()));
    QVERIFY2(form.status_text().contains(QStringLiteral("version %1, this build's").arg(latest)),
             qPrintable(form.status_text()));
    {
      auto db = db::Database::open(server.location());
      QSqlQuery q(db.value().connection());
      QVERIFY(q.exec(QString::fromStdString(db.value().dialect().write_version(latest + 1))));
    }
    QVERIFY(!form.test_connection());
    QVERIFY2(form.status_text().contains(QStringLiteral("newer EgoReach")),
             qPrintable(form.status_text()));
    QVERIFY(!form.can_switch());
    QVERIFY(!form.switch_location());
    QCOMPARE(DashboardSettings::load().database_backend, QStringLiteral("sqlite"));
  }

  void a_password_is_kept_in_the_password_file_only() {
    ScratchDatabase server(db::Backend::kPostgres);
    EGOREACH_REQUIRE_BACKEND(server);
    DatabaseLocationForm form;
    fill(form, server.location());
    form.set_password(QStringLiteral("Ward3-Secret-42"), true);
    QVERIFY2(form.test_connection(), qPrintable(form.status_text()));
    QVERIFY(form.switch_location());
    QVERIFY(!testing::settings_file_text().contains(QStringLiteral("Ward3-Secret-42")));
    QVERIFY(!form.status_text().contains(QStringLiteral("Ward3-Secret-42")));
    QFile file(pgpass());
    QVERIFY(file.open(QIODevice::ReadOnly));
    const db::PgConnectionInfo info = db::parse_pg_conninfo(server.location().pg_conninfo).value();
    const QString line =
        QStringLiteral("%1:%2:%3:%4:Ward3-Secret-42")
            .arg(QString::fromStdString(info.host))
            .arg(info.port)
            .arg(QString::fromStdString(info.dbname), QString::fromStdString(info.user));
    QVERIFY2(QString::fromUtf8(file.readAll()).split(QLatin1Char('\n')).contains(line),
             qPrintable(line));
    struct stat st {};
    QCOMPARE(::stat(pgpass().toLocal8Bit().constData(), &st), 0);
    QCOMPARE(st.st_mode & 0777, 0600u);
  }

  void a_clinic_runs_on_the_server_from_the_first_start_to_an_archived_patient() {
    ScratchDatabase server(db::Backend::kPostgres);
    EGOREACH_REQUIRE_BACKEND(server);
    // The administrator points the workstation at the new server database.
    {
      DatabaseLocationForm form;
      fill(form, server.location());
      QVERIFY2(form.test_connection(), qPrintable(form.status_text()));
      QVERIFY(form.switch_location());
    }
    // The next start: what the settings name, found empty, set up by the first-run dialog.
    const db::DatabaseLocation location = DashboardSettings::load().database_location();
    QCOMPARE(location.backend, db::Backend::kPostgres);
    QVERIFY(needs_first_run(location));
    {
      FirstRunDialog first(location, kCost);
      QVERIFY(first.create_clinic(QStringLiteral("root"), QStringLiteral("root-pass-1"),
                                  QStringLiteral("root-pass-1")));
    }
    QVERIFY(!needs_first_run(location));
    auto opened = db::Database::open(location);
    QVERIFY2(opened.ok(), opened.ok() ? "" : opened.error().c_str());
    const db::Database& database = opened.value();
    QCOMPARE(database.read_mode(), db::ReadMode::kServer);
    {
      LoginDialog login(database, kCost);
      QVERIFY(login.sign_in(QStringLiteral("root"), QStringLiteral("root-pass-1")));
      QVERIFY(db::AccountRepository(database, kCost)
                  .create(*login.principal(), {"thera", "Thera Pist", db::Role::kTherapist,
                                               testing::kTherapistPassword, std::nullopt})
                  .ok());
    }
    LoginDialog login(database, kCost);
    QVERIFY(login.sign_in(QStringLiteral("thera"), testing::kTherapistPassword));
    const DashboardContext context{&database, *login.principal(), testing::play_executable()};
    MainWindow window(context, kCost);
    window.show();

    // A patient with a body measured with a tape, then edited.
    std::int64_t patient = 0;
    {
      PatientForm form(context, std::nullopt);
      form.pseudonym_field()->setText(QStringLiteral("PG-1"));
      form.height_field()->setText(QStringLiteral("1.70"));
      form.body_source_field()->setCurrentIndex(
          form.body_source_field()->findData(QStringLiteral("tape")));
      form.shoulder_width_field()->setText(QStringLiteral("0.36"));
      form.upper_arm_field()->setText(QStringLiteral("0.30"));
      form.forearm_field()->setText(QStringLiteral("0.26"));
      QVERIFY(form.save());
      patient = *form.patient_id();
    }
    {
      PatientForm form(context, patient);
      form.forearm_field()->setText(QStringLiteral("0.27"));
      form.birth_year_field()->setText(QStringLiteral("1950"));
      QVERIFY(form.save());
    }
    auto stored = db::PatientRepository(database).get(context.principal, patient);
    QVERIFY(stored.ok());
    QCOMPARE(stored.value().data.body_source, std::string("tape"));
    QCOMPARE(stored.value().data.forearm_m, std::optional<double>(0.27));
    QCOMPARE(stored.value().data.shoulder_width_m, std::optional<double>(0.36));
    QCOMPARE(stored.value().data.birth_year, std::optional<int>(1950));

    // A program of the reaching game, 4 trials.
    window.open_patient(patient);
    QVERIFY(window.show_page(QStringLiteral("program")));
    ProgramPage* program = window.program_page();
    for (int r = 0; r < program->games_model()->rowCount(); ++r) {
      if (program->games_model()->item(r)->text() == QStringLiteral("reaching"))
        program->games_model()->item(r)->setCheckState(Qt::Checked);
    }
    program->trials_field()->setValue(4);
    QVERIFY(program->save());

    // The planned session, played by a simulated patient in egoreach-play on the server.
    window.open_patient(patient);
    SessionMonitor* monitor = window.patient_page()->monitor();
    QSignalSpy finished(monitor, &SessionMonitor::finished);
    QVERIFY(window.patient_page()->start_session(QStringLiteral("reaching"), kModeHeadless));
    QVERIFY(finished.wait(120'000));
    QVERIFY2(finished.front().front().toBool(), qPrintable(monitor->status_text()));
    const std::int64_t session = monitor->session_id();
    auto played = db::SessionRepository(database).get(context.principal, session);
    QCOMPARE(played.value().status, db::SessionStatus::kCompleted);
    auto trials = db::TrialRepository(database).list_for_session(context.principal, session);
    QCOMPARE(trials.value().size(), std::size_t{4});

    // Its trials on the session page, its point in the progress charts.
    window.open_session(session);
    QCOMPARE(window.current_page(), QStringLiteral("session"));
    QCOMPARE(window.session_page()->trials()->rowCount(), 4);
    QVERIFY(window.session_page()->real_path_points() > 10);
    window.open_patient(patient);
    QVERIFY(window.show_page(QStringLiteral("progress")));
    const auto& charts = window.progress_page()->charts();
    QVERIFY(!charts.empty());
    const auto gain_points = static_cast<QXYSeries*>(charts[0]->chart()->series().at(1))->points();
    QCOMPARE(gain_points.size(), 1);
    QCOMPARE(gain_points.front().y(), trials.value().front().record.gain_db);

    // Archived: off the list, kept in the database.
    window.open_patient(patient);
    QVERIFY(window.patient_page()->toggle_archived(false));
    QVERIFY(window.patient_page()->archived());
    window.patient_list()->reload();
    QCOMPARE(window.patient_list()->filter()->rowCount(), 0);
    QCOMPARE(
        db::TrialRepository(database).list_for_session(context.principal, session).value().size(),
        std::size_t{4});
  }

  void two_dashboards_see_each_others_new_patient_after_a_refresh() {
    ScratchDatabase server(db::Backend::kPostgres);
    EGOREACH_REQUIRE_BACKEND(server);
    auto first = db::Database::open(server.location());
    auto second = db::Database::open(server.location());
    QVERIFY(first.ok() && second.ok());
    const db::Principal staff = db::Principal::local_operator();
    const DashboardContext a{&first.value(), staff, testing::play_executable()};
    const DashboardContext b{&second.value(), staff, testing::play_executable()};
    PatientListPage ward1(a), ward2(b);
    QCOMPARE(ward2.filter()->rowCount(), 0);
    db::PatientData p;
    p.pseudonym = "WARD1-NEW";
    QVERIFY(db::PatientRepository(first.value()).create(staff, p).ok());
    ward1.reload();
    QCOMPARE(ward1.filter()->rowCount(), 1);
    QCOMPARE(ward2.filter()->rowCount(), 0);  // not before its refresh
    ward2.reload();
    QCOMPARE(ward2.filter()->rowCount(), 1);
    p.pseudonym = "WARD2-NEW";
    QVERIFY(db::PatientRepository(second.value()).create(staff, p).ok());
    ward1.reload();
    QCOMPARE(ward1.filter()->rowCount(), 2);
  }

 private:
  QString pgpass() const { return settings_dir_.path() + QStringLiteral("/pgpass"); }
  QTemporaryDir settings_dir_;
};

QTEST_MAIN(TestUiPostgresql)
#include "test_ui_postgresql.moc"
