// The distortion functions of SPEC section 3 against their invariants and against values
// worked out by hand from the formulas.
#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>

#include "egoreach/core/distortion/distortion.h"

using namespace egoreach;

class TestDistortion : public QObject {
  Q_OBJECT
 private slots:
  void zero_stays_zero_for_every_kind();
  void zero_gain_and_zero_strength_are_identity();
  void gain_factor_matches_powers_of_ten();
  void linear_gain_scales_length();
  void range_limited_are_continuous_at_action_range();
  void range_limited_are_identity_beyond_action_range();
  void exponential_matches_formula_and_is_monotonic();
  void cosine_matches_formula();
  void cosine_backwards_exactly_above_range_over_pi();
  void direction_is_preserved();
  void format_gain_shows_factor();
  void bad_parameters_rejected();
};

namespace {

glm::vec3 random_vector(std::mt19937& rng, float max_length_m) {
  std::uniform_real_distribution<float> component(-1.0f, 1.0f);
  std::uniform_real_distribution<float> length(0.0f, max_length_m);
  glm::vec3 v;
  do {
    v = {component(rng), component(rng), component(rng)};
  } while (glm::length(v) < 1e-3f);
  return glm::normalize(v) * length(rng);
}

std::vector<Distortion> sample_distortions() {
  std::vector<Distortion> all;
  for (double gain_db : {-12.0, -3.0, -0.5, 0.0, 0.5, 3.0, 9.0, 20.0}) {
    all.push_back(Distortion::linear_gain(gain_db));
  }
  for (double s : {-3.0, -1.0, 0.0, 0.5, 1.0, 4.0}) {
    all.push_back(Distortion::exponential(s, 0.3).value());
  }
  for (double s : {-0.12, 0.0, 0.05, 0.09, 0.2}) {
    all.push_back(Distortion::cosine(s, 0.3).value());
  }
  return all;
}

// Numeric derivative of f by central differences.
double numeric_slope(const Distortion& d, double x, double h) {
  return (static_cast<double>(d.distorted_distance_m(static_cast<float>(x + h))) -
          static_cast<double>(d.distorted_distance_m(static_cast<float>(x - h)))) /
         (2.0 * h);
}

}  // namespace

void TestDistortion::zero_stays_zero_for_every_kind() {
  for (const Distortion& d : sample_distortions()) {
    const glm::vec3 out = d.apply(glm::vec3(0.0f));
    // Exactly zero, not approximately: a touch must stay a touch.
    QCOMPARE(out.x, 0.0f);
    QCOMPARE(out.y, 0.0f);
    QCOMPARE(out.z, 0.0f);
    QCOMPARE(d.distorted_distance_m(0.0f), 0.0f);
  }
  // The smallest positive float keeps its direction without overflow or NaN (the
  // exponential's infinite slope at 0 may still lift it to a fraction of a millimetre).
  const glm::vec3 tiny(std::numeric_limits<float>::denorm_min(), 0.0f, 0.0f);
  for (const Distortion& d : sample_distortions()) {
    const glm::vec3 out = d.apply(tiny);
    QVERIFY(std::isfinite(out.x) && out.x >= 0.0f && out.y == 0.0f && out.z == 0.0f);
    QVERIFY(out.x < 1e-3f);
  }
}

void TestDistortion::zero_gain_and_zero_strength_are_identity() {
  std::mt19937 rng(7);
  const Distortion identities[] = {Distortion::identity(), Distortion::linear_gain(0.0),
                                   Distortion::exponential(0.0, 0.25).value(),
                                   Distortion::cosine(0.0, 0.25).value()};
  for (const Distortion& d : identities) {
    QVERIFY(d.is_identity());
    for (int i = 0; i < 1000; ++i) {
      const glm::vec3 v = random_vector(rng, 0.6f);
      QVERIFY(glm::distance(d.apply(v), v) <= 1e-7f);
    }
  }
  QVERIFY(!Distortion::linear_gain(0.1).is_identity());
  QVERIFY(!Distortion::exponential(0.1, 0.25).value().is_identity());
  QVERIFY(!Distortion::cosine(0.01, 0.25).value().is_identity());
}

void TestDistortion::gain_factor_matches_powers_of_ten() {
  // 10^0.3 = 1.995262..., 10^-0.3 = 0.501187..., 10^0.9 = 7.943282... (tables of log10).
  QVERIFY(std::abs(gain_factor(3.0) - 1.99526) < 1e-5);
  QVERIFY(std::abs(gain_factor(-3.0) - 0.501187) < 1e-6);
  QVERIFY(std::abs(gain_factor(9.0) - 7.943282) < 1e-6);
  QCOMPARE(gain_factor(0.0), 1.0);
  QVERIFY(std::abs(gain_factor(10.0) - 10.0) < 1e-12);
  // The thesis convention is 10 log10, not 20 log10: +3 dB is x2, not x1.41.
  QVERIFY(std::abs(gain_factor(3.0) - 2.0) < 0.005);
  // Opposite gains are reciprocal factors.
  QVERIFY(std::abs(gain_factor(4.2) * gain_factor(-4.2) - 1.0) < 1e-12);
}

void TestDistortion::linear_gain_scales_length() {
  const Distortion plus3 = Distortion::linear_gain(3.0);
  const glm::vec3 v(0.03f, -0.04f, 0.0f);  // |v| = 0.05 m
  const glm::vec3 out = plus3.apply(v);
  QVERIFY(std::abs(glm::length(out) - 0.05f * 1.99526f) < 1e-6f);
  QVERIFY(std::abs(plus3.distorted_distance_m(0.2f) - 0.2f * 1.99526f) < 1e-6f);
  const Distortion minus3 = Distortion::linear_gain(-3.0);
  QVERIFY(std::abs(minus3.distorted_distance_m(0.2f) - 0.2f * 0.501187f) < 1e-6f);
}

void TestDistortion::range_limited_are_continuous_at_action_range() {
  const float a_r = 0.3f;
  const float h = 1e-4f;
  for (const Distortion& d : sample_distortions()) {
    if (d.kind == DistortionKind::kLinearGain) {
      continue;
    }
    // f(a_r) = a_r, and both one-sided neighbours are within the slope bound of it.
    QVERIFY(std::abs(d.distorted_distance_m(a_r) - a_r) < 1e-6f);
    const float left = d.distorted_distance_m(a_r - h);
    const float right = d.distorted_distance_m(a_r + h);
    QCOMPARE(right, a_r + h);  // identity beyond
    // Left limit: |f(a_r - h) - a_r| shrinks with h (Lipschitz near a_r for these s; the
    // exponential's slope at a_r is 2^-s <= 8, the cosine's 1).
    QVERIFY(std::abs(left - a_r) < 10.0f * h);
    const float left_fine = d.distorted_distance_m(a_r - h / 10.0f);
    QVERIFY(std::abs(left_fine - a_r) < std::abs(left - a_r) + 1e-7f);
  }
}

void TestDistortion::range_limited_are_identity_beyond_action_range() {
  std::mt19937 rng(11);
  const Distortion e = Distortion::exponential(2.0, 0.2).value();
  const Distortion c = Distortion::cosine(0.05, 0.2).value();
  for (int i = 0; i < 500; ++i) {
    glm::vec3 v = random_vector(rng, 1.0f);
    if (glm::length(v) <= 0.2001f) {
      continue;
    }
    QCOMPARE(e.apply(v), v);
    QCOMPARE(c.apply(v), v);
  }
}

void TestDistortion::exponential_matches_formula_and_is_monotonic() {
  // s = 1, a_r = 0.4: f(d) = 0.4 * (d / 0.4)^(1/2). f(0.1) = 0.4 * 0.5 = 0.2.
  const Distortion s1 = Distortion::exponential(1.0, 0.4).value();
  QVERIFY(std::abs(s1.distorted_distance_m(0.1f) - 0.2f) < 1e-6f);
  // s = -1: exponent 2, f(0.1) = 0.4 * 0.0625 = 0.025 (hindered).
  const Distortion sm1 = Distortion::exponential(-1.0, 0.4).value();
  QVERIFY(std::abs(sm1.distorted_distance_m(0.1f) - 0.025f) < 1e-7f);
  // s = 2: exponent 1/4, f(0.025) = 0.4 * (1/16)^(1/4) = 0.4 * 0.5 = 0.2.
  const Distortion s2 = Distortion::exponential(2.0, 0.4).value();
  QVERIFY(std::abs(s2.distorted_distance_m(0.025f) - 0.2f) < 1e-6f);

  for (double s : {-3.0, -1.0, -0.25, 0.25, 1.0, 3.0, 6.0}) {
    const Distortion d = Distortion::exponential(s, 0.4).value();
    float previous = d.distorted_distance_m(0.0f);
    for (int i = 1; i <= 20000; ++i) {
      const float x = 0.6f * static_cast<float>(i) / 20000.0f;  // crosses a_r = 0.4
      const float fx = d.distorted_distance_m(x);
      QVERIFY2(fx >= previous, qPrintable(QString("s=%1 d=%2").arg(s).arg(x)));
      previous = fx;
    }
  }
}

void TestDistortion::cosine_matches_formula() {
  // s = 0.1, a_r = 0.4: at d = a_r / 2 = 0.2, cos(pi) = -1: f = 0.1 + 0.2 = 0.3.
  const Distortion c = Distortion::cosine(0.1, 0.4).value();
  QVERIFY(std::abs(c.distorted_distance_m(0.2f) - 0.3f) < 1e-6f);
  // d = a_r / 4 = 0.1: cos(pi/2) = 0: f = 0.05 + 0.1 = 0.15.
  QVERIFY(std::abs(c.distorted_distance_m(0.1f) - 0.15f) < 1e-6f);
  // Negative strength mirrors: f(0.2) = -0.1 + 0.2 = 0.1.
  const Distortion n = Distortion::cosine(-0.1, 0.4).value();
  QVERIFY(std::abs(n.distorted_distance_m(0.2f) - 0.1f) < 1e-6f);
  // s = -0.3 < -a_r / 2: f(0.2) = -0.1, the displacement points the other way.
  const Distortion reversed = Distortion::cosine(-0.3, 0.4).value();
  const glm::vec3 out = reversed.apply({0.0f, 0.2f, 0.0f});
  QVERIFY(std::abs(out.y - (-0.1f)) < 1e-6f);
  QVERIFY(!cosine_backward_warning(-0.3, 0.4).empty());
}

void TestDistortion::cosine_backwards_exactly_above_range_over_pi() {
  // f'(d) = s pi / a_r sin(2 pi d / a_r) + 1, whose minimum (at d = 3 a_r / 4) is
  // 1 - s pi / a_r: negative exactly when s > a_r / pi.
  const double a_r = 0.3;
  const double critical = a_r / std::numbers::pi;  // 0.0954930 m
  const auto min_numeric_slope = [&](double s) {
    const Distortion d = Distortion::cosine(s, a_r).value();
    double lowest = 1e9;
    for (int i = 20; i < 3000; ++i) {  // d - h stays >= 0
      lowest = std::min(lowest, numeric_slope(d, a_r * i / 3000.0, 1e-3));
    }
    return lowest;
  };
  // 10 % either side of the critical strength: predicted minima are +0.1 and -0.1.
  QVERIFY(std::abs(min_numeric_slope(0.9 * critical) - 0.1) < 0.01);
  QVERIFY(std::abs(min_numeric_slope(1.1 * critical) - (-0.1)) < 0.01);
  QVERIFY(min_numeric_slope(0.9 * critical) > 0.0);
  QVERIFY(min_numeric_slope(1.1 * critical) < 0.0);

  QVERIFY(cosine_backward_warning(0.9 * critical, a_r).empty());
  QVERIFY(cosine_backward_warning(0.999 * critical, a_r).empty());
  QVERIFY(!cosine_backward_warning(1.001 * critical, a_r).empty());
  QVERIFY(!cosine_backward_warning(0.4, 1.0).empty());  // the thesis's s = 0.4 at a_r = 1
  QVERIFY(cosine_backward_warning(0.3, 1.0).empty());   // 0.3 < 1/pi = 0.318
  // Negative strength: f'(d) min = 1 - |s| pi / a_r, same threshold.
  QVERIFY(min_numeric_slope(-1.1 * critical) < 0.0);
  QVERIFY(!cosine_backward_warning(-1.1 * critical, a_r).empty());
  QVERIFY(cosine_backward_warning(-0.9 * critical, a_r).empty());
  // The message names the numbers a therapist can act on.
  const std::string text = cosine_backward_warning(0.4, 1.0);
  QVERIFY(text.find("0.400") != std::string::npos);
  QVERIFY(text.find("0.318") != std::string::npos);
  // Rejected parameters give no warning (cosine() reports them).
  QVERIFY(cosine_backward_warning(0.4, 0.0).empty());
}

void TestDistortion::direction_is_preserved() {
  std::mt19937 rng(3);
  for (const Distortion& d : sample_distortions()) {
    // A cosine with s < -a_r / 2 reverses mid-range (f(a_r / 2) = a_r / 2 + s < 0); the
    // samples stay above that (-0.12 > -0.15).
    for (int i = 0; i < 300; ++i) {
      const glm::vec3 v = random_vector(rng, 0.5f);
      if (glm::length(v) < 1e-4f) {
        continue;
      }
      const glm::vec3 out = d.apply(v);
      QVERIFY(glm::length(out) > 0.0f);
      QVERIFY(glm::dot(glm::normalize(out), glm::normalize(v)) > 1.0f - 1e-6f);
      // Relative: at +20 dB (x100) a 0.5 m vector becomes 50 m, where a float ulp is 4 um.
      const float expected = d.distorted_distance_m(glm::length(v));
      QVERIFY(std::abs(glm::length(out) - expected) <= 1e-6f * std::max(1.0f, expected));
    }
  }
}

void TestDistortion::format_gain_shows_factor() {
  QCOMPARE(QString::fromStdString(format_gain(3.0)), QString("+3.0 dB (x2.0)"));
  QCOMPARE(QString::fromStdString(format_gain(-3.0)), QString("-3.0 dB (x0.50)"));
  QCOMPARE(QString::fromStdString(format_gain(9.0)), QString("+9.0 dB (x7.9)"));
  QCOMPARE(QString::fromStdString(format_gain(0.0)), QString("0.0 dB (x1.0)"));
  QCOMPARE(QString::fromStdString(format_gain(-0.01)), QString("0.0 dB (x1.0)"));
  // 10^1.2 = 15.85; 10^-1 = 0.1; 10^-1.3 = 0.0501.
  QCOMPARE(QString::fromStdString(format_gain(12.0)), QString("+12.0 dB (x15.8)"));
  QCOMPARE(QString::fromStdString(format_gain(-10.0)), QString("-10.0 dB (x0.10)"));
  QCOMPARE(QString::fromStdString(format_gain(-13.0)), QString("-13.0 dB (x0.050)"));
  QCOMPARE(QString::fromStdString(format_gain(1.5)), QString("+1.5 dB (x1.4)"));
}

void TestDistortion::bad_parameters_rejected() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  QVERIFY(!Distortion::exponential(1.0, 0.0).ok());
  QVERIFY(!Distortion::exponential(1.0, -0.2).ok());
  QVERIFY(!Distortion::exponential(nan, 0.2).ok());
  QVERIFY(!Distortion::exponential(1.0, inf).ok());
  QVERIFY(!Distortion::exponential(inf, 0.2).ok());
  QVERIFY(!Distortion::cosine(0.1, 0.0).ok());
  QVERIFY(!Distortion::cosine(0.1, -1.0).ok());
  QVERIFY(!Distortion::cosine(nan, 0.3).ok());
  QVERIFY(!Distortion::cosine(0.1, nan).ok());
  const Result<Distortion> bad = Distortion::cosine(0.1, -1.0);
  QVERIFY(QString::fromStdString(bad.error()).contains("action range"));
  QVERIFY(Distortion::exponential(-2.0, 0.2).ok());
  QVERIFY(Distortion::cosine(0.5, 0.2).ok());  // accepted, but warned about
  QCOMPARE(QString::fromStdString(format_gain(nan)), QString("invalid gain"));
}

QTEST_APPLESS_MAIN(TestDistortion)
#include "test_distortion.moc"
