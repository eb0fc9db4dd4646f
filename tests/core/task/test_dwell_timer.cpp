// Dwell timers on a fake clock: the condition must hold without interruption.
#include <QtTest>

#include "egoreach/core/task/dwell_timer.h"

using namespace egoreach;

class TestDwellTimer : public QObject {
  Q_OBJECT
 private slots:
  void completes_after_continuous_hold();
  void interruption_restarts_the_count();
  void zero_dwell_completes_on_first_contact();
};

void TestDwellTimer::completes_after_continuous_hold() {
  task::DwellTimer timer(0.1);
  QVERIFY(!timer.update(false, 0.0));
  QVERIFY(!timer.update(true, 1.0));
  QCOMPARE(*timer.held_since_s(), 1.0);
  QVERIFY(!timer.update(true, 1.05));
  QVERIFY(!timer.update(true, 1.099));
  QVERIFY(timer.update(true, 1.1));
  QCOMPARE(*timer.done_at_s(), 1.1);
  QVERIFY(timer.update(false, 1.2));  // stays done
  timer.reset();
  QVERIFY(!timer.done());
  QVERIFY(!timer.held_since_s().has_value());
}

void TestDwellTimer::interruption_restarts_the_count() {
  task::DwellTimer timer(0.25);
  for (double t = 0.0; t < 0.2; t += 0.01)
    QVERIFY(!timer.update(true, t));
  QVERIFY(!timer.update(false, 0.2));
  QVERIFY(!timer.update(true, 0.21));
  QVERIFY(!timer.update(true, 0.45));  // 0.24 s since the new contact
  QVERIFY(timer.update(true, 0.47));
  QCOMPARE(*timer.held_since_s(), 0.21);
}

void TestDwellTimer::zero_dwell_completes_on_first_contact() {
  task::DwellTimer timer;
  QVERIFY(!timer.update(false, 3.0));
  QVERIFY(timer.update(true, 3.5));
  timer.reset(0.1);
  QCOMPARE(timer.required_s(), 0.1);
  QVERIFY(!timer.update(true, 4.0));
}

QTEST_APPLESS_MAIN(TestDwellTimer)
#include "test_dwell_timer.moc"
