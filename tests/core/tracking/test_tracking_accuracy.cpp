// Per-joint error statistics: percentiles as numpy computes them (values worked out by hand
// and every order statistic of random samples), the mean and maximum; the time alignment
// finds a known delay of the reconstruction and compares at it; pooling several joints pools
// their errors.
#include <QtTest>

#include <algorithm>
#include <random>

#include "egoreach/core/tracking/tracking_accuracy.h"

using namespace egoreach::tracking;

class TestTrackingAccuracy : public QObject {
  Q_OBJECT
 private slots:
  void percentiles_interpolate_like_numpy();
  void summary_of_random_errors();
  void alignment_finds_the_delay();
  void pooling_joins_the_errors();
};

void TestTrackingAccuracy::percentiles_interpolate_like_numpy() {
  // numpy.percentile([1, 2, 3, 4, 10], 95) = 8.8 (position 3.8: 4 + 0.8 * 6);
  // numpy.median([3, 1, 2, 10]) = 2.5.
  const std::vector<double> five = {1, 2, 3, 4, 10};
  QCOMPARE(quantile_of_sorted(five, 0.95), 8.8);
  QCOMPARE(quantile_of_sorted(five, 0.5), 3.0);
  QCOMPARE(quantile_of_sorted(five, 0.0), 1.0);
  QCOMPARE(quantile_of_sorted(five, 1.0), 10.0);
  std::vector<double> four = {3, 1, 2, 10};
  QCOMPARE(summarise_errors(four).median_m, 2.5);
  const std::vector<double> one = {0.25};
  QCOMPARE(quantile_of_sorted(one, 0.95), 0.25);
}

void TestTrackingAccuracy::summary_of_random_errors() {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.0, 0.1);
  for (int n = 1; n <= 60; ++n) {
    std::vector<double> values(n);
    for (double& v : values)
      v = u(rng);
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    double sum = 0.0;
    for (const double v : values)
      sum += v;
    // At q = k / (n - 1) the quantile is the k-th order statistic exactly.
    for (int k = 0; k < n && n > 1; ++k)
      QCOMPARE(quantile_of_sorted(sorted, double(k) / (n - 1)), sorted[k]);
    const ErrorStats stats = summarise_errors(values);
    QCOMPARE(stats.samples, n);
    QVERIFY(std::abs(stats.mean_m - sum / n) < 1e-15);
    QCOMPARE(stats.max_m, sorted.back());
    QVERIFY(stats.median_m <= stats.p95_m && stats.p95_m <= stats.max_m);
    // p95 lies between the order statistics around position 0.95 (n - 1).
    const double position = 0.95 * (n - 1);
    QVERIFY(stats.p95_m >= sorted[static_cast<int>(position)] - 1e-15);
    QVERIFY(stats.p95_m <= sorted[std::min(n - 1, static_cast<int>(position) + 1)] + 1e-15);
  }
  std::vector<double> none;
  QCOMPARE(summarise_errors(none).samples, 0);
}

void TestTrackingAccuracy::alignment_finds_the_delay() {
  // Two joints moving along a curve; the reconstruction lags 3 frames behind and its second
  // joint sits 1 cm above the truth.
  const int frames = 200;
  JointTracks reference{2, {}}, reconstructed{2, {}};
  const auto curve = [](int frame, int joint) {
    const float f = static_cast<float>(frame);
    return glm::vec3(0.3f * std::sin(0.05f * f), 1.0f + 0.2f * std::cos(0.031f * f),
                     0.1f * static_cast<float>(joint));
  };
  for (int f = 0; f < frames; ++f) {
    for (int joint = 0; joint < 2; ++joint)
      reference.positions_m.push_back(curve(f, joint));
    for (int joint = 0; joint < 2; ++joint) {
      const int shown = std::max(0, f - 3);
      reconstructed.positions_m.push_back(curve(shown, joint) +
                                          glm::vec3(0.0f, joint == 1 ? 0.01f : 0.0f, 0.0f));
    }
  }
  QCOMPARE(reference.frame_count(), frames);
  const int both[] = {0, 1};
  const AccuracyReport report = compare_tracks(reference, reconstructed, both, 10);
  QCOMPARE(report.lag_frames, 3);
  QCOMPARE(report.joints.size(), std::size_t{2});
  QVERIFY(report.joints[0].max_m < 1e-6);
  QVERIFY(std::abs(report.joints[1].mean_m - 0.01) < 1e-6);
  QVERIFY(std::abs(report.joints[1].p95_m - 0.01) < 1e-6);
  QCOMPARE(report.joints[0].samples, frames - 3);
  // Without the delay the errors are those of comparing the same frames.
  const AccuracyReport unaligned = compare_tracks(reference, reconstructed, both, 0);
  QCOMPARE(unaligned.lag_frames, 0);
  QVERIFY(unaligned.joints[0].mean_m > 0.001);
}

void TestTrackingAccuracy::pooling_joins_the_errors() {
  JointTracks reference{2, {}}, reconstructed{2, {}};
  for (int f = 0; f < 10; ++f) {
    reference.positions_m.insert(reference.positions_m.end(), {glm::vec3(0.0f), glm::vec3(1.0f)});
    reconstructed.positions_m.insert(reconstructed.positions_m.end(),
                                     {glm::vec3(0.01f, 0.0f, 0.0f), glm::vec3(1.0f, 1.03f, 1.0f)});
  }
  const int both[] = {0, 1};
  const ErrorStats pooled = pooled_errors(reference, reconstructed, 0, both);
  QCOMPARE(pooled.samples, 20);
  QVERIFY(std::abs(pooled.mean_m - 0.02) < 1e-6);
  QVERIFY(std::abs(pooled.median_m - 0.02) < 1e-6);
  QVERIFY(std::abs(pooled.max_m - 0.03) < 1e-6);
}

QTEST_APPLESS_MAIN(TestTrackingAccuracy)
#include "test_tracking_accuracy.moc"
