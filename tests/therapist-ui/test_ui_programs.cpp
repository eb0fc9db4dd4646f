// The prescription: its checks (errors per field, warnings) and the program page.

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QtTest>

#include "egoreach/db/calibrations.h"
#include "egoreach/db/programs.h"
#include "programs/program_checks.h"
#include "programs/program_page.h"
#include "ui_test_support.h"

using namespace egoreach;
using namespace egoreach::ui;
using egoreach::ui::testing::TestClinic;

namespace {

db::ProgramData valid_program() {
  db::ProgramData p;
  p.patient_id = 1;
  p.name = "Reach";
  p.games = {"reaching"};
  p.sessions_per_week = 3;
  p.trials_per_session = 40;
  p.gain_policy = "fixed";
  p.gain_db = 1.0;
  p.min_gain_db = -3.0;
  p.max_gain_db = 3.0;
  return p;
}

}  // namespace

class TestUiPrograms : public QObject {
  Q_OBJECT

 private slots:
  void each_invalid_field_is_named() {
    const PatientThreshold none;
    QVERIFY(check_program(valid_program(), none).ok());
    QVERIFY(check_program(valid_program(), none).warnings.isEmpty());
    struct Case {
      const char* field;
      void (*change)(db::ProgramData&);
    };
    const Case cases[] = {
        {"name", [](db::ProgramData& p) { p.name = "   "; }},
        {"games", [](db::ProgramData& p) { p.games.clear(); }},
        {"sessions_per_week", [](db::ProgramData& p) { p.sessions_per_week = 0; }},
        {"sessions_per_week", [](db::ProgramData& p) { p.sessions_per_week = 22; }},
        {"trials_per_session", [](db::ProgramData& p) { p.trials_per_session = 0; }},
        {"trials_per_session", [](db::ProgramData& p) { p.trials_per_session = 1001; }},
        {"gain_policy", [](db::ProgramData& p) { p.gain_policy = "random"; }},
        {"gain_policy", [](db::ProgramData& p) { p.gain_policy = "below_jnd"; }},  // no JND
        {"gain_db", [](db::ProgramData& p) { p.gain_db = 3.5; }},   // above the limit
        {"gain_db", [](db::ProgramData& p) { p.gain_db = -3.5; }},  // below the limit
        {"gain_db", [](db::ProgramData& p) { p.gain_db = 21.0; }},  // outside the range
        {"gain_db", [](db::ProgramData& p) { p.gain_db = NAN; }},
        {"min_gain_db", [](db::ProgramData& p) { p.min_gain_db = 0.5; }},
        {"min_gain_db", [](db::ProgramData& p) { p.min_gain_db = -25.0; }},
        {"max_gain_db", [](db::ProgramData& p) { p.max_gain_db = -0.5; }},
        {"max_gain_db", [](db::ProgramData& p) { p.max_gain_db = INFINITY; }},
    };
    for (const Case& c : cases) {
      db::ProgramData p = valid_program();
      c.change(p);
      const ProgramCheck check = check_program(p, none);
      QVERIFY2(check.errors.count(QString::fromLatin1(c.field)) == 1, c.field);
      QVERIFY2(check.errors.size() == 1, c.field);
    }
  }

  void warnings_name_a_noticeable_gain_and_limits_that_cut_the_policy() {
    PatientThreshold jnd{2.0, calibration::Censoring::none};
    db::ProgramData p = valid_program();
    p.gain_db = 2.5;  // above the JND
    ProgramCheck check = check_program(p, jnd);
    QVERIFY(check.ok());
    QCOMPARE(check.warnings.size(), 2);  // the gain, and the highest gain 3 dB
    QVERIFY(check.warnings[0].contains(QStringLiteral("+2.5 dB")));
    // A bound below which nothing was noticed: a gain under it is not known to be seen.
    check = check_program(p, {2.0, calibration::Censoring::above});
    QVERIFY(check.warnings.isEmpty());

    p = valid_program();
    p.gain_policy = "below_jnd";
    p.gain_db = 0.0;
    p.max_gain_db = 1.0;
    // 80 % of 4 dB = 3.2 dB > 1 dB: the limits cut it.
    check = check_program(p, {4.0, calibration::Censoring::none});
    QVERIFY(check.ok());
    QCOMPARE(check.warnings.size(), 1);
    QVERIFY2(check.warnings[0].contains(QStringLiteral("+3.2 dB")), qPrintable(check.warnings[0]));
    p.max_gain_db = 3.5;
    QVERIFY(check_program(p, {4.0, calibration::Censoring::none}).warnings.isEmpty());

    p = valid_program();
    p.gain_policy = "progressive";
    p.gain_db = p.min_gain_db = p.max_gain_db = 0.0;
    QCOMPARE(check_program(p, {}).warnings.size(), 1);
  }

  void the_page_refuses_invalid_input_stores_nothing_then_saves() {
    TestClinic clinic;
    const DashboardContext context = clinic.context(clinic.therapist);
    ProgramPage page(context, {QStringLiteral("calibration"), QStringLiteral("reaching")});
    page.show_patient(clinic.patient_id);
    db::ProgramRepository programs(clinic.database());
    auto stored = [&] {
      return programs.list_for_patient(clinic.therapist, clinic.patient_id).value().size();
    };
    // No game chosen yet.
    QVERIFY(!page.save());
    QVERIFY(!page.errors().message(QStringLiteral("games")).isEmpty());
    page.games_model()->item(1)->setCheckState(Qt::Checked);
    page.name_field()->clear();
    QVERIFY(!page.save());
    QVERIFY(!page.errors().message(QStringLiteral("name")).isEmpty());
    QVERIFY(page.errors().message(QStringLiteral("games")).isEmpty());
    page.name_field()->setText(QStringLiteral("Program A"));
    page.trials_field()->setValue(0);
    QVERIFY(!page.save());
    QVERIFY(!page.errors().message(QStringLiteral("trials_per_session")).isEmpty());
    page.trials_field()->setValue(25);
    page.max_gain_field()->setValue(30.0);
    QVERIFY(!page.save());
    QVERIFY(!page.errors().message(QStringLiteral("max_gain_db")).isEmpty());
    page.max_gain_field()->setValue(4.0);
    page.gain_field()->setValue(5.0);
    QVERIFY(!page.save());
    QVERIFY(!page.errors().message(QStringLiteral("gain_db")).isEmpty());
    page.policy_field()->setCurrentIndex(
        page.policy_field()->findData(QStringLiteral("below_jnd")));
    page.gain_field()->setValue(0.0);
    QVERIFY(!page.save());  // no calibration yet
    QVERIFY(!page.errors().message(QStringLiteral("gain_policy")).isEmpty());
    QCOMPARE(stored(), std::size_t{0});

    db::CalibrationData cal{clinic.patient_id,           0.4, 0.6, 0.6, 1.6, 3.0, "",
                            calibration::Censoring::none};
    QVERIFY(db::CalibrationRepository(clinic.database()).create(clinic.therapist, cal));
    page.show_patient(clinic.patient_id);  // reads the new JND; keeps no unsaved edits
    page.games_model()->item(1)->setCheckState(Qt::Checked);
    page.policy_field()->setCurrentIndex(
        page.policy_field()->findData(QStringLiteral("below_jnd")));
    page.max_gain_field()->setValue(4.0);
    QVERIFY(page.warnings().join(' ').contains(QStringLiteral("above the patient's JND")));
    QVERIFY(page.save());
    auto active = programs.active_for_patient(clinic.therapist, clinic.patient_id);
    QVERIFY(active && active.value());
    QCOMPARE(active.value()->data.games, std::vector<std::string>{"reaching"});
    QCOMPARE(active.value()->data.gain_policy, std::string("below_jnd"));
    QCOMPARE(active.value()->data.max_gain_db, 4.0);
    QCOMPARE(stored(), std::size_t{1});
  }
};

QTEST_MAIN(TestUiPrograms)
#include "test_ui_programs.moc"
