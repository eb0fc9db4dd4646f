// Per-reach kinematic metrics on analytic trajectories: peak speed 1.875 D/T of a
// minimum-jerk reach, movement time and reaction time from the 5 % onset rule's closed form,
// path length ratio of known paths, end-point and initial direction errors, trunk
// displacement, tracking dropouts (bridged and refused), and bad input.
#include <QtTest>

#include <cmath>
#include <numbers>

#include "analytic_profiles.h"
#include "egoreach/core/metrics/reach_metrics.h"

using namespace egoreach;
using egoreach::test::MinJerk;

class TestReachMetrics : public QObject {
  Q_OBJECT
 private slots:
  void minimum_jerk_peak_speed_and_timing();
  void path_length_ratio_of_semicircle_and_corner();
  void residual_motion_at_the_start_is_not_the_reach();
  void target_errors_and_trunk_displacement();
  void dropouts_are_bridged_and_counted();
  void long_gap_is_refused_with_its_times();
  void bad_input_is_an_error();
  void rule_is_stored_with_the_result();
};

namespace {
constexpr double kDt = 0.001;
// u0 of the 5 % rule: 16 u^2 (1 - u)^2 = 0.05 (speed / peak of a minimum-jerk reach).
const double kU0 = (1.0 - std::sqrt(1.0 - std::sqrt(0.05))) / 2.0;
}  // namespace

void TestReachMetrics::minimum_jerk_peak_speed_and_timing() {
  for (const auto& [D, T] : {std::pair{0.3, 0.8}, std::pair{0.45, 1.2}, std::pair{0.1, 0.5}}) {
    const double start = 0.4;
    const auto trajectory = test::sample({MinJerk{start, T, D}}, 0.0, start + T + 0.3, kDt);
    metrics::ReachContext context;
    context.go_time_s = 0.1;
    const auto m = metrics::compute_reach_metrics(trajectory, context);
    QVERIFY2(m.ok(), m.ok() ? "" : m.error().c_str());
    // Peak at u = 1/2: v = D/T * 30 / 16 = 1.875 D/T (sampled at the exact midpoint here up to
    // a sample; central differences of a quintic are exact to O(dt^2)).
    QVERIFY(std::abs(m.value().peak_speed_m_per_s - 1.875 * D / T) < 1e-4 * D / T);
    // Onset at start + u0 T, offset at start + (1 - u0) T, to one sample.
    QVERIFY(std::abs(m.value().onset_time_s - (start + kU0 * T)) <= 1.01 * kDt);
    QVERIFY(std::abs(m.value().offset_time_s - (start + (1.0 - kU0) * T)) <= 1.01 * kDt);
    QVERIFY(std::abs(m.value().movement_time_s - T * (1.0 - 2.0 * kU0)) <= 2.01 * kDt);
    QVERIFY(m.value().reaction_time_s.has_value());
    QVERIFY(std::abs(*m.value().reaction_time_s - (start + kU0 * T - 0.1)) <= 1.01 * kDt);
    QCOMPARE(m.value().speed_peaks, 1);
    QVERIFY(std::abs(m.value().path_length_ratio - 1.0) < 1e-9);
    QVERIFY(!m.value().end_point_error_m.has_value());
    QVERIFY(!m.value().trunk_displacement_m.has_value());
  }
}

void TestReachMetrics::path_length_ratio_of_semicircle_and_corner() {
  // A semicircle of radius R traversed with a minimum-jerk arc length: path pi R, chord 2 R.
  const double R = 0.2;
  metrics::Trajectory arc;
  const MinJerk s{0.0, 1.0, std::numbers::pi};  // angle from 0 to pi
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * kDt;
    const double a = s.position(t);
    arc.push_back({t, {R * (1.0 - std::cos(a)), R * std::sin(a), 0.0}});
  }
  metrics::MetricsOptions whole;
  whole.movement.speed_threshold_fraction = 0.0;  // the whole trajectory is the reach
  const auto m = metrics::compute_reach_metrics(arc, {}, whole);
  QVERIFY(m.ok());
  QVERIFY(std::abs(m.value().path_length_ratio - std::numbers::pi / 2.0) < 1e-4);
  QVERIFY(std::abs(m.value().path_length_m - std::numbers::pi * R) < 1e-4);

  // Two straight legs at a right angle, 0.4 m then 0.3 m in 0.6 s each, with a pause
  // between them: the offset rule (last sample above threshold) keeps the second leg.
  const auto corner = test::sample(
      {MinJerk{0.2, 0.6, 0.4, {1, 0, 0}}, MinJerk{1.0, 0.6, 0.3, {0, 0, 1}}}, 0.0, 2.0, kDt);
  const auto c = metrics::compute_reach_metrics(corner, {});
  QVERIFY(c.ok());
  // The window trims both legs' ends: the onset at u0 of leg 1 (it holds the peak,
  // 1.875 x 0.4 / 0.6 = 1.25 m/s); the offset where leg 2 (peak 0.9375 m/s) falls to 5 % of
  // 1.25 m/s, i.e. to 1/15 of its own peak: 16 u^2 (1 - u)^2 = 1/15 at u = 1 - u2. Path and
  // chord from the closed form x(u) = 10u^3 - 15u^4 + 6u^5.
  const auto x = [](double u) { return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u); };
  const double u2 = (1.0 - std::sqrt(1.0 - std::sqrt(1.0 / 15.0))) / 2.0;
  const double leg1 = 0.4 * (1.0 - x(kU0)), leg2 = 0.3 * x(1.0 - u2);
  QVERIFY(std::abs(c.value().path_length_ratio - (leg1 + leg2) / std::hypot(leg1, leg2)) < 1e-3);
  QCOMPARE(c.value().speed_peaks, 2);
}

void TestReachMetrics::residual_motion_at_the_start_is_not_the_reach() {
  // The window opens while the hand still settles from the previous movement (the tail of
  // a 5 cm submovement ending at 0.15 s, at ~20 % of the reach's peak speed), then the reach
  // (D = 0.3 m, T = 0.8 s) starts at 0.4 s after the target appeared at 0.
  const MinJerk settle{-0.25, 0.4, 0.05};
  const MinJerk reach{0.4, 0.8, 0.3};
  auto trajectory = test::sample({settle, reach}, 0.0, 1.5, kDt);
  metrics::ReachContext context;
  context.go_time_s = 0.0;
  const auto m = metrics::compute_reach_metrics(trajectory, context);
  QVERIFY(m.ok());
  QVERIFY(settle.speed(0.0) > 0.05 * 1.875 * 0.3 / 0.8);  // the tail is above the threshold
  QVERIFY(std::abs(*m.value().reaction_time_s - (0.4 + kU0 * 0.8)) <= 1.01 * kDt);
  QVERIFY(std::abs(m.value().movement_time_s - 0.8 * (1.0 - 2.0 * kU0)) <= 2.01 * kDt);
}

void TestReachMetrics::target_errors_and_trunk_displacement() {
  // Reach of D = 0.3 m along +x; the target is 0.3 m away at 0.1 rad from +x (in the x-y
  // plane), so the hand's initial direction (straight along x) is off by 0.1 rad.
  const double D = 0.3, T = 0.8, start = 0.3;
  const auto hand = test::sample({MinJerk{start, T, D}}, 0.0, 1.5, kDt);
  const glm::dvec3 target(D * std::cos(0.1), D * std::sin(0.1), 0.0);
  // The trunk leans 4 cm forward (-z) during the reach and comes back 1 cm after it ended.
  const auto trunk =
      test::sample({MinJerk{0.4, 0.4, 0.04, {0, 0, -1}}, MinJerk{1.3, 0.1, 0.01, {0, 0, 1}}}, 0.0,
                   1.5, 0.01, {0.0, 0.5, 0.0});
  metrics::ReachContext context;
  context.target_pos_m = target;
  context.trunk = trunk;
  const auto m = metrics::compute_reach_metrics(hand, context);
  QVERIFY(m.ok());
  // The angle is seen from the onset position (D x(u0), 0, 0), x(u) = 10u^3 - 15u^4 + 6u^5.
  const auto x = [](double u) { return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u); };
  const double seen = std::atan2(target.y, target.x - D * x(kU0));
  QVERIFY2(std::abs(*m.value().initial_direction_error_rad - seen) < 1e-5,
           qPrintable(QString::number(*m.value().initial_direction_error_rad, 'g', 17)));
  // The offset sample is at u = 1 - u0 (to a sample): the hand is at D x(1 - u0) on x.
  const glm::dvec3 end(D * x(1.0 - kU0), 0.0, 0.0);
  QVERIFY(std::abs(*m.value().end_point_error_m - glm::distance(end, target)) < 2e-4);
  // Onset at 0.3 + 0.0594 * 0.8 = 0.348 s, before the lean starts; offset at 1.05 s, after it
  // ended: the full 4 cm.
  QVERIFY(std::abs(*m.value().trunk_displacement_m - 0.04) < 1e-9);
}

void TestReachMetrics::dropouts_are_bridged_and_counted() {
  const double D = 0.3, T = 0.8, start = 0.3;
  const auto clean = test::sample({MinJerk{start, T, D}}, 0.0, 1.5, kDt);
  metrics::Trajectory holed;
  int removed = 0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < clean.size(); ++i) {
    metrics::TrajectorySample s = clean[i];
    if (i % 50 == 7) {
      s.position_m.y = nan;  // an isolated lost frame
      ++removed;
    } else if (s.time_s > 0.40 && s.time_s < 0.43) {
      continue;  // a 31 ms gap early in the reach, samples missing entirely
    }
    holed.push_back(s);
    if (i == 600) {
      holed.push_back(clean[i - 1]);  // an out-of-order repeat from the tracker
      ++removed;
    }
  }
  const auto a = metrics::compute_reach_metrics(clean, {});
  const auto b = metrics::compute_reach_metrics(holed, {});
  QVERIFY(a.ok());
  QVERIFY2(b.ok(), b.ok() ? "" : b.error().c_str());
  QCOMPARE(b.value().dropped_samples, removed);
  QCOMPARE(a.value().dropped_samples, 0);
  QVERIFY(std::abs(b.value().longest_gap_s - 0.031) < 1.5e-3);
  QVERIFY(std::abs(b.value().peak_speed_m_per_s - a.value().peak_speed_m_per_s) < 1e-3);
  QVERIFY(std::abs(b.value().movement_time_s - a.value().movement_time_s) <= 2.01 * kDt);
  QVERIFY(std::abs(b.value().path_length_ratio - 1.0) < 1e-6);
  QCOMPARE(b.value().speed_peaks, 1);
}

void TestReachMetrics::long_gap_is_refused_with_its_times() {
  auto trajectory = test::sample({MinJerk{0.3, 0.8, 0.3}}, 0.0, 1.5, kDt);
  std::erase_if(trajectory, [](const auto& s) { return s.time_s > 0.5 && s.time_s < 0.7; });
  const auto m = metrics::compute_reach_metrics(trajectory, {});
  QVERIFY(!m.ok());
  QVERIFY2(QString::fromStdString(m.error()).contains("gap"), m.error().c_str());
  QVERIFY2(QString::fromStdString(m.error()).contains("0.5"), m.error().c_str());
  // A looser rule bridges it.
  metrics::MetricsOptions loose;
  loose.dropouts.max_gap_s = 0.25;
  QVERIFY(metrics::compute_reach_metrics(trajectory, {}, loose).ok());
}

void TestReachMetrics::bad_input_is_an_error() {
  QVERIFY(!metrics::compute_reach_metrics(metrics::Trajectory{}, {}).ok());
  metrics::Trajectory still;
  for (int i = 0; i < 100; ++i)
    still.push_back({i * kDt, {0.1, 0.2, 0.3}});
  const auto m = metrics::compute_reach_metrics(still, {});
  QVERIFY(!m.ok());
  QVERIFY2(QString::fromStdString(m.error()).contains("no movement"), m.error().c_str());
  // A round trip back to its start has no straight path.
  const auto there_and_back = test::sample(
      {MinJerk{0.0, 0.5, 0.2, {1, 0, 0}}, MinJerk{0.5, 0.5, 0.2, {-1, 0, 0}}}, 0.0, 1.0, kDt);
  metrics::MetricsOptions whole;
  whole.movement.speed_threshold_fraction = 0.0;
  QVERIFY(!metrics::compute_reach_metrics(there_and_back, {}, whole).ok());
  whole.movement.speed_threshold_fraction = 1.5;
  QVERIFY(
      !metrics::compute_reach_metrics(test::sample({MinJerk{}}, 0.0, 1.0, kDt), {}, whole).ok());
}

void TestReachMetrics::rule_is_stored_with_the_result() {
  metrics::MetricsOptions options;
  options.movement.speed_threshold_fraction = 0.1;
  options.sparc.cutoff_hz = 8.0;
  const auto m = metrics::compute_reach_metrics(
      test::sample({MinJerk{0.2, 0.8, 0.3}}, 0.0, 1.2, kDt), {}, options);
  QVERIFY(m.ok());
  QCOMPARE(m.value().options.movement.speed_threshold_fraction, 0.1);
  QCOMPARE(m.value().options.sparc.cutoff_hz, 8.0);
  QCOMPARE(
      QString::fromStdString(metrics::describe(m.value().options.movement)),
      QString("speed >= 10% of peak speed: onset = start of the rise to the peak, offset = last "
              "such sample"));
  // u at 10 %: 16 u^2 (1 - u)^2 = 0.1.
  const double u = (1.0 - std::sqrt(1.0 - std::sqrt(0.1))) / 2.0;
  QVERIFY(std::abs(m.value().movement_time_s - 0.8 * (1.0 - 2.0 * u)) <= 2.01 * kDt);
}

QTEST_APPLESS_MAIN(TestReachMetrics)
#include "test_reach_metrics.moc"
