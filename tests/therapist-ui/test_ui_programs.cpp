// The prescription: its checks (errors per field, warnings) and the program page.

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QtTest>

#include <cmath>
#include <numbers>

#include "egoreach/core/distortion/distortion.h"
#include "egoreach/db/calibrations.h"
#include "egoreach/db/programs.h"
#include "programs/program_checks.h"
#include "programs/program_page.h"
#include "ui_test_support.h"

using namespace egoreach;
using namespace egoreach::ui;
using egoreach::ui::testing::TestClinic;

namespace {

// A cosine program of this strength and action range (fixed policy at 0 dB).
db::ProgramData cosine_program(double strength_m, double action_range_m) {
  db::ProgramData p;
  p.patient_id = 1;
  p.name = "Cosine";
  p.games = {"reaching"};
  p.gain_policy = "fixed";
  p.min_gain_db = -3.0;
  p.max_gain_db = 3.0;
  p.distortion = "cosine";
  p.strength = strength_m;
  p.action_range_m = action_range_m;
  return p;
}

bool warns_backwards(const ProgramCheck& check) {
  return check.warnings.join(QLatin1Char(' ')).contains(QStringLiteral("move backwards"));
}

// Brute force: does the displayed distance f(d) ever decrease while the real distance d
// grows over the action range (the displayed hand moving backwards)? f from the formula of
// core/distortion/distortion.h, in double, on 20,000 steps.
bool moves_backwards(double s, double a_r) {
  const auto f = [&](double d) {
    return s / 2.0 * (1.0 - std::cos(2.0 * std::numbers::pi * d / a_r)) + d;
  };
  constexpr int kSteps = 20000;
  double previous = f(0.0);
  for (int i = 1; i <= kSteps; ++i) {
    const double next = f(a_r * i / kSteps);
    if (next < previous)
      return true;
    previous = next;
  }
  return false;
}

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

  void distortion_fields_are_checked_and_contradictions_named() {
    const PatientThreshold none;
    QVERIFY(check_program(cosine_program(0.05, 0.3), none).ok());
    QVERIFY(check_program(cosine_program(0.05, 0.3), none).warnings.isEmpty());
    struct Case {
      const char* field;
      void (*change)(db::ProgramData&);
    };
    const std::vector<Case> cases = {
        {"distortion", [](db::ProgramData& p) { p.distortion = "quadratic"; }},
        {"strength", [](db::ProgramData& p) { p.strength = 1.01; }},
        {"strength", [](db::ProgramData& p) { p.strength = -1.5; }},
        {"strength", [](db::ProgramData& p) { p.strength = std::nan(""); }},
        {"strength",
         [](db::ProgramData& p) {
           p.distortion = "exponential";
           p.strength = 10.5;
         }},
        {"action_range_m", [](db::ProgramData& p) { p.action_range_m = 0.0; }},
        {"action_range_m", [](db::ProgramData& p) { p.action_range_m = 2.01; }},
        {"gain_policy", [](db::ProgramData& p) { p.gain_policy = "progressive"; }},
        {"gain_db", [](db::ProgramData& p) { p.gain_db = 1.0; }},
    };
    for (const Case& c : cases) {
      db::ProgramData p = cosine_program(0.05, 0.3);
      c.change(p);
      const ProgramCheck check = check_program(p, none);
      QVERIFY2(check.errors.count(QString::fromLatin1(c.field)) == 1, c.field);
      // The data layer refuses it too, naming the field.
      const Status stored = db::validate_program(p);
      QVERIFY2(!stored.ok(), c.field);
    }
    // An exponential strength of 4 is fine (the cosine's bound is 1 m).
    db::ProgramData e = cosine_program(4.0, 0.3);
    e.distortion = "exponential";
    QVERIFY(check_program(e, none).ok());
    // Limits that forbid what the function does.
    db::ProgramData amplify = cosine_program(0.05, 0.3);
    amplify.max_gain_db = 0.0;
    QVERIFY(check_program(amplify, none)
                .warnings.join(' ')
                .contains(QStringLiteral("allow no amplification")));
    db::ProgramData hinder = cosine_program(-0.05, 0.3);
    hinder.min_gain_db = 0.0;
    QVERIFY(check_program(hinder, none)
                .warnings.join(' ')
                .contains(QStringLiteral("allow no hindrance")));
    QVERIFY(check_program(cosine_program(0.0, 0.3), none).warnings.size() == 1);
  }

  void the_backward_warning_matches_a_brute_force_scan() {
    // Over the product's whole range of action ranges (0.01..2 m) and cosine strengths
    // (-1..1 m), away from the exact bound a_r / pi by 1 % (where the slope's minimum is
    // within 0.01 of zero and a finite scan cannot tell).
    const PatientThreshold none;
    int backwards = 0, forwards = 0;
    for (int ri = 0; ri <= 40; ++ri) {
      const double a_r = 0.01 + (2.0 - 0.01) * ri / 40.0;
      const double bound = a_r / std::numbers::pi;
      for (int si = -100; si <= 100; ++si) {
        const double s = si / 100.0;
        if (std::abs(std::abs(s) - bound) < 0.01 * bound)
          continue;
        const ProgramCheck check = check_program(cosine_program(s, a_r), none);
        QVERIFY(check.ok());
        const bool scanned = moves_backwards(s, a_r);
        QVERIFY2(warns_backwards(check) == scanned,
                 qPrintable(QStringLiteral("s %1 m, a_r %2 m").arg(s).arg(a_r)));
        (scanned ? backwards : forwards) += 1;
      }
      // Just either side of the bound, 1 % off.
      for (const double side : {-1.0, 1.0}) {
        QVERIFY(!warns_backwards(check_program(cosine_program(side * 0.99 * bound, a_r), none)));
        QVERIFY(moves_backwards(side * 1.01 * bound, a_r));
        if (1.01 * bound <= kMaxAbsCosineStrengthM)
          QVERIFY(warns_backwards(check_program(cosine_program(side * 1.01 * bound, a_r), none)));
      }
    }
    // Both outcomes occur many times: the scan is no constant.
    QVERIFY(backwards > 1000);
    QVERIFY(forwards > 1000);
  }

  void the_page_prescribes_a_cosine_and_warns_before_it_moves_backwards() {
    TestClinic clinic;
    const DashboardContext context = clinic.context(clinic.therapist);
    ProgramPage page(context, {QStringLiteral("reaching")});
    page.show_patient(clinic.patient_id);
    page.games_model()->item(0)->setCheckState(Qt::Checked);
    page.gain_field()->setValue(0.0);
    page.distortion_field()->setCurrentIndex(
        page.distortion_field()->findData(QStringLiteral("cosine")));
    QVERIFY(page.strength_field()->isEnabled());
    page.action_range_field()->setValue(0.3);
    page.strength_field()->setValue(1.5);  // beyond 1 m
    QVERIFY(!page.save());
    QVERIFY(!page.errors().message(QStringLiteral("strength")).isEmpty());
    QCOMPARE(db::ProgramRepository(clinic.database())
                 .list_for_patient(clinic.therapist, clinic.patient_id)
                 .value()
                 .size(),
             std::size_t{0});
    page.strength_field()->setValue(0.12);  // 0.3 / pi = 0.0955 m
    QVERIFY(page.warnings().join(' ').contains(QStringLiteral("move backwards")));
    page.strength_field()->setValue(0.08);
    QVERIFY(!page.warnings().join(' ').contains(QStringLiteral("move backwards")));
    QVERIFY(page.save());
    auto active = db::ProgramRepository(clinic.database())
                      .active_for_patient(clinic.therapist, clinic.patient_id);
    QVERIFY(active && active.value());
    QCOMPARE(active.value()->data.distortion, std::string("cosine"));
    QCOMPARE(active.value()->data.strength, 0.08);
    QCOMPARE(active.value()->data.action_range_m, 0.3);
    // Reopened, the page shows the stored shape.
    ProgramPage again(context, {QStringLiteral("reaching")});
    again.show_patient(clinic.patient_id);
    QCOMPARE(again.distortion_field()->currentData().toString(), QStringLiteral("cosine"));
    QCOMPARE(again.strength_field()->value(), 0.08);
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
