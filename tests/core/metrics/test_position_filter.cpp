// The zero-phase Butterworth position filter against the closed form of its response: a
// sinusoid at any frequency from 0.1 Hz to 0.44 x the sample rate comes out scaled by
// |H|^2 = 1 / (1 + (tan(pi f / fs) / tan(pi fc / fs))^4) (the bilinear transform's exact
// response, twice) and not shifted in time; cubic motion passes unchanged; the ends have
// no start-up transient; bad cut-offs are refused.
#include <QtTest>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "egoreach/core/metrics/position_filter.h"

using namespace egoreach;

class TestPositionFilter : public QObject {
  Q_OBJECT
 private slots:
  void sinusoids_follow_the_closed_form_response();
  void cubic_motion_passes_unchanged();
  void a_bump_keeps_its_time_and_symmetry();
  void zero_cutoff_is_the_identity();
  void bad_cutoffs_are_refused();
  void rule_text_states_the_filter();
};

namespace {

metrics::UniformTrajectory uniform(double rate_hz, int samples, auto position) {
  metrics::UniformTrajectory u;
  u.interval_s = 1.0 / rate_hz;
  for (int i = 0; i < samples; ++i)
    u.position_m.push_back(position(i * u.interval_s));
  return u;
}

}  // namespace

void TestPositionFilter::sinusoids_follow_the_closed_form_response() {
  for (const double rate : {90.0, 1000.0}) {
    for (const double cutoff : {2.0, 6.0, 10.0}) {
      const double wc = std::tan(std::numbers::pi * cutoff / rate);
      // Frequencies over the whole usable band, log-spaced.
      for (double f = 0.1; f < 0.44 * rate; f *= 1.37) {
        const double w = 2.0 * std::numbers::pi * f;
        // Long enough for 20 periods and 40 time constants of the filter.
        const int samples =
            static_cast<int>(rate * std::max(20.0 / f, 40.0 / cutoff)) + static_cast<int>(rate);
        const auto u = uniform(rate, samples, [&](double t) {
          return glm::dvec3(std::sin(w * t), 0.5 * std::cos(w * t), 0.0);
        });
        const auto out = metrics::low_pass_positions(u, {cutoff});
        QVERIFY(out.ok());
        const double ratio = std::tan(std::numbers::pi * f / rate) / wc;
        const double gain = 1.0 / (1.0 + std::pow(ratio, 4.0));
        // In the middle third (away from the ends), sample by sample: scaled, not shifted.
        double worst = 0.0;
        for (int i = samples / 3; i < 2 * samples / 3; ++i) {
          const double t = i / rate;
          worst = std::max(
              worst, std::abs(out.value()[static_cast<std::size_t>(i)].x - gain * std::sin(w * t)));
          worst = std::max(worst, std::abs(out.value()[static_cast<std::size_t>(i)].y -
                                           0.5 * gain * std::cos(w * t)));
        }
        QVERIFY2(worst < 1e-6, qPrintable(QString("rate %1 Hz, cut-off %2 Hz, f %3 Hz: error %4")
                                              .arg(rate)
                                              .arg(cutoff)
                                              .arg(f)
                                              .arg(worst)));
      }
    }
  }
}

void TestPositionFilter::cubic_motion_passes_unchanged() {
  // |H|^2 = 1 - O(f^4): polynomials up to degree 3 are reproduced away from the ends (the
  // point reflection continues a line exactly, not a cubic's curvature, which leaves a
  // small residue near the ends).
  const auto cubic = [](double t) {
    return glm::dvec3(0.1 + 0.3 * t - 0.2 * t * t + 0.05 * t * t * t, 0.2 * t, -0.1);
  };
  const auto u = uniform(90.0, 361, cubic);
  const auto out = metrics::low_pass_positions(u, {6.0});
  QVERIFY(out.ok());
  for (std::size_t i = 0; i < u.size(); ++i) {
    // The residue decays by e per 3.4 samples (the filter's time constant at 90 Hz).
    const double tolerance = (i < 75 || i + 75 >= u.size()) ? 2e-4 : 1e-9;
    QVERIFY2(
        glm::length(out.value()[i] - u.position_m[i]) < tolerance,
        qPrintable(
            QString("sample %1: %2").arg(i).arg(glm::length(out.value()[i] - u.position_m[i]))));
  }
  // A straight line at constant speed is reproduced at the ends as well: no start-up
  // transient.
  const auto line = uniform(90.0, 100, [](double t) { return glm::dvec3(0.5 * t, 0.0, 1.0); });
  const auto straight = metrics::low_pass_positions(line, {6.0});
  QVERIFY(straight.ok());
  for (std::size_t i = 0; i < line.size(); ++i)
    QVERIFY(glm::length(straight.value()[i] - line.position_m[i]) < 1e-12);
}

void TestPositionFilter::a_bump_keeps_its_time_and_symmetry() {
  // A Gaussian bump in position centred on a sample: the output is symmetric about the
  // same sample (zero phase), lower and wider.
  const double rate = 90.0, centre = 1.0;
  const auto u = uniform(rate, 181, [&](double t) {
    const double z = (t - centre) / 0.03;
    return glm::dvec3(std::exp(-z * z), 0.0, 0.0);
  });
  const auto out = metrics::low_pass_positions(u, {6.0});
  QVERIFY(out.ok());
  const std::size_t mid = 90;
  for (std::size_t k = 1; k < 60; ++k)
    QVERIFY(std::abs(out.value()[mid - k].x - out.value()[mid + k].x) < 1e-12);
  QVERIFY(out.value()[mid].x < 1.0 && out.value()[mid].x > out.value()[mid + 1].x);
}

void TestPositionFilter::zero_cutoff_is_the_identity() {
  const auto u = uniform(90.0, 50, [](double t) { return glm::dvec3(std::sin(40.0 * t)); });
  const auto out = metrics::low_pass_positions(u, {0.0});
  QVERIFY(out.ok());
  QVERIFY(out.value() == u.position_m);
}

void TestPositionFilter::bad_cutoffs_are_refused() {
  const auto u = uniform(90.0, 50, [](double t) { return glm::dvec3(t); });
  QVERIFY(!metrics::low_pass_positions(u, {-1.0}).ok());
  QVERIFY(!metrics::low_pass_positions(u, {std::nan("")}).ok());
  const auto near_nyquist = metrics::low_pass_positions(u, {40.5});
  QVERIFY(!near_nyquist.ok());
  QVERIFY2(QString::fromStdString(near_nyquist.error()).contains("90 Hz"),
           near_nyquist.error().c_str());
  QVERIFY(metrics::low_pass_positions(u, {40.4}).ok());
}

void TestPositionFilter::rule_text_states_the_filter() {
  QCOMPARE(QString::fromStdString(metrics::describe(metrics::PositionFilter{})),
           QString("zero-phase 2nd-order Butterworth low-pass at 6 Hz (forwards and backwards)"));
  QCOMPARE(QString::fromStdString(metrics::describe(metrics::PositionFilter{0.0})),
           QString("no filter: positions as tracked"));
}

QTEST_APPLESS_MAIN(TestPositionFilter)
#include "test_position_filter.moc"
