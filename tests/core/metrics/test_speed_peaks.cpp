// The speed-peak rule: bells counted, ripples not, on analytic profiles; and the prominence
// rule against a brute-force reference on random profiles over the whole range of shapes
// (the prominence written here as the smallest drop from the maximum to any higher sample
// or to either edge, over every pair of samples).
#include <QtTest>

#include <cmath>
#include <numbers>
#include <vector>

#include "analytic_profiles.h"
#include "egoreach/core/calibration/seeded_rng.h"
#include "egoreach/core/metrics/speed_peaks.h"

using namespace egoreach;
using egoreach::test::MinJerk;

class TestSpeedPeaks : public QObject {
  Q_OBJECT
 private slots:
  void counts_bells_not_ripples();
  void matches_brute_force_prominence();
  void reads_the_same_backwards();
  void rule_text_states_the_prominence();
};

namespace {

constexpr double kDt = 0.001;

std::vector<double> speed_of(const std::vector<MinJerk>& parts, double end, double ripple = 0.0) {
  std::vector<double> speed;
  for (double t = 0.0; t <= end + 1e-12; t += kDt) {
    double s = 0.0;
    for (const MinJerk& m : parts)
      s += m.speed(t);
    // Ripple: a fraction of the speed at 40 Hz, like tracker jitter on the bell.
    speed.push_back(s * (1.0 + ripple * std::sin(2.0 * std::numbers::pi * 40.0 * t)));
  }
  return speed;
}

std::size_t count(const std::vector<double>& speed, double prominence = 0.1) {
  return metrics::find_speed_peaks(speed, 0, speed.size() - 1, {prominence}).size();
}

// Brute force: sample i (lower neighbours on both sides, plateaus at their middle) is a
// peak when every way down from it, to a higher sample or to an edge, drops by at least
// the threshold.
std::vector<std::size_t> brute_force_peaks(const std::vector<double>& s, double fraction) {
  const double top = *std::max_element(s.begin(), s.end());
  std::vector<std::size_t> peaks;
  const std::size_t n = s.size();
  for (std::size_t i = 1; i + 1 < n; ++i) {
    std::size_t j = i;
    while (j + 1 < n && s[j + 1] == s[i])
      ++j;
    if (!(s[i - 1] < s[i]) || j + 1 >= n || !(s[j + 1] < s[i])) {
      i = j;
      continue;
    }
    double smallest_drop = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < n; ++k) {
      const bool higher = s[k] > s[i];
      const bool edge = k == 0 || k == n - 1;
      if (!higher && !edge)
        continue;
      const std::size_t a = std::min(k, i), b = std::max(k, j);
      const double low =
          *std::min_element(s.begin() + static_cast<long>(a), s.begin() + static_cast<long>(b) + 1);
      smallest_drop = std::min(smallest_drop, s[i] - low);
    }
    if (smallest_drop >= fraction * top)
      peaks.push_back(i + (j - i) / 2);
    i = j;
  }
  return peaks;
}

}  // namespace

void TestSpeedPeaks::counts_bells_not_ripples() {
  QCOMPARE(count(speed_of({{0.0, 0.8, 0.3}}, 0.8)), std::size_t{1});
  // 2 % ripple at 40 Hz on the bell: its wiggles are far below 10 % of the peak.
  QCOMPARE(count(speed_of({{0.0, 0.8, 0.3}}, 0.8, 0.02)), std::size_t{1});
  // Three separate bells with pauses between them (peaks 100 %, 50 % and 31 % of the top).
  QCOMPARE(count(speed_of({{0.0, 0.5, 0.2}, {0.6, 0.5, 0.1}, {1.2, 0.4, 0.05}}, 1.6)),
           std::size_t{3});
  // Overlapping: a correction (own peak 0.6 m/s) starts at 70 % of the primary (peak
  // 0.70 m/s at 0.4 s): the sum dips to 0.45 m/s before the correction's maximum (0.60 m/s
  // at 0.81 s), a prominence of 0.15 m/s, 22 % of the top: two peaks.
  const auto overlap = speed_of({{0.0, 0.8, 0.3}, {0.56, 0.5, 0.16}}, 1.1);
  QCOMPARE(count(overlap), std::size_t{2});
  // A second submovement early in the first merges into one bell (no dip at all).
  QCOMPARE(count(speed_of({{0.0, 0.8, 0.3}, {0.1, 0.6, 0.05}}, 0.8)), std::size_t{1});
  // A bump after the reach at 5 % of its peak, after a full stop: below 10 %, no peak.
  QCOMPARE(count(speed_of({{0.0, 0.8, 0.3}, {1.0, 0.8, 0.012}}, 1.8)), std::size_t{1});
  // ... and counted with a 3.5 % rule.
  QCOMPARE(count(speed_of({{0.0, 0.8, 0.3}, {1.0, 0.8, 0.012}}, 1.8), 0.035), std::size_t{2});
  // A window edge is never a peak: the falling half of a bell alone has none.
  const auto bell = speed_of({{0.0, 0.8, 0.3}}, 0.8);
  const std::vector<double> falling(bell.begin() + 400, bell.end());
  QCOMPARE(count(falling), std::size_t{0});
}

void TestSpeedPeaks::matches_brute_force_prominence() {
  // Random profiles: sums of 1 to 6 bells of random width, height and position, plus
  // uniform jitter of 0 to 20 % of the top and flat stretches (plateaus, full stops).
  calibration::SeededRng rng(11);
  int with_several = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 20 + static_cast<int>(rng.index(300));
    std::vector<double> s(static_cast<std::size_t>(n), 0.0);
    const int bells = 1 + static_cast<int>(rng.index(6));
    for (int b = 0; b < bells; ++b) {
      const double centre = rng.uniform(0.0, n), width = rng.uniform(2.0, n / 3.0 + 3.0);
      const double height = rng.uniform(0.05, 1.0);
      for (int i = 0; i < n; ++i) {
        const double u = (i - centre) / width;
        s[static_cast<std::size_t>(i)] += height * std::exp(-u * u);
      }
    }
    const double jitter = rng.uniform(0.0, 0.2);
    for (double& v : s)
      v += jitter * rng.uniform01();
    if (rng.index(3) == 0) {  // quantised speeds: plateaus of equal samples
      for (double& v : s)
        v = std::round(v * 20.0) / 20.0;
    }
    const double fraction = rng.uniform(0.02, 0.5);
    const auto expected = brute_force_peaks(s, fraction);
    const auto got = metrics::find_speed_peaks(s, 0, s.size() - 1, {fraction});
    QVERIFY2(got == expected, qPrintable(QString("profile %1: %2 peaks, brute force %3")
                                             .arg(trial)
                                             .arg(got.size())
                                             .arg(expected.size())));
    with_several += expected.size() > 1 ? 1 : 0;
  }
  QVERIFY(with_several > 100);  // the profiles exercise the rule, not only single bells
}

void TestSpeedPeaks::reads_the_same_backwards() {
  const auto s = speed_of({{0.0, 0.6, 0.1}, {0.9, 0.4, 0.25}, {1.2, 0.5, 0.05}}, 1.8, 0.01);
  const std::vector<double> reversed(s.rbegin(), s.rend());
  const auto forwards = metrics::find_speed_peaks(s, 0, s.size() - 1, {});
  const auto backwards = metrics::find_speed_peaks(reversed, 0, s.size() - 1, {});
  QCOMPARE(forwards.size(), backwards.size());
  for (std::size_t i = 0; i < forwards.size(); ++i)
    QCOMPARE(forwards[i], s.size() - 1 - backwards[backwards.size() - 1 - i]);
}

void TestSpeedPeaks::rule_text_states_the_prominence() {
  QCOMPARE(QString::fromStdString(metrics::describe(metrics::SpeedPeakRule{})),
           QString("local speed maxima with a prominence >= 10% of peak speed"));
}

QTEST_APPLESS_MAIN(TestSpeedPeaks)
#include "test_speed_peaks.moc"
