// SPARC and log dimensionless jerk against values computed independently here: closed forms
// of the minimum-jerk reach, and for SPARC the continuous Fourier transform of the analytic
// speed profile evaluated by Simpson quadrature (no FFT), with the arc length of
// Balasubramanian et al. 2015 taken on that spectrum. Also their invariances.
#include <QtTest>

#include <cmath>
#include <functional>
#include <numbers>

#include "analytic_profiles.h"
#include "egoreach/core/metrics/reach_metrics.h"
#include "egoreach/core/metrics/smoothness.h"

using namespace egoreach;
using egoreach::test::MinJerk;
using egoreach::test::reference_sparc;

class TestSmoothness : public QObject {
  Q_OBJECT
 private slots:
  void sparc_of_minimum_jerk_matches_quadrature();
  void sparc_of_overlapping_submovements_matches_quadrature();
  void sparc_is_invariant_to_amplitude_and_duration();
  void sparc_rejects_bad_input();
  void ldlj_of_minimum_jerk_whole_reach_is_closed_form();
  void ldlj_of_minimum_jerk_inside_five_percent_window();
  void ldlj_of_overlapping_submovements_matches_quadrature();
  void ldlj_rejects_constant_velocity();
};

namespace {

constexpr double kDt = 0.001;  // 1 kHz sampling

std::vector<double> sampled_speed(const std::function<double(double)>& v, double a, double b) {
  std::vector<double> out;
  const int n = static_cast<int>(std::llround((b - a) / kDt));
  for (int i = 0; i <= n; ++i)
    out.push_back(v(a + i * kDt));
  return out;
}

std::vector<glm::dvec3> sampled_velocity(const std::vector<MinJerk>& parts, double a, double b) {
  std::vector<glm::dvec3> out;
  const int n = static_cast<int>(std::llround((b - a) / kDt));
  for (int i = 0; i <= n; ++i) {
    glm::dvec3 v(0.0);
    for (const MinJerk& m : parts)
      v += m.speed(a + i * kDt) * m.direction;
    out.push_back(v);
  }
  return out;
}

}  // namespace

void TestSmoothness::sparc_of_minimum_jerk_matches_quadrature() {
  const MinJerk reach{0.0, 1.0, 0.3};
  const auto v = [&](double t) { return reach.speed(t); };
  const double expected = reference_sparc(v, 0.0, 1.0);
  const auto got = metrics::sparc(sampled_speed(v, 0.0, 1.0), 1.0 / kDt, {});
  QVERIFY2(got.ok(), got.ok() ? "" : got.error().c_str());
  // The minimum-jerk reach is close to the smoothest profile: SPARC a little below -1.4.
  QVERIFY(expected < -1.3 && expected > -1.7);
  QVERIFY2(std::abs(got.value() - expected) < 0.01,
           qPrintable(QString("sparc %1, reference %2").arg(got.value()).arg(expected)));
}

void TestSmoothness::sparc_of_overlapping_submovements_matches_quadrature() {
  // A primary reach and a corrective submovement that starts before the first has ended.
  const MinJerk primary{0.0, 0.8, 0.25};
  const MinJerk correction{0.6, 0.5, 0.08};
  const auto v = [&](double t) { return primary.speed(t) + correction.speed(t); };
  const double expected = reference_sparc(v, 0.0, 1.1);
  const auto got = metrics::sparc(sampled_speed(v, 0.0, 1.1), 1.0 / kDt, {});
  QVERIFY(got.ok());
  QVERIFY2(std::abs(got.value() - expected) < 0.02,
           qPrintable(QString("sparc %1, reference %2").arg(got.value()).arg(expected)));
  // Less smooth than a single reach.
  const MinJerk single{0.0, 1.1, 0.33};
  const auto smooth = metrics::sparc(
      sampled_speed([&](double t) { return single.speed(t); }, 0.0, 1.1), 1000.0, {});
  QVERIFY(got.value() < smooth.value() - 0.1);
}

void TestSmoothness::sparc_is_invariant_to_amplitude_and_duration() {
  const MinJerk primary{0.0, 0.8, 0.25};
  const MinJerk correction{0.6, 0.5, 0.08};
  const auto base = metrics::sparc(
      sampled_speed([&](double t) { return primary.speed(t) + correction.speed(t); }, 0.0, 1.1),
      1000.0, {});
  // Amplitude x 3.
  const MinJerk p3{0.0, 0.8, 0.75}, c3{0.6, 0.5, 0.24};
  const auto amplitude = metrics::sparc(
      sampled_speed([&](double t) { return p3.speed(t) + c3.speed(t); }, 0.0, 1.1), 1000.0, {});
  // Duration x 2 (every time doubled), same distances.
  const MinJerk p2{0.0, 1.6, 0.25}, c2{1.2, 1.0, 0.08};
  const auto duration = metrics::sparc(
      sampled_speed([&](double t) { return p2.speed(t) + c2.speed(t); }, 0.0, 2.2), 1000.0, {});
  QVERIFY(base.ok() && amplitude.ok() && duration.ok());
  QVERIFY(std::abs(amplitude.value() - base.value()) < 1e-9);
  QVERIFY2(std::abs(duration.value() - base.value()) < 0.01,
           qPrintable(QString("%1 vs %2").arg(duration.value()).arg(base.value())));
}

void TestSmoothness::sparc_rejects_bad_input() {
  QVERIFY(!metrics::sparc(std::vector<double>{1.0}, 100.0, {}).ok());
  QVERIFY(!metrics::sparc(std::vector<double>(50, 0.0), 100.0, {}).ok());
  QVERIFY(!metrics::sparc(std::vector<double>(50, 1.0), 0.0, {}).ok());
  metrics::SparcParams bad;
  bad.amplitude_threshold = 1.5;
  QVERIFY(!metrics::sparc(std::vector<double>(50, 1.0), 100.0, bad).ok());
}

void TestSmoothness::ldlj_of_minimum_jerk_whole_reach_is_closed_form() {
  // integral_0^T jerk^2 dt = 3600 D^2 / T^5 * integral_0^1 (1 - 6u + 6u^2)^2 du = 720 D^2 / T^5
  // and v_peak = 1.875 D / T, so T^3 / v_peak^2 * integral = 720 / 1.875^2 = 204.8 for any D, T.
  const double expected = -std::log(720.0 / (1.875 * 1.875));
  for (const auto& [duration, distance] : {std::pair{1.0, 0.3}, std::pair{0.6, 0.12}}) {
    const MinJerk reach{0.0, duration, distance};
    const auto v = sampled_velocity({reach}, 0.0, duration);
    const auto got = metrics::log_dimensionless_jerk(v, kDt, 0, v.size() - 1);
    QVERIFY(got.ok());
    QVERIFY2(std::abs(got.value() - expected) < 0.01,
             qPrintable(QString("ldlj %1, expected %2").arg(got.value()).arg(expected)));
  }
}

void TestSmoothness::ldlj_of_minimum_jerk_inside_five_percent_window() {
  // Through compute_reach_metrics, with rest before and after: the 5 % rule trims the reach
  // to [u0, 1 - u0] with 16 u0^2 (1 - u0)^2 = 0.05, u0 = (1 - sqrt(1 - sqrt(0.05))) / 2.
  // There integral jerk^2 = 3600 D^2 / T^5 [F(1 - u0) - F(u0)] with
  // F(u) = u - 6u^2 + 16u^3 - 18u^4 + 36/5 u^5 (antiderivative of (1 - 6u + 6u^2)^2), and the
  // window lasts T (1 - 2 u0); the peak is still 1.875 D / T.
  const double D = 0.3, T = 0.9;
  const double u0 = (1.0 - std::sqrt(1.0 - std::sqrt(0.05))) / 2.0;
  const auto F = [](double u) {
    return u - 6 * u * u + 16 * std::pow(u, 3) - 18 * std::pow(u, 4) + 7.2 * std::pow(u, 5);
  };
  const double integral = 3600.0 * D * D / std::pow(T, 5) * (F(1.0 - u0) - F(u0));
  const double window = T * (1.0 - 2.0 * u0);
  const double vpeak = 1.875 * D / T;
  const double expected = -std::log(std::pow(window, 3) / (vpeak * vpeak) * integral);
  const auto trajectory = test::sample({MinJerk{0.3, T, D}}, 0.0, 1.5, kDt);
  // The closed form is of the unfiltered reach: the position filter is off here (its effect
  // on noisy reaches is test_reach_metrics's).
  metrics::MetricsOptions unfiltered;
  unfiltered.filter.cutoff_hz = 0.0;
  const auto got = metrics::compute_reach_metrics(trajectory, {}, unfiltered);
  QVERIFY2(got.ok(), got.ok() ? "" : got.error().c_str());
  QVERIFY2(std::abs(got.value().ldlj - expected) < 0.01,
           qPrintable(QString("ldlj %1, expected %2").arg(got.value().ldlj).arg(expected)));
}

void TestSmoothness::ldlj_of_overlapping_submovements_matches_quadrature() {
  // Two submovements in different directions; the jerk of the sum is the sum of the analytic
  // jerks, integrated here by Simpson piecewise between the submovements' start and end times
  // (the jerk jumps there); v_peak by a dense scan of the analytic speed.
  const MinJerk a{0.0, 0.7, 0.25, {1.0, 0.0, 0.0}};
  const MinJerk b{0.5, 0.5, 0.1, glm::normalize(glm::dvec3(1.0, 1.0, 0.0))};
  const double end = 1.0;
  const auto jerk2 = [&](double t) {
    const glm::dvec3 j = a.jerk(t) * a.direction + b.jerk(t) * b.direction;
    return glm::dot(j, j);
  };
  const double integral = test::simpson(jerk2, 0.0, 0.5, 2000) +
                          test::simpson(jerk2, 0.5, 0.7, 2000) +
                          test::simpson(jerk2, 0.7, 1.0, 2000);
  double vpeak = 0.0;
  for (double t = 0.0; t <= end; t += 1e-5)
    vpeak = std::max(vpeak, glm::length(a.speed(t) * a.direction + b.speed(t) * b.direction));
  const double expected = -std::log(end * end * end / (vpeak * vpeak) * integral);
  const auto v = sampled_velocity({a, b}, 0.0, end);
  const auto got = metrics::log_dimensionless_jerk(v, kDt, 0, v.size() - 1);
  QVERIFY(got.ok());
  QVERIFY2(std::abs(got.value() - expected) < 0.03,
           qPrintable(QString("ldlj %1, expected %2").arg(got.value()).arg(expected)));
  // Less smooth than one minimum-jerk reach (-5.32).
  QVERIFY(got.value() < -std::log(204.8) - 0.3);
}

void TestSmoothness::ldlj_rejects_constant_velocity() {
  const std::vector<glm::dvec3> v(100, glm::dvec3(0.2, 0.0, 0.0));
  QVERIFY(!metrics::log_dimensionless_jerk(v, kDt, 0, 99).ok());
  const std::vector<glm::dvec3> still(100, glm::dvec3(0.0));
  QVERIFY(!metrics::log_dimensionless_jerk(still, kDt, 0, 99).ok());
  QVERIFY(!metrics::log_dimensionless_jerk(v, kDt, 0, 1).ok());
}

QTEST_APPLESS_MAIN(TestSmoothness)
#include "test_smoothness.moc"
