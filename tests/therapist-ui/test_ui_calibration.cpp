// Calibration: the answers split by sign and fitted, and the page running the calibration
// game in its own process, followed live, then showing each sign's JND and curve.

#include <QChart>
#include <QChartView>
#include <QSignalSpy>
#include <QXYSeries>
#include <QtTest>

#include "calibration/calibration_page.h"
#include "egoreach/db/calibrations.h"
#include "ui_test_support.h"

using namespace egoreach;
using namespace egoreach::ui;
using egoreach::ui::testing::TestClinic;

class TestUiCalibration : public QObject {
  Q_OBJECT

 private slots:
  void answers_are_split_by_sign_and_locate_each_threshold() {
    // A deterministic observer: notices amplification above 3 dB, hindrance above 1.5 dB.
    db::StaircaseRunData run;
    for (double level = -4.0; level <= 6.0 + 1e-9; level += 0.25) {
      const bool noticed = level > 0 ? level > 3.0 : -level > 1.5;
      run.steps.push_back({level, noticed});
    }
    const auto [amplify, hinder] = fit_by_sign(run);
    QCOMPARE(amplify.answers.size(), std::size_t{25});  // 0 .. 6 dB
    QCOMPARE(hinder.answers.size(), std::size_t{17});   // -4 .. 0 dB
    for (const calibration::LevelAnswer& a : amplify.answers) {
      QVERIFY(a.level_db >= 0.0);
      QCOMPARE(a.answer == calibration::Answer::no, a.level_db > 3.0);
    }
    QVERIFY(amplify.fit && hinder.fit);
    QCOMPARE(amplify.fit->censoring, calibration::Censoring::none);
    // The step lies between the last unnoticed and the first noticed level.
    QVERIFY2(amplify.fit->function.threshold_db > 3.0 - 1e-6 &&
                 amplify.fit->function.threshold_db < 3.25 + 1e-6,
             qPrintable(QString::number(amplify.fit->function.threshold_db)));
    QVERIFY2(hinder.fit->function.threshold_db > 1.5 - 1e-6 &&
                 hinder.fit->function.threshold_db < 1.75 + 1e-6,
             qPrintable(QString::number(hinder.fit->function.threshold_db)));

    // Every answer the same: a bound, never a located JND.
    db::StaircaseRunData never;
    for (double level = 0.5; level <= 3.0; level += 0.5)
      never.steps.push_back({level, false});
    const auto [open, none] = fit_by_sign(never);
    QVERIFY(open.fit);
    QCOMPARE(open.fit->censoring, calibration::Censoring::above);
    QVERIFY(none.answers.empty());
    QVERIFY(!none.fit);
  }

  void the_page_runs_the_game_process_and_shows_the_result() {
    TestClinic clinic;
    const DashboardContext context = clinic.context(clinic.therapist);
    CalibrationPage page(context);
    page.show_patient(clinic.patient_id);
    QCOMPARE(page.result_text(), CalibrationPage::tr("No calibration yet."));
    QSignalSpy finished(&page, &CalibrationPage::finished);
    QVERIFY(page.start(40));
    QVERIFY(page.running());
    QVERIFY(!page.start(40));  // one calibration at a time
    QVERIFY(finished.wait(60'000));
    QCOMPARE(finished.front().front().toBool(), true);
    QVERIFY2(page.log_text().contains(QStringLiteral("stored calibration")),
             qPrintable(page.log_text()));
    auto stored =
        db::CalibrationRepository(clinic.database()).latest(clinic.therapist, clinic.patient_id);
    QVERIFY(stored && stored.value() && stored.value()->data.jnd_db);
    QVERIFY2(page.result_text().contains(CalibrationPage::tr("Amplification")),
             qPrintable(page.result_text()));
    // Answers and a fitted curve per sign; the curve is a probability, rising with the level.
    const auto series = page.chart()->chart()->series();
    QVERIFY(series.size() >= 2);
    const auto curve = static_cast<QXYSeries*>(series.at(1))->points();
    QVERIFY(curve.size() > 10);
    for (qsizetype i = 1; i < curve.size(); ++i) {
      QVERIFY(curve[i].y() >= curve[i - 1].y() - 1e-12);
      QVERIFY(curve[i].y() >= 0.0 && curve[i].y() <= 1.0);
    }
  }
};

QTEST_MAIN(TestUiCalibration)
#include "test_ui_calibration.moc"
