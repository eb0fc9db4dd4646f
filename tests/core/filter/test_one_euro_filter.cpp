// The 1-euro filter against its defining recurrence, worked by hand on two samples, and
// its qualitative properties: convergence, smoothness on a step, less lag with beta > 0.
#include <QtTest>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "egoreach/core/filter/one_euro_filter.h"

using namespace egoreach;

class TestOneEuroFilter : public QObject {
  Q_OBJECT
 private slots:
  void first_sample_passes_through();
  void two_samples_match_hand_worked_values();
  void constant_input_converges();
  void step_response_is_smooth_and_bounded();
  void beta_reduces_lag_at_speed();
  void repeated_timestamp_is_ignored();
  void reset_forgets_history();
};

void TestOneEuroFilter::first_sample_passes_through() {
  OneEuroFilter filter({1.0f, 0.5f, 1.0f});
  const glm::vec3 x(0.1f, 1.2f, -0.4f);
  QCOMPARE(filter.filter(x, 3.0), x);
}

void TestOneEuroFilter::two_samples_match_hand_worked_values() {
  // x(0) = 0, x(0.1 s) = (1, 0, 0) m; min_cutoff 1 Hz, d_cutoff 1 Hz, dt = 0.1 s.
  // alpha(1 Hz) = r / (r + 1), r = 2 pi * 0.1 = 0.628319 -> alpha = 0.385869.
  // dx = 10 m/s -> dx_hat = 0.385869 * 10 = 3.85869 m/s.
  // beta = 0:   cutoff 1 Hz,                 x_hat = 0.385869.
  // beta = 0.5: cutoff 1 + 0.5 * 3.85869 = 2.929345 Hz, r = 1.840558, alpha = 0.647956.
  OneEuroFilter plain({1.0f, 0.0f, 1.0f});
  OneEuroFilter fast({1.0f, 0.5f, 1.0f});
  plain.filter(glm::vec3(0.0f), 0.0);
  fast.filter(glm::vec3(0.0f), 0.0);
  const glm::vec3 p = plain.filter({1.0f, 0.0f, 0.0f}, 0.1);
  const glm::vec3 f = fast.filter({1.0f, 0.0f, 0.0f}, 0.1);
  QVERIFY2(std::abs(p.x - 0.385869f) < 1e-5f, qPrintable(QString::number(p.x)));
  QVERIFY2(std::abs(f.x - 0.647956f) < 1e-5f, qPrintable(QString::number(f.x)));
  QCOMPARE(p.y, 0.0f);
  QCOMPARE(f.z, 0.0f);
  // Speed is the norm of the vector derivative: the same step along a diagonal gives the
  // same filtered distance along that diagonal.
  OneEuroFilter diagonal({1.0f, 0.5f, 1.0f});
  const glm::vec3 dir = glm::normalize(glm::vec3(1.0f, -2.0f, 2.0f));
  diagonal.filter(glm::vec3(0.0f), 0.0);
  const glm::vec3 d = diagonal.filter(dir, 0.1);
  QVERIFY(std::abs(glm::length(d) - 0.647956f) < 1e-5f);
  QVERIFY(glm::dot(glm::normalize(d), dir) > 1.0f - 1e-6f);
}

void TestOneEuroFilter::constant_input_converges() {
  OneEuroFilter filter({1.0f, 0.3f, 1.0f});
  filter.filter(glm::vec3(0.0f), 0.0);
  const glm::vec3 target(0.3f, 1.1f, -0.2f);
  glm::vec3 out(0.0f);
  float previous_error = glm::length(target);
  for (int i = 1; i <= 900; ++i) {  // 10 s at 90 Hz
    out = filter.filter(target, i / 90.0);
    const float error = glm::distance(out, target);
    QVERIFY(error <= previous_error + 1e-6f);  // never moves away (beyond float rounding)
    previous_error = error;
  }
  // At least the 1 Hz floor: error shrinks by 1 - alpha ~ 0.935 per 11 ms frame, so
  // 0.935^900 < 1e-20: converged to float precision.
  QVERIFY(glm::distance(out, target) < 1e-5f);
}

void TestOneEuroFilter::step_response_is_smooth_and_bounded() {
  OneEuroFilter filter({1.5f, 0.2f, 1.0f});
  for (int i = 0; i < 90; ++i) {
    filter.filter(glm::vec3(0.0f), i / 90.0);
  }
  float previous = 0.0f;
  float largest_jump = 0.0f;
  for (int i = 90; i < 450; ++i) {
    const float x = filter.filter({0.2f, 0.0f, 0.0f}, i / 90.0).x;
    QVERIFY(x >= previous - 1e-7f);  // monotonic approach, no overshoot
    QVERIFY(x <= 0.2f + 1e-6f);
    largest_jump = std::max(largest_jump, x - previous);
    previous = x;
  }
  // The raw step is 0.2 m in one frame; the filtered first move is a fraction of it.
  QVERIFY2(largest_jump < 0.5f * 0.2f, qPrintable(QString::number(largest_jump)));
  QVERIFY(previous > 0.199f);
}

void TestOneEuroFilter::beta_reduces_lag_at_speed() {
  // A ramp at 1 m/s sampled at 90 Hz: after settling, a first-order filter lags by
  // v * tau with tau = 1 / (2 pi fc) (plus a sampling term). With beta = 0: fc = 1 Hz,
  // lag ~0.16 m; with beta = 1: fc ~ 1 + |v| = 2 Hz, lag ~0.08 m.
  OneEuroFilter plain({1.0f, 0.0f, 1.0f});
  OneEuroFilter fast({1.0f, 1.0f, 1.0f});
  float lag_plain = 0.0f;
  float lag_fast = 0.0f;
  for (int i = 0; i <= 900; ++i) {
    const double t = i / 90.0;
    const glm::vec3 x(static_cast<float>(t), 0.0f, 0.0f);
    lag_plain = x.x - plain.filter(x, t).x;
    lag_fast = x.x - fast.filter(x, t).x;
  }
  // Steady-state lag of y += a (x - y) on a ramp of step v dt: v dt (1 - a) / a.
  const double dt = 1.0 / 90.0;
  const auto steady_lag = [&](double cutoff_hz) {
    const double r = 2.0 * std::numbers::pi * cutoff_hz * dt;
    const double a = r / (r + 1.0);
    return dt * (1.0 - a) / a;
  };
  QVERIFY(std::abs(lag_plain - steady_lag(1.0)) < 1e-3);
  QVERIFY(std::abs(lag_fast - steady_lag(2.0)) < 1e-3);
  QVERIFY(lag_fast < 0.6f * lag_plain);
}

void TestOneEuroFilter::repeated_timestamp_is_ignored() {
  OneEuroFilter filter({1.0f, 0.5f, 1.0f});
  filter.filter(glm::vec3(0.0f), 1.0);
  const glm::vec3 a = filter.filter({1.0f, 0.0f, 0.0f}, 1.1);
  const glm::vec3 b = filter.filter({5.0f, 5.0f, 5.0f}, 1.1);
  const glm::vec3 c = filter.filter({5.0f, 5.0f, 5.0f}, 1.05);
  QCOMPARE(b, a);
  QCOMPARE(c, a);
  QVERIFY(std::isfinite(b.x));
}

void TestOneEuroFilter::reset_forgets_history() {
  OneEuroFilter filter;
  filter.filter(glm::vec3(0.0f), 0.0);
  filter.filter(glm::vec3(1.0f), 0.1);
  filter.reset();
  const glm::vec3 x(-2.0f, 0.5f, 0.25f);
  QCOMPARE(filter.filter(x, 0.2), x);
}

QTEST_APPLESS_MAIN(TestOneEuroFilter)
#include "test_one_euro_filter.moc"
