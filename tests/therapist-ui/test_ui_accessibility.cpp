// Every control of every page and dialog has an accessible name (what a screen reader
// announces through AT-SPI) and is reached with the Tab key alone.

#include <QAbstractSpinBox>
#include <QAccessible>
#include <QApplication>
#include <QComboBox>
#include <QRadioButton>
#include <QTabWidget>
#include <QtTest>

#include "admin/admin_page.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/sessions.h"
#include "kiosk/kiosk_page.h"
#include "login/first_run_dialog.h"
#include "login/login_dialog.h"
#include "main_window.h"
#include "patients/patient_form.h"
#include "questionnaires/questionnaires_page.h"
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
  // A row of radio buttons is one Tab stop, its values reached with the arrow keys (the
  // platform's convention): from a reached button, the arrows must reach every sibling.
  for (QWidget* w : all) {
    if (reached.contains(w) || !qobject_cast<QRadioButton*>(w))
      continue;
    for (QRadioButton* sibling : w->parentWidget()->findChildren<QRadioButton*>()) {
      if (!reached.contains(sibling))
        continue;
      sibling->setFocus(Qt::TabFocusReason);
      for (const Qt::Key key : {Qt::Key_Right, Qt::Key_Down, Qt::Key_Left, Qt::Key_Up}) {
        for (int i = 0; i < 12; ++i) {
          QTest::keyClick(QApplication::focusWidget(), key);
          reached.insert(QApplication::focusWidget());
        }
      }
      break;
    }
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
    // The forms an instrument's definition generates: radio buttons, spin boxes.
    for (const char* instrument : {"fugl_meyer_ue", "box_and_block", "characterisation"}) {
      QVERIFY(window.show_page(QStringLiteral("questionnaires")));
      QVERIFY2(window.questionnaires_page()->begin_entry(instrument), instrument);
      check_named_and_reachable(&window, QString::fromLatin1(instrument));
      window.questionnaires_page()->cancel();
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
    {
      MainWindow window(clinic.context(clinic.kiosk), TestClinic::cost());
      window.show();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      check_named_and_reachable(&window, QStringLiteral("kiosk"));
    }
    // After a completed session: the VEQ, one item per screen.
    auto program_id = db::ProgramRepository(clinic.database())
                          .active_for_patient(clinic.therapist, clinic.patient_id)
                          .value()
                          ->id;
    db::SessionRepository sessions(clinic.database());
    auto s = sessions.start(clinic.therapist, clinic.patient_id, program_id, "reaching");
    QVERIFY(s);
    QVERIFY(sessions.finish(clinic.therapist, s.value(), db::SessionStatus::kCompleted));
    MainWindow window(clinic.context(clinic.kiosk), TestClinic::cost());
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.kiosk_page()->questionnaire());
    check_named_and_reachable(&window, QStringLiteral("kiosk questionnaire"));
  }
};

QTEST_MAIN(TestUiAccessibility)
#include "test_ui_accessibility.moc"
