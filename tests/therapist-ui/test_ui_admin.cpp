// Administration: accounts (validation per field), the audit log's filters, backup and
// check in a worker thread; only administrators get the page.

#include <QStandardItemModel>
#include <QtTest>

#include "admin/admin_page.h"
#include "admin/audit_log_model.h"
#include "admin/restore_backup.h"
#include "egoreach/db/accounts.h"
#include "egoreach/db/maintenance.h"
#include "egoreach/db/patients.h"
#include "main_window.h"
#include "ui_test_support.h"

using namespace egoreach;
using namespace egoreach::ui;
using egoreach::ui::testing::TestClinic;

class TestUiAdmin : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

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
};

QTEST_MAIN(TestUiAdmin)
#include "test_ui_admin.moc"
