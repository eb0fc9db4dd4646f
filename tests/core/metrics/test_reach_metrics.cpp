// Per-reach kinematic metrics on analytic trajectories: peak speed 1.875 D/T of a
// minimum-jerk reach, movement time and reaction time from the 5 % onset rule's closed form,
// path length ratio of known paths, end-point and initial direction errors, trunk
// displacement, tracking dropouts (bridged and refused), and bad input. Every submovement
// belongs to the reach whatever their order, three separate ones give three peaks and the
// SPARC of the whole reach, and tracking noise (0.3 and 1 mm at 90 Hz, 100 seeded random
// reaches) leaves the peak count and the movement time as they were without it.
#include <QtTest>

#include <cmath>
#include <numbers>

#include "analytic_profiles.h"
#include "egoreach/core/calibration/seeded_rng.h"
#include "egoreach/core/metrics/reach_metrics.h"
#include "egoreach/core/metrics/smoothness.h"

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
  void submovement_order_does_not_change_the_metrics();
  void three_submovements_separated_by_stops();
  void tracking_noise_leaves_peaks_and_movement_time();
};

namespace {
constexpr double kDt = 0.001;
constexpr double kTrackingDt = 1.0 / 90.0;  // a headset's tracking rate
// u0 of the 5 % rule: 16 u^2 (1 - u)^2 = 0.05 (speed / peak of a minimum-jerk reach).
const double kU0 = test::rise_to_fraction(0.05);

// The closed forms below are of the unfiltered reach: checked exactly with the position
// filter off, and with it on (the default) to within what the filter changes. Its response
// 1 - (f / fc)^4 lowers a minimum-jerk peak by 384 / (2 pi fc T)^4 (the 4th derivative of
// the speed, 720 D / T^5, over the peak 1.875 D / T, times (1 / (2 pi fc))^4) and rounds the
// start and end of the motion, moving the 5 % crossings out by up to 1.5 % of T (6.7 ms of
// 0.5 s at 6 Hz).
metrics::MetricsOptions unfiltered() {
  metrics::MetricsOptions options;
  options.filter.cutoff_hz = 0.0;
  return options;
}

double filtered_peak(double D, double T) {
  const double fc = metrics::PositionFilter{}.cutoff_hz;
  return 1.875 * D / T * (1.0 - 384.0 / std::pow(2.0 * std::numbers::pi * fc * T, 4.0));
}

double peak_speed(const MinJerk& m) {
  return 1.875 * m.distance_m / m.duration_s;
}

glm::dvec3 random_direction(calibration::SeededRng& rng) {
  while (true) {
    const glm::dvec3 v(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
    const double length = glm::length(v);
    if (length > 0.2 && length <= 1.0)
      return v / length;
  }
}

// A stroke patient's reach as the simulated patient makes them: a primary submovement of
// 0.15-0.45 m in 0.6-1.4 s in a random direction, then 0 to 2 corrections of 3-12 cm in
// 0.3-0.6 s, each starting between 0.2 s before the previous one ends (overlapping) and
// 0.4 s after it (after a full stop), with rest before and after.
struct RandomReach {
  std::vector<MinJerk> parts;
  double end_s = 0.0;
};

RandomReach random_reach(calibration::SeededRng& rng) {
  RandomReach reach;
  const MinJerk primary{rng.uniform(0.3, 0.6), rng.uniform(0.6, 1.4), rng.uniform(0.15, 0.45),
                        random_direction(rng)};
  reach.parts.push_back(primary);
  double end = primary.start_s + primary.duration_s;
  const auto corrections = rng.index(3);
  for (std::size_t c = 0; c < corrections; ++c) {
    MinJerk correction;
    correction.duration_s = rng.uniform(0.3, 0.6);
    correction.distance_m = rng.uniform(0.03, 0.12);
    correction.direction = random_direction(rng);
    correction.start_s = end + rng.uniform(-0.2, 0.4);
    reach.parts.push_back(correction);
    end = std::max(end, correction.start_s + correction.duration_s);
  }
  reach.end_s = end + rng.uniform(0.4, 0.7);
  return reach;
}

// Standard normal draws (Box-Muller on the seeded uniform source).
double gaussian(calibration::SeededRng& rng) {
  const double u1 = 1.0 - rng.uniform01(), u2 = rng.uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace

void TestReachMetrics::minimum_jerk_peak_speed_and_timing() {
  for (const auto& [D, T] : {std::pair{0.3, 0.8}, std::pair{0.45, 1.2}, std::pair{0.1, 0.5}}) {
    const double start = 0.4;
    const auto trajectory = test::sample({MinJerk{start, T, D}}, 0.0, start + T + 0.3, kDt);
    metrics::ReachContext context;
    context.go_time_s = 0.1;
    for (const bool filtered : {false, true}) {
      const auto m = metrics::compute_reach_metrics(
          trajectory, context, filtered ? metrics::MetricsOptions{} : unfiltered());
      QVERIFY2(m.ok(), m.ok() ? "" : m.error().c_str());
      // Peak at u = 1/2: v = D/T * 30 / 16 = 1.875 D/T (sampled at the exact midpoint here up
      // to a sample; central differences of a quintic are exact to O(dt^2)).
      const double peak = filtered ? filtered_peak(D, T) : 1.875 * D / T;
      QVERIFY2(std::abs(m.value().peak_speed_m_per_s - peak) < (filtered ? 2e-4 : 1e-4) * D / T,
               qPrintable(QString("%1 vs %2").arg(m.value().peak_speed_m_per_s).arg(peak)));
      // Onset at start + u0 T, offset at start + (1 - u0) T, to one sample.
      const double tolerance = filtered ? 0.015 * T : 1.01 * kDt;
      QVERIFY(std::abs(m.value().onset_time_s - (start + kU0 * T)) <= tolerance);
      QVERIFY(std::abs(m.value().offset_time_s - (start + (1.0 - kU0) * T)) <= tolerance);
      QVERIFY(std::abs(m.value().movement_time_s - T * (1.0 - 2.0 * kU0)) <= 2.0 * tolerance);
      QVERIFY(m.value().reaction_time_s.has_value());
      QVERIFY(std::abs(*m.value().reaction_time_s - (start + kU0 * T - 0.1)) <= tolerance);
      QCOMPARE(m.value().speed_peaks, 1);
      QVERIFY(std::abs(m.value().path_length_ratio - 1.0) < 1e-9);
      QVERIFY(!m.value().end_point_error_m.has_value());
      QVERIFY(!m.value().trunk_displacement_m.has_value());
    }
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
  metrics::MetricsOptions whole = unfiltered();
  whole.movement.speed_threshold_fraction = 0.0;  // the whole trajectory is the reach
  const auto m = metrics::compute_reach_metrics(arc, {}, whole);
  QVERIFY(m.ok());
  QVERIFY(std::abs(m.value().path_length_ratio - std::numbers::pi / 2.0) < 1e-4);
  QVERIFY(std::abs(m.value().path_length_m - std::numbers::pi * R) < 1e-4);
  // Filtered, the arc's curvature is smoothed a little (|H|^2 = 1 - (f / 6 Hz)^4 of a motion
  // mostly below 1 Hz): 0.1 %.
  whole.filter = {};
  const auto f = metrics::compute_reach_metrics(arc, {}, whole);
  QVERIFY(f.ok());
  QVERIFY(std::abs(f.value().path_length_ratio / (std::numbers::pi / 2.0) - 1.0) < 1e-3);

  // Two straight legs at a right angle, 0.4 m then 0.3 m in 0.6 s each, with a pause
  // between them: the offset rule (last sample above threshold) keeps the second leg.
  const auto corner = test::sample(
      {MinJerk{0.2, 0.6, 0.4, {1, 0, 0}}, MinJerk{1.0, 0.6, 0.3, {0, 0, 1}}}, 0.0, 2.0, kDt);
  const auto c = metrics::compute_reach_metrics(corner, {}, unfiltered());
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
  const auto filtered = metrics::compute_reach_metrics(corner, {});
  QVERIFY(filtered.ok());
  QVERIFY2(std::abs(filtered.value().path_length_ratio / c.value().path_length_ratio - 1.0) < 1e-2,
           qPrintable(QString("%1 vs %2")
                          .arg(filtered.value().path_length_ratio)
                          .arg(c.value().path_length_ratio)));
  QCOMPARE(filtered.value().speed_peaks, 2);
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
  QVERIFY(settle.speed(0.0) > 0.05 * 1.875 * 0.3 / 0.8);  // the tail is above the threshold
  for (const bool filtered : {false, true}) {
    const auto m = metrics::compute_reach_metrics(
        trajectory, context, filtered ? metrics::MetricsOptions{} : unfiltered());
    QVERIFY(m.ok());
    const double tolerance = filtered ? 0.015 * 0.8 : 1.01 * kDt;
    QVERIFY(std::abs(*m.value().reaction_time_s - (0.4 + kU0 * 0.8)) <= tolerance);
    QVERIFY(std::abs(m.value().movement_time_s - 0.8 * (1.0 - 2.0 * kU0)) <= 2.0 * tolerance);
  }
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
  const auto m = metrics::compute_reach_metrics(hand, context, unfiltered());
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
  // Filtered: the onset a few ms earlier, the direction seen from there within 0.5 mrad, the
  // end point within 0.5 mm.
  const auto f = metrics::compute_reach_metrics(hand, context);
  QVERIFY(f.ok());
  QVERIFY(std::abs(*f.value().initial_direction_error_rad - seen) < 5e-4);
  QVERIFY(std::abs(*f.value().end_point_error_m - *m.value().end_point_error_m) < 5e-4);
  QVERIFY(std::abs(*f.value().trunk_displacement_m - 0.04) < 1e-9);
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
  QVERIFY(QString::fromStdString(metrics::describe(m.value().options.movement))
              .startsWith("speed of the filtered positions >= 10% of peak speed for at least "
                          "0.1 s"));
  QCOMPARE(m.value().options.filter.cutoff_hz, 6.0);
  // u at 10 %: 16 u^2 (1 - u)^2 = 0.1.
  const double u = (1.0 - std::sqrt(1.0 - std::sqrt(0.1))) / 2.0;
  QVERIFY(std::abs(m.value().movement_time_s - 0.8 * (1.0 - 2.0 * u)) <= 2.01 * kDt);
}

void TestReachMetrics::submovement_order_does_not_change_the_metrics() {
  // A slow primary movement (0.1 m in 1 s), a 0.4 s stop, a faster correction (0.2 m in
  // 0.5 s), all along +x at 90 Hz; and the same two in the other order. The threshold is
  // 5 % of the correction's peak (0.75 m/s), 20 % of the slow movement's (0.19 m/s).
  const MinJerk slow{0.3, 1.0, 0.1}, fast{1.7, 0.5, 0.2};
  const MinJerk fast_first{0.3, 0.5, 0.2}, slow_second{1.2, 1.0, 0.1};
  metrics::ReachContext context;
  context.go_time_s = 0.0;
  const auto a =
      metrics::compute_reach_metrics(test::sample({slow, fast}, 0.0, 2.5, kTrackingDt), context);
  const auto b = metrics::compute_reach_metrics(
      test::sample({fast_first, slow_second}, 0.0, 2.5, kTrackingDt), context);
  QVERIFY2(a.ok() && b.ok(), a.ok() ? "" : a.error().c_str());
  const metrics::ReachMetrics& x = a.value();
  const metrics::ReachMetrics& y = b.value();
  // Both submovements are in the reach, in either order.
  QCOMPARE(x.speed_peaks, 2);
  QCOMPARE(y.speed_peaks, 2);
  // The onset is where the first submovement crosses the threshold, to a sample or two of
  // the closed form (the filter rounds the start of the motion): 0.43 s, not the rise to the
  // fastest peak at 1.73 s.
  const double threshold = 0.05 * peak_speed(fast);
  const double slow_onset = slow.start_s + test::rise_to_fraction(threshold / peak_speed(slow));
  QVERIFY2(
      std::abs(*x.reaction_time_s - slow_onset) <= 2.01 * kTrackingDt,
      qPrintable(
          QString("reaction time %1 s, expected %2 s").arg(*x.reaction_time_s).arg(slow_onset)));
  const double fast_onset = fast_first.start_s + kU0 * fast_first.duration_s;
  QVERIFY(std::abs(*y.reaction_time_s - fast_onset) <= 2.01 * kTrackingDt);
  // The reach from the first crossing to the last: both orders last as long.
  const double expected_time = (1.0 - kU0) * fast.duration_s + fast.start_s - slow_onset;
  QVERIFY(std::abs(x.movement_time_s - expected_time) <= 2.01 * kTrackingDt);
  // The second reach is the first played backwards: the same metrics, to rounding.
  QVERIFY(std::abs(x.movement_time_s - y.movement_time_s) < 1e-9);
  QVERIFY(std::abs(x.peak_speed_m_per_s - y.peak_speed_m_per_s) < 1e-9);
  QVERIFY(std::abs(x.path_length_m - y.path_length_m) < 1e-9);
  QVERIFY(std::abs(x.path_length_ratio - y.path_length_ratio) < 1e-9);
  QVERIFY2(std::abs(x.sparc - y.sparc) < 1e-6,
           qPrintable(QString("%1 %2").arg(x.sparc).arg(y.sparc)));
  QVERIFY2(std::abs(x.ldlj - y.ldlj) < 1e-6, qPrintable(QString("%1 %2").arg(x.ldlj).arg(y.ldlj)));
  // Two submovements are less smooth than the correction alone.
  const auto alone =
      metrics::compute_reach_metrics(test::sample({fast}, 0.0, 2.5, kTrackingDt), context);
  QVERIFY(alone.ok());
  QVERIFY(x.sparc < alone.value().sparc - 0.3);
}

void TestReachMetrics::three_submovements_separated_by_stops() {
  // Three submovements (0.25, 0.1, 0.05 m) with full stops of 0.3 s between them, at
  // 90 Hz: three peaks, and the SPARC of the whole reach, from the first submovement's
  // crossing of 5 % of the peak speed to the last one's, against the quadrature reference
  // of the analytic speed over the same interval.
  const MinJerk first{0.3, 0.7, 0.25}, second{1.3, 0.5, 0.1}, third{2.1, 0.4, 0.05};
  const auto m = metrics::compute_reach_metrics(
      test::sample({first, second, third}, 0.0, 2.9, kTrackingDt), {});
  QVERIFY2(m.ok(), m.ok() ? "" : m.error().c_str());
  QCOMPARE(m.value().speed_peaks, 3);
  const double threshold = 0.05 * peak_speed(first);
  const double onset = first.start_s + kU0 * first.duration_s;
  const double offset =
      third.start_s +
      (1.0 - test::rise_to_fraction(threshold / peak_speed(third))) * third.duration_s;
  QVERIFY(std::abs(m.value().onset_time_s - onset) <= 2.01 * kTrackingDt);
  QVERIFY(std::abs(m.value().offset_time_s - offset) <= 2.01 * kTrackingDt);
  const auto speed = [&](double t) { return first.speed(t) + second.speed(t) + third.speed(t); };
  const double expected = test::reference_sparc(speed, onset, offset);
  QVERIFY2(std::abs(m.value().sparc - expected) < 0.03,
           qPrintable(QString("sparc %1, reference %2").arg(m.value().sparc).arg(expected)));
  // Far from the first submovement's own SPARC (-1.41 against -2.41).
  const double single = test::reference_sparc([&](double t) { return first.speed(t); },
                                              first.start_s, first.start_s + first.duration_s);
  QVERIFY(m.value().sparc < single - 0.8);
}

void TestReachMetrics::tracking_noise_leaves_peaks_and_movement_time() {
  // 100 seeded random reaches at 90 Hz, each also with Gaussian noise of 0.3 mm and of
  // 1 mm on every coordinate (independent per sample). Tolerances: the peak count equal to
  // the noise-free one in at least 99 of 100 reaches at both levels; the movement time
  // within 2 samples (22 ms) in at least 99 at 0.3 mm; at 1 mm, where the noise lifts the
  // speed at the slow ends of a reach near its 5 % threshold, within 2 samples in at least
  // 85 and within 7 % in at least 99 (measured: 91, and the worst 6 samples, 6.1 %).
  calibration::SeededRng rng(7);
  int peaks_equal[2] = {0, 0}, time_equal[2] = {0, 0}, within_2_samples[2] = {0, 0};
  int several_peaks = 0;
  double worst_samples[2] = {0.0, 0.0}, worst_fraction[2] = {0.0, 0.0};
  std::vector<double> ldlj_change[2];
  const double sigma_m[2] = {0.0003, 0.001};
  for (int k = 0; k < 100; ++k) {
    const RandomReach reach = random_reach(rng);
    const auto clean = test::sample(reach.parts, 0.0, reach.end_s, kTrackingDt);
    const auto reference = metrics::compute_reach_metrics(clean, {});
    QVERIFY2(reference.ok(), reference.ok() ? "" : reference.error().c_str());
    several_peaks += reference.value().speed_peaks > 1 ? 1 : 0;
    for (int level = 0; level < 2; ++level) {
      auto noisy = clean;
      for (metrics::TrajectorySample& sample : noisy)
        sample.position_m +=
            sigma_m[level] * glm::dvec3(gaussian(rng), gaussian(rng), gaussian(rng));
      const auto m = metrics::compute_reach_metrics(noisy, {});
      QVERIFY2(m.ok(), m.ok() ? "" : m.error().c_str());
      peaks_equal[level] += m.value().speed_peaks == reference.value().speed_peaks ? 1 : 0;
      const double difference =
          std::abs(m.value().movement_time_s - reference.value().movement_time_s);
      const bool close = level == 0 ? difference <= 2.01 * kTrackingDt
                                    : difference <= 0.07 * reference.value().movement_time_s;
      time_equal[level] += close ? 1 : 0;
      within_2_samples[level] += difference <= 2.01 * kTrackingDt ? 1 : 0;
      worst_samples[level] = std::max(worst_samples[level], difference / kTrackingDt);
      worst_fraction[level] =
          std::max(worst_fraction[level], difference / reference.value().movement_time_s);
      ldlj_change[level].push_back(std::abs(m.value().ldlj - reference.value().ldlj));
    }
  }
  QVERIFY(several_peaks > 50);  // the reaches have corrections, not only single bells
  for (int level = 0; level < 2; ++level) {
    const QString what = QString("noise %1 mm").arg(sigma_m[level] * 1000.0);
    std::sort(ldlj_change[level].begin(), ldlj_change[level].end());
    qInfo(
        "%s: peaks equal %d/100, movement time within 2 samples %d/100 (worst %.0f samples, "
        "%.1f %%), LDLJ change median %.2f, 90th percentile %.2f",
        qPrintable(what), peaks_equal[level], within_2_samples[level], worst_samples[level],
        100.0 * worst_fraction[level], ldlj_change[level][50], ldlj_change[level][90]);
    QVERIFY2(
        peaks_equal[level] >= 99,
        qPrintable(what + QString(": peak count equal in %1 reaches").arg(peaks_equal[level])));
    QVERIFY2(time_equal[level] >= 99,
             qPrintable(what + QString(": movement time close in %1").arg(time_equal[level])));
    QVERIFY2(within_2_samples[level] >= 85, qPrintable(what));
  }
}

QTEST_APPLESS_MAIN(TestReachMetrics)
#include "test_reach_metrics.moc"
