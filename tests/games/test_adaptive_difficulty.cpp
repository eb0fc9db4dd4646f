// Kaernbach's weighted up-down rule of the reaching game's difficulty.
#include <QtTest>

#include "egoreach/core/calibration/seeded_rng.h"
#include "reaching/adaptive_difficulty.h"

using namespace egoreach::games;

class TestAdaptiveDifficulty : public QObject {
  Q_OBJECT
 private slots:
  void steps_by_hand();
  void settles_where_success_is_the_target_rate();
  void bad_rules_are_refused();
};

void TestAdaptiveDifficulty::steps_by_hand() {
  // p = 0.7, step 0.1: a success adds 0.1 x 0.3 = 0.03, a failure removes 0.1 x 0.7 = 0.07.
  AdaptiveDifficulty d({0.6, 0.4, 1.0, 0.1, 0.7});
  d.record(true);
  QVERIFY(qAbs(d.level() - 0.63) < 1e-12);
  d.record(false);
  QVERIFY(qAbs(d.level() - 0.56) < 1e-12);
  // Clamped at the bounds: 0.56 - 3 x 0.07 = 0.35 -> 0.4.
  for (int i = 0; i < 3; ++i)
    d.record(false);
  QCOMPARE(d.level(), 0.4);
  for (int i = 0; i < 30; ++i)
    d.record(true);
  QCOMPARE(d.level(), 1.0);
}

void TestAdaptiveDifficulty::settles_where_success_is_the_target_rate() {
  // A patient succeeding with probability 1 - level (linear): success = 0.7 at level 0.3.
  // The mean level over many trials must settle there (the step is small against the
  // range, so the walk's spread is about a step).
  egoreach::calibration::SeededRng rng(7);
  AdaptiveDifficulty d({0.8, 0.0, 1.0, 0.02, 0.7});
  double sum = 0.0;
  int n = 0;
  for (int trial = 0; trial < 6000; ++trial) {
    d.record(rng.uniform01() < 1.0 - d.level());
    if (trial >= 1000) {
      sum += d.level();
      ++n;
    }
  }
  QVERIFY2(qAbs(sum / n - 0.3) < 0.02, qPrintable(QString::number(sum / n)));
}

void TestAdaptiveDifficulty::bad_rules_are_refused() {
  QVERIFY(validate(DifficultyRule{}).ok());
  QVERIFY(!validate({0.6, 0.8, 0.4, 0.1, 0.7}).ok());  // min > max
  QVERIFY(!validate({0.2, 0.4, 1.0, 0.1, 0.7}).ok());  // start below min
  QVERIFY(!validate({0.6, 0.4, 1.0, 0.0, 0.7}).ok());  // no step
  QVERIFY(!validate({0.6, 0.4, 1.0, 0.1, 1.0}).ok());  // rate not in (0, 1)
  QVERIFY(!validate({0.6, 0.4, 1.0, std::nan(""), 0.7}).ok());
}

QTEST_APPLESS_MAIN(TestAdaptiveDifficulty)
#include "test_adaptive_difficulty.moc"
