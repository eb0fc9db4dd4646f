// Administration: accounts (validation per field), the audit log's filters, backup and
// check in a worker thread; only administrators get the page. The database location: each
// server field checked under it, nothing saved while one is refused or before a server
// passed its test, an unreachable server refused, the file switched back to, and the
// single connection line of older settings read into the fields with its password removed
// from the settings file. (The location form against a real server: test_ui_postgresql.)

#include <QFile>
#include <QSettings>
#include <QStandardItemModel>
#include <QtTest>

#include "admin/admin_page.h"
#include "admin/audit_log_model.h"
#include "admin/database_location_form.h"
#include "admin/restore_backup.h"
#include "egoreach/db/accounts.h"
#include "egoreach/db/maintenance.h"
#include "egoreach/db/patients.h"
#include "main_window.h"
#include "settings/dashboard_settings.h"
#include "ui_test_support.h"

using namespace egoreach;
using namespace egoreach::ui;
using egoreach::ui::testing::TestClinic;

class TestUiAdmin : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    testing::use_private_settings(settings_dir_.path());
  }
  void init() { QSettings(QStringLiteral("EgoReach"), QStringLiteral("dashboard")).clear(); }

  void only_administrators_get_the_page() {
    TestClinic clinic;
    MainWindow therapist(clinic.context(clinic.therapist), TestClinic::cost());
    QVERIFY(!therapist.admin_page());
    QVERIFY(!therapist.show_page(QStringLiteral("admin")));
    MainWindow admin(clinic.context(clinic.admin), TestClinic::cost());
    QVERIFY(admin.admin_page());
    QVERIFY(admin.show_page(QStringLiteral("admin")));
  }

  void account_form_refuses_each_bad_field_and_creates_nothing() {
    TestClinic clinic;
    const DashboardContext context = clinic.context(clinic.admin);
    AdminPage page(context, TestClinic::cost());
    const int before = page.accounts()->rowCount();
    QCOMPARE(before, 3);
    struct Case {
      const char* field;
      QString user, name, role, password;
      std::optional<std::int64_t> patient;
    };
    const QString t = QStringLiteral("therapist");
    const QString good = QStringLiteral("password-123");
    const std::vector<Case> cases = {
        {"username", QString(), QStringLiteral("N"), t, good, {}},
        {"username", QStringLiteral("thera"), QStringLiteral("N"), t, good, {}},  // taken
        {"display_name", QStringLiteral("u1"), QStringLiteral(" "), t, good, {}},
        {"role", QStringLiteral("u1"), QStringLiteral("N"), QStringLiteral("boss"), good, {}},
        {"password", QStringLiteral("u1"), QStringLiteral("N"), t, QStringLiteral("1234567"), {}},
        {"patient",
         QStringLiteral("u1"),
         QStringLiteral("N"),
         QStringLiteral("patient_kiosk"),
         good,
         {}},
        {"patient", QStringLiteral("u1"), QStringLiteral("N"), t, good, clinic.patient_id},
    };
    for (const Case& c : cases) {
      QVERIFY2(!page.create_account(c.user, c.name, c.role, c.password, c.patient), c.field);
      QVERIFY2(!page.account_errors().message(QString::fromLatin1(c.field)).isEmpty(), c.field);
      QCOMPARE(page.accounts()->rowCount(), before);
    }
    QVERIFY(page.create_account(QStringLiteral("u1"), QStringLiteral("New One"),
                                QStringLiteral("patient_kiosk"), good, clinic.patient_id));
    QCOMPARE(page.accounts()->rowCount(), before + 1);
    auto who = db::AccountRepository(clinic.database(), TestClinic::cost())
                   .authenticate("u1", good.toStdString());
    QVERIFY(who);
    QCOMPARE(who.value().role, db::Role::kPatientKiosk);
    QCOMPARE(*who.value().patient_id, clinic.patient_id);
  }

  void audit_log_filters_by_user_patient_and_dates() {
    TestClinic clinic;
    db::PatientData p;
    p.pseudonym = "AUDITED";
    auto id = db::PatientRepository(clinic.database()).create(clinic.therapist, p);
    QVERIFY(id);
    const DashboardContext context = clinic.context(clinic.admin);
    AdminPage page(context, TestClinic::cost());
    AuditFilterModel* audit = page.audit();
    const int all = audit->rowCount();
    QVERIFY(all >= 5);  // accounts, patients, sign-ins
    int by_thera = 0, about_patient = 0;
    for (int r = 0; r < all; ++r) {
      const QString actor = audit->index(r, AuditLogModel::kActor).data().toString();
      by_thera += actor.contains(QStringLiteral("thera")) ? 1 : 0;
      about_patient +=
          audit->index(r, AuditLogModel::kPatient).data().toString() == QString::number(id.value());
    }
    QVERIFY(by_thera > 0 && about_patient > 0);
    page.filter_audit(QStringLiteral("THERA"), std::nullopt, std::nullopt, std::nullopt);
    QCOMPARE(audit->rowCount(), by_thera);
    page.filter_audit(QString(), id.value(), std::nullopt, std::nullopt);
    QCOMPARE(audit->rowCount(), about_patient);
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    page.filter_audit(QString(), std::nullopt, now + 60'000, std::nullopt);
    QCOMPARE(audit->rowCount(), 0);
    page.filter_audit(QString(), std::nullopt, now - 3'600'000, now + 60'000);
    QCOMPARE(audit->rowCount(), all);
  }

  void backup_and_check_run_in_a_worker_and_the_copy_is_intact() {
    TestClinic clinic;
    const DashboardContext context = clinic.context(clinic.admin);
    AdminPage page(context, TestClinic::cost());
    QTemporaryDir dir;
    const QString copy = dir.path() + QStringLiteral("/copy.sqlite");
    QVERIFY(page.backup_to(copy));
    auto checked = db::check_database(copy.toStdString());
    QVERIFY(checked);
    QVERIFY(checked.value().integrity_ok);
    auto database = db::Database::open(db::DatabaseLocation::sqlite(copy.toStdString()));
    QVERIFY(database);
    QCOMPARE(db::PatientRepository(database.value()).list(clinic.therapist).value().size(),
             std::size_t{1});
    QString report;
    QVERIFY(page.check_now(&report));
    QVERIFY2(report.contains(QStringLiteral("intact")), qPrintable(report));
    // A destination that cannot be written is an error, not a half-written file.
    QVERIFY(!page.backup_to(dir.path() + QStringLiteral("/missing/folder/copy.sqlite")));
  }

  void the_location_form_checks_each_server_field_and_saves_nothing_refused() {
    DatabaseLocationForm form;
    form.set_backend(QStringLiteral("postgresql"));
    QVERIFY(!form.can_switch());
    struct Case {
      const char* field;
      QString host, port, database, user;
    };
    const QString h = QStringLiteral("db.clinic.local"), p = QStringLiteral("5432"),
                  d = QStringLiteral("egoreach"), u = QStringLiteral("ward3");
    const std::vector<Case> cases = {
        {"host", QString(), p, d, u},
        {"host", QStringLiteral("db clinic"), p, d, u},
        {"port", h, QStringLiteral("0"), d, u},
        {"port", h, QStringLiteral("65536"), d, u},
        {"port", h, QStringLiteral("54x"), d, u},
        {"port", h, QString(), d, u},
        {"database", h, p, QString(), u},
        {"database", h, p, QStringLiteral("ego reach"), u},
        {"database", h, p, QStringLiteral("a;b"), u},
        {"user", h, p, d, QString()},
        {"user", h, p, d, QStringLiteral("ward=3")},
        {"user", h, p, d, QStringLiteral("o'neil")},
    };
    for (const Case& c : cases) {
      form.set_server(c.host, c.port, c.database, c.user);
      QVERIFY2(!form.test_connection(), c.field);
      QVERIFY2(!form.errors().message(QString::fromLatin1(c.field)).isEmpty(), c.field);
      for (const char* other : {"host", "port", "database", "user"}) {
        if (std::string(other) != c.field)
          QVERIFY2(form.errors().message(QString::fromLatin1(other)).isEmpty(), other);
      }
      QVERIFY(!form.can_switch());
      QVERIFY(!form.switch_location());
    }
    // The bounds of the port are accepted as ports (the server is then not reachable).
    for (const QString& port : {QStringLiteral("1"), QStringLiteral("65535")}) {
      form.set_server(QStringLiteral("127.0.0.1"), port, d, u);
      form.test_connection();
      QVERIFY(form.errors().message(QStringLiteral("port")).isEmpty());
    }
    // Keeping a password needs one.
    form.set_server(h, p, d, u);
    form.set_password(QString(), true);
    QVERIFY(!form.test_connection());
    QVERIFY(!form.errors().message(QStringLiteral("password")).isEmpty());
    QCOMPARE(DashboardSettings::load().database_backend, QStringLiteral("sqlite"));
  }

  void an_unreachable_server_is_refused_and_the_file_can_be_switched_back_to() {
    DatabaseLocationForm form;
    form.set_backend(QStringLiteral("postgresql"));
    // Port 1 on this machine: nothing listens there.
    form.set_server(QStringLiteral("127.0.0.1"), QStringLiteral("1"), QStringLiteral("clinic"),
                    QStringLiteral("ward3"));
    form.set_password(QStringLiteral("Unused-Secret-9"), false);
    QVERIFY(!form.test_connection());
    QVERIFY2(form.status_text().startsWith(QStringLiteral("The connection failed")),
             qPrintable(form.status_text()));
    QVERIFY(!form.status_text().contains(QStringLiteral("Unused-Secret-9")));
    QVERIFY(!form.can_switch());
    QVERIFY(!form.switch_location());
    QCOMPARE(DashboardSettings::load().database_backend, QStringLiteral("sqlite"));

    QTemporaryDir dir;
    const QString file = dir.path() + QStringLiteral("/ward3.sqlite");
    form.set_backend(QStringLiteral("sqlite"));
    form.set_sqlite_path(file);
    QVERIFY(form.can_switch());
    QVERIFY(form.switch_location());
    const DashboardSettings saved = DashboardSettings::load();
    QCOMPARE(saved.database_backend, QStringLiteral("sqlite"));
    QCOMPARE(saved.database_location().backend, db::Backend::kSqlite);
    QCOMPARE(QString::fromStdString(saved.database_location().sqlite_path), file);
    QVERIFY(!testing::settings_file_text().contains(QStringLiteral("Unused-Secret-9")));
  }

  void the_older_connection_line_is_read_into_the_fields_without_its_password() {
    {
      QSettings store(QStringLiteral("EgoReach"), QStringLiteral("dashboard"));
      store.setValue(QStringLiteral("database/backend"), QStringLiteral("postgresql"));
      store.setValue(QStringLiteral("database/pg_conninfo"),
                     QStringLiteral("host=db.clinic.local;port=6543;user=ward3;dbname=egoreach;"
                                    "password=Old-Secret-7"));
    }
    QVERIFY(testing::settings_file_text().contains(QStringLiteral("Old-Secret-7")));
    const DashboardSettings s = DashboardSettings::load();
    QCOMPARE(s.pg_host, QStringLiteral("db.clinic.local"));
    QCOMPARE(s.pg_port, 6543);
    QCOMPARE(s.pg_user, QStringLiteral("ward3"));
    QCOMPARE(s.pg_database, QStringLiteral("egoreach"));
    QCOMPARE(s.notice, SettingsNotice::kPasswordRemoved);
    // The workstation keeps its server; the password is gone from the file at once.
    const db::DatabaseLocation where = s.database_location();
    QCOMPARE(where.backend, db::Backend::kPostgres);
    QCOMPARE(where.pg_conninfo,
             std::string("host=db.clinic.local;port=6543;user=ward3;dbname=egoreach"));
    QVERIFY(!testing::settings_file_text().contains(QStringLiteral("Old-Secret-7")));
    QVERIFY(!testing::settings_file_text().contains(QStringLiteral("pg_conninfo")));
    // Read again: the same fields, the administrator still told.
    const DashboardSettings again = DashboardSettings::load();
    QCOMPARE(again.database_location().pg_conninfo, where.pg_conninfo);
    QCOMPARE(again.notice, SettingsNotice::kPasswordRemoved);
    DatabaseLocationForm form;
    QVERIFY2(form.status_text().contains(QStringLiteral("held a password")),
             qPrintable(form.status_text()));

    // A line without a password: read, nothing to tell.
    {
      QSettings store(QStringLiteral("EgoReach"), QStringLiteral("dashboard"));
      store.clear();
      store.setValue(QStringLiteral("database/backend"), QStringLiteral("postgresql"));
      store.setValue(QStringLiteral("database/pg_conninfo"),
                     QStringLiteral("host=h2;user=u2;dbname=d2"));
    }
    const DashboardSettings plain = DashboardSettings::load();
    QCOMPARE(plain.notice, SettingsNotice::kNone);
    QCOMPARE(plain.database_location().pg_conninfo,
             std::string("host=h2;port=5432;user=u2;dbname=d2"));
    // A line that cannot be read: removed (it may hold a password), the administrator told.
    {
      QSettings store(QStringLiteral("EgoReach"), QStringLiteral("dashboard"));
      store.clear();
      store.setValue(QStringLiteral("database/pg_conninfo"),
                     QStringLiteral("host=h;port=x;password=Bad-Secret-5"));
    }
    QCOMPARE(DashboardSettings::load().notice, SettingsNotice::kLineUnreadable);
    QVERIFY(!testing::settings_file_text().contains(QStringLiteral("Bad-Secret-5")));
  }

  void restore_replaces_a_closed_database_and_refuses_an_open_one() {
    QTemporaryDir dir;
    const QString live = dir.path() + QStringLiteral("/live.sqlite");
    const QString backup = dir.path() + QStringLiteral("/backup.sqlite");
    const db::Principal op = db::Principal::local_operator();
    auto pseudonyms = [&] {
      auto d = db::Database::open(db::DatabaseLocation::sqlite(live.toStdString()));
      QStringList out;
      const auto list = db::PatientRepository(d.value()).list(op);
      for (const db::PatientSummary& p : list.value())
        out << QString::fromStdString(p.pseudonym);
      return out;
    };
    {
      auto d = db::Database::open(db::DatabaseLocation::sqlite(live.toStdString()));
      QVERIFY(d);
      db::PatientData p;
      p.pseudonym = "BEFORE";
      QVERIFY(db::PatientRepository(d.value()).create(op, p));
      QVERIFY(db::backup_database(live.toStdString(), backup.toStdString()));
      p.pseudonym = "AFTER";
      QVERIFY(db::PatientRepository(d.value()).create(op, p));
      // Open: refused, nothing changes.
      auto refused = restore_backup(nullptr, backup, live);
      QVERIFY(!refused);
      QVERIFY2(QString::fromStdString(refused.error()).contains(QStringLiteral("in use")),
               refused.error().c_str());
    }
    QCOMPARE(pseudonyms(), (QStringList{"AFTER", "BEFORE"}));
    auto kept = restore_backup(nullptr, backup, live);
    QVERIFY2(kept, kept ? "" : kept.error().c_str());
    QCOMPARE(pseudonyms(), QStringList{"BEFORE"});
    // The replaced content is kept beside it.
    QVERIFY(!kept.value().isEmpty());
    auto safety = db::Database::open(db::DatabaseLocation::sqlite(kept.value().toStdString()));
    QVERIFY(safety);
    QCOMPARE(db::PatientRepository(safety.value()).list(op).value().size(), std::size_t{2});
  }

 private:
  QTemporaryDir settings_dir_;
};

QTEST_MAIN(TestUiAdmin)
#include "test_ui_admin.moc"
