// First start, sign-in, lockout and the idle screen lock.

#include <QLabel>
#include <QLineEdit>
#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>

#include "egoreach/db/accounts.h"
#include "egoreach/db/patients.h"
#include "login/first_run_dialog.h"
#include "login/idle_lock.h"
#include "login/lock_page.h"
#include "login/login_dialog.h"
#include "main_window.h"
#include "ui_test_support.h"

using namespace egoreach;
using namespace egoreach::ui;
using egoreach::ui::testing::TestClinic;

class TestUiLogin : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void correct_password_signs_in_with_the_accounts_role() {
    TestClinic clinic;
    LoginDialog login(clinic.database(), TestClinic::cost());
    QVERIFY(login.sign_in("thera", testing::kTherapistPassword));
    QCOMPARE(login.principal()->role, db::Role::kTherapist);
    QCOMPARE(login.principal()->username, std::string("thera"));
  }

  void wrong_password_is_refused_then_the_account_locks() {
    TestClinic clinic;
    LoginDialog login(clinic.database(), TestClinic::cost());
    QVERIFY(!login.sign_in("thera", "not-the-password"));
    QVERIFY(!login.principal());
    QCOMPARE(login.error_text(), LoginDialog::tr("Wrong user name or password."));
    QVERIFY(!login.sign_in("nobody", "whatever-pass"));
    for (int i = 1; i < db::kMaxFailedLogins; ++i)
      QVERIFY(!login.sign_in("thera", "not-the-password"));
    // Locked: even the right password is refused, and the message says why.
    QVERIFY(!login.sign_in("thera", testing::kTherapistPassword));
    QVERIFY2(login.error_text().contains(QStringLiteral("locked")), qPrintable(login.error_text()));
    // The password field never keeps what was typed.
    QVERIFY(login.findChild<QLineEdit*>(QStringLiteral("password"))->text().isEmpty());
  }

  void first_run_refuses_each_bad_field_and_creates_nothing() {
    QTemporaryDir dir;
    const QString path = dir.path() + QStringLiteral("/new.sqlite");
    FirstRunDialog first(db::DatabaseLocation::sqlite(path.toStdString()), TestClinic::cost());
    QVERIFY(!first.create_clinic(QStringLiteral("  "), QStringLiteral("longenough1"),
                                 QStringLiteral("longenough1")));
    QVERIFY(!first.errors().message(QStringLiteral("username")).isEmpty());
    QVERIFY(!first.create_clinic(QStringLiteral("root"), QStringLiteral("short"),
                                 QStringLiteral("short")));
    QVERIFY(!first.errors().message(QStringLiteral("password")).isEmpty());
    QVERIFY(first.errors().message(QStringLiteral("username")).isEmpty());
    QVERIFY(!first.create_clinic(QStringLiteral("root"), QStringLiteral("longenough1"),
                                 QStringLiteral("longenough2")));
    QVERIFY(!first.errors().message(QStringLiteral("confirm")).isEmpty());
    QVERIFY(!std::filesystem::exists(path.toStdString()));

    QVERIFY(first.create_clinic(QStringLiteral("root"), QStringLiteral("longenough1"),
                                QStringLiteral("longenough1")));
    QVERIFY(first.errors().empty());
    auto database = db::Database::open(db::DatabaseLocation::sqlite(path.toStdString()));
    QVERIFY(database);
    auto who = db::AccountRepository(database.value(), TestClinic::cost())
                   .authenticate("root", "longenough1");
    QVERIFY(who);
    QCOMPARE(who.value().role, db::Role::kAdministrator);
  }

  void first_run_builds_the_demonstration_clinic_off_the_window_thread() {
    QTemporaryDir dir;
    const QString path = dir.path() + QStringLiteral("/demo.sqlite");
    FirstRunDialog first(db::DatabaseLocation::sqlite(path.toStdString()), TestClinic::cost());
    QVERIFY(first.open_demo());
    QVERIFY(first.demo_accounts().contains(QStringLiteral("therapist")));
    auto database = db::Database::open(db::DatabaseLocation::sqlite(path.toStdString()));
    QVERIFY(database);
    auto patients = db::PatientRepository(database.value()).list(db::Principal::local_operator());
    QVERIFY(patients);
    QVERIFY(!patients.value().empty());
    // A second demo never mixes with the first.
    FirstRunDialog again(db::DatabaseLocation::sqlite(path.toStdString()), TestClinic::cost());
    QVERIFY(!again.open_demo());
  }

  void idle_screen_lock_hides_every_patient_and_unlocks_with_the_password() {
    TestClinic clinic;
    MainWindow window(clinic.context(clinic.therapist), TestClinic::cost());
    window.show();
    QVERIFY(window.show_page(QStringLiteral("patient")));
    QVERIFY(testing::visible_texts(&window).join('\n').contains(QStringLiteral("PT-0001")));
    window.idle_lock()->set_timeout_ms(50);
    QTRY_VERIFY_WITH_TIMEOUT(window.locked(), 2000);
    const QString shown = testing::visible_texts(&window).join('\n');
    QVERIFY2(!shown.contains(QStringLiteral("PT-0001")), qPrintable(shown));
    // A page asked for while locked stays behind the lock.
    window.show_page(QStringLiteral("patients"));
    QCOMPARE(window.current_page(), QStringLiteral("locked"));
    QVERIFY(!testing::visible_texts(&window).join('\n').contains(QStringLiteral("PT-0001")));
    window.idle_lock()->set_timeout_ms(0);
    QVERIFY(!window.lock_page()->unlock(QStringLiteral("wrong-password")));
    QVERIFY(window.locked());
    QVERIFY(window.lock_page()->unlock(testing::kTherapistPassword));
    QVERIFY(!window.locked());
    QCOMPARE(window.current_page(), QStringLiteral("patients"));
    QVERIFY(testing::visible_texts(&window).join('\n').contains(QStringLiteral("PT-0001")));
  }
};

QTEST_MAIN(TestUiLogin)
#include "test_ui_login.moc"
