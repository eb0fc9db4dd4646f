// Every control of every page and dialog has an accessible name (what a screen reader
// announces through AT-SPI) and is reached with the Tab key alone.

#include <QAbstractSpinBox>
#include <QAccessible>
#include <QApplication>
#include <QComboBox>
#include <QTabWidget>
#include <QtTest>

#include "admin/admin_page.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/sessions.h"
#include "login/first_run_dialog.h"
#include "login/login_dialog.h"
#include "main_window.h"
#include "patients/patient_form.h"
#include "ui_test_support.h"

using namespace egoreach;
using namespace egoreach::ui;
using egoreach::ui::testing::TestClinic;

namespace {

// The controls a person can move to: visible, enabled, taking focus from the keyboard,
// and not a part of another control (a spin box's or combo box's own line edit).
QList<QWidget*> controls(QWidget* root) {
  QList<QWidget*> out;
  for (QWidget* w : root->findChildren<QWidget*>()) {
    if (!w->isVisible() || !w->isEnabled() || !(w->focusPolicy() & Qt::TabFocus))
      continue;
    if (w->focusProxy() || qobject_cast<QAbstractSpinBox*>(w->parentWidget()) ||
        qobject_cast<QComboBox*>(w->parentWidget()))
      continue;
    out << w;
  }
  return out;
}

QString describe(QWidget* w) {
  return QStringLiteral("%1 '%2'").arg(QString::fromLatin1(w->metaObject()->className()),
                                       w->objectName());
}

// A page without controls (the questionnaires slot) passes: it has nothing to name.
void check_named_and_reachable(QWidget* window, const QString& where) {
  window->activateWindow();
  QApplication::setActiveWindow(window);
  const QList<QWidget*> all = controls(window);
  if (all.isEmpty())
    return;
  for (QWidget* w : all) {
    QAccessibleInterface* a = QAccessible::queryAccessibleInterface(w);
    QVERIFY2(a, qPrintable(where + ": " + describe(w)));
    QVERIFY2(!a->text(QAccessible::Name).trimmed().isEmpty(),
             qPrintable(where + ": no accessible name on " + describe(w)));
  }
  // Tab through the window: every control must get the focus.
  QSet<QWidget*> reached;
  all.front()->setFocus(Qt::TabFocusReason);
  for (int i = 0; i < 4 * all.size() + 10; ++i) {
    QWidget* focused = QApplication::focusWidget();
    if (focused) {
      reached.insert(focused);
      if (focused->focusProxy())
        reached.insert(focused->focusProxy());
      for (QWidget* p = focused->parentWidget(); p; p = p->parentWidget())
        reached.insert(p);  // a spin box's line edit stands for the spin box
    }
    QTest::keyClick(focused ? focused : window, Qt::Key_Tab);
  }
  for (QWidget* w : all)
    QVERIFY2(reached.contains(w), qPrintable(where + ": Tab never reaches " + describe(w)));
}

}  // namespace

class TestUiAccessibility : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void every_page_of_the_window() {
    TestClinic clinic;
    db::ProgramData program;
    program.patient_id = clinic.patient_id;
    program.name = "p";
    program.games = {"reaching"};
    QVERIFY(db::ProgramRepository(clinic.database()).create(clinic.therapist, program));
    {
      auto s = db::SessionRepository(clinic.database())
                   .start(clinic.therapist, clinic.patient_id, std::nullopt, "reaching");
      QVERIFY(s);
    }
    MainWindow window(clinic.context(clinic.admin), TestClinic::cost());
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    for (const char* page : {"patients", "patient", "calibration", "program", "progress", "session",
                             "questionnaires"}) {
      QVERIFY2(window.show_page(QString::fromLatin1(page)), page);
      check_named_and_reachable(&window, QString::fromLatin1(page));
    }
    QVERIFY(window.show_page(QStringLiteral("admin")));
    auto* tabs = window.admin_page()->findChild<QTabWidget*>();
    for (int i = 0; i < tabs->count(); ++i) {
      tabs->setCurrentIndex(i);
      check_named_and_reachable(&window, QStringLiteral("admin tab %1").arg(i));
    }
    window.lock();
    check_named_and_reachable(&window, QStringLiteral("lock"));
  }

  void every_dialog() {
    TestClinic clinic;
    const DashboardContext context = clinic.context(clinic.therapist);
    LoginDialog login(clinic.database(), TestClinic::cost());
    login.show();
    QVERIFY(QTest::qWaitForWindowExposed(&login));
    check_named_and_reachable(&login, QStringLiteral("login"));
    PatientForm form(context, clinic.patient_id);
    form.show();
    QVERIFY(QTest::qWaitForWindowExposed(&form));
    check_named_and_reachable(&form, QStringLiteral("patient form"));
    QTemporaryDir dir;
    FirstRunDialog first(
        db::DatabaseLocation::sqlite((dir.path() + QStringLiteral("/x.sqlite")).toStdString()),
        TestClinic::cost());
    first.show();
    QVERIFY(QTest::qWaitForWindowExposed(&first));
    check_named_and_reachable(&first, QStringLiteral("first run"));
  }

  void the_kiosk() {
    TestClinic clinic;
    db::ProgramData program;
    program.patient_id = clinic.patient_id;
    program.name = "p";
    program.games = {"reaching", "self-touch"};
    QVERIFY(db::ProgramRepository(clinic.database()).create(clinic.therapist, program));
    MainWindow window(clinic.context(clinic.kiosk), TestClinic::cost());
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    check_named_and_reachable(&window, QStringLiteral("kiosk"));
  }
};

QTEST_MAIN(TestUiAccessibility)
#include "test_ui_accessibility.moc"
