// The tracking-loss fade ramps at its stated durations, smoothly, and turns around
// without jumps.
#include <QtTest>

#include "egoreach/core/filter/tracking_loss_fade.h"

using namespace egoreach;

class TestTrackingLossFade : public QObject {
  Q_OBJECT
 private slots:
  void fades_out_over_fade_out_duration();
  void fades_in_over_fade_in_duration();
  void never_jumps_when_tracking_flickers();
  void first_sample_sets_state();
  void zero_duration_switches_at_once();
};

namespace {
// smoothstep(p) = p^2 (3 - 2 p), written out here as the reference.
float smoothstep_ref(float p) {
  return p * p * (3.0f - 2.0f * p);
}
}  // namespace

void TestTrackingLossFade::fades_out_over_fade_out_duration() {
  TrackingLossFade fade(0.5, 1.0);
  QCOMPARE(fade.update(true, 10.0), 1.0f);
  // Lost at 10.0 s: progress 1 - t / 0.5. At +0.125 s p = 0.75 -> w = 0.84375;
  // +0.25 s p = 0.5 -> 0.5; +0.4 s p = 0.2 -> 0.104; +0.5 s -> 0.
  QVERIFY(std::abs(fade.update(false, 10.125) - 0.84375f) < 1e-5f);
  QVERIFY(std::abs(fade.update(false, 10.25) - 0.5f) < 1e-5f);
  QVERIFY(std::abs(fade.update(false, 10.4) - 0.104f) < 1e-5f);
  QVERIFY(fade.update(false, 10.49) > 0.0f);
  QCOMPARE(fade.update(false, 10.5), 0.0f);
  QCOMPARE(fade.update(false, 12.0), 0.0f);
}

void TestTrackingLossFade::fades_in_over_fade_in_duration() {
  TrackingLossFade fade(0.5, 1.0);
  fade.update(false, 0.0);
  QCOMPARE(fade.weight(), 0.0f);
  // Back at 0 s with a 1 s fade-in: p = t.
  for (int i = 1; i <= 10; ++i) {
    const float t = 0.1f * static_cast<float>(i);
    const float w = fade.update(true, 0.1 * i);
    QVERIFY2(std::abs(w - smoothstep_ref(t)) < 1e-5f, qPrintable(QString::number(w)));
  }
  QCOMPARE(fade.weight(), 1.0f);
}

void TestTrackingLossFade::never_jumps_when_tracking_flickers() {
  // At 90 Hz the largest change per frame is the smoothstep's peak slope 1.5 / duration
  // times the frame time: 1.5 / 0.3 / 90 = 0.0556.
  TrackingLossFade fade(0.3, 0.3);
  fade.update(true, 0.0);
  float previous = fade.weight();
  for (int i = 1; i < 2000; ++i) {
    const bool tracked = (i / 17) % 3 != 0;  // irregular loss / recovery pattern
    const float w = fade.update(tracked, i / 90.0);
    QVERIFY(w >= 0.0f && w <= 1.0f);
    QVERIFY2(std::abs(w - previous) <= 1.5f / 0.3f / 90.0f + 1e-5f, qPrintable(QString::number(i)));
    previous = w;
  }
}

void TestTrackingLossFade::first_sample_sets_state() {
  TrackingLossFade lost_at_start(0.5, 0.5);
  QCOMPARE(lost_at_start.update(false, 1.0), 0.0f);
  TrackingLossFade tracked_at_start(0.5, 0.5);
  QCOMPARE(tracked_at_start.update(true, 1.0), 1.0f);
  tracked_at_start.update(false, 1.25);
  tracked_at_start.reset();
  QCOMPARE(tracked_at_start.update(true, 2.0), 1.0f);
}

void TestTrackingLossFade::zero_duration_switches_at_once() {
  TrackingLossFade fade(0.0, 0.0);
  fade.update(true, 0.0);
  QCOMPARE(fade.update(false, 0.01), 0.0f);
  QCOMPARE(fade.update(true, 0.02), 1.0f);
}

QTEST_APPLESS_MAIN(TestTrackingLossFade)
#include "test_tracking_loss_fade.moc"
