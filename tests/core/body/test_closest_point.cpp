// Ericson's closest point on a triangle against a brute-force reference (a dense grid of
// barycentric samples), and the segment parameter against its closed form.
#include <QtTest>

#include <array>
#include <random>

#include <glm/geometric.hpp>

#include "egoreach/core/body/closest_point.h"
#include "egoreach/core/body/triangle_batch.h"

using namespace egoreach;

class TestClosestPoint : public QObject {
  Q_OBJECT
 private slots:
  void triangle_matches_brute_force();
  void triangle_regions_worked_by_hand();
  void degenerate_triangle();
  void segment_parameter();
  void batch_agrees_with_the_region_test();
};

namespace {
glm::vec3 random_vec(std::mt19937& rng, float range) {
  std::uniform_real_distribution<float> u(-range, range);
  return {u(rng), u(rng), u(rng)};
}
}  // namespace

void TestClosestPoint::triangle_matches_brute_force() {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const glm::vec3 a = random_vec(rng, 0.3f), b = random_vec(rng, 0.3f), c = random_vec(rng, 0.3f);
    const glm::vec3 p = random_vec(rng, 0.6f);
    const TrianglePoint hit = closest_point_on_triangle(p, a, b, c);
    // The reference: the nearest of 201 x 201 barycentric samples.
    float best = INFINITY;
    constexpr int n = 200;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n - i; ++j) {
        const float u = float(i) / n, v = float(j) / n;
        best = std::min(best, glm::distance(p, a + u * (b - a) + v * (c - a)));
      }
    }
    const float got = glm::distance(p, hit.point_m);
    QVERIFY2(got <= best + 1e-5f,
             qPrintable(QString("trial %1: %2 > %3").arg(trial).arg(got).arg(best)));
    // A grid this fine is within half a cell (edge/200) of the true minimum.
    QVERIFY(best - got < 0.6f * 1.5f / n);
    const glm::vec3 rebuilt = hit.barycentric.x * a + hit.barycentric.y * b + hit.barycentric.z * c;
    QVERIFY(glm::distance(rebuilt, hit.point_m) < 1e-5f);
    QVERIFY(std::abs(hit.barycentric.x + hit.barycentric.y + hit.barycentric.z - 1.0f) < 1e-5f);
    for (int k = 0; k < 3; ++k)
      QVERIFY(hit.barycentric[k] >= -1e-6f);
  }
}

void TestClosestPoint::triangle_regions_worked_by_hand() {
  const glm::vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  // Above the face: straight down onto it.
  QVERIFY(glm::distance(closest_point_on_triangle({0.2f, 0.3f, 0.5f}, a, b, c).point_m,
                        glm::vec3(0.2f, 0.3f, 0.0f)) < 1e-6f);
  // Beyond vertex a.
  QVERIFY(glm::distance(closest_point_on_triangle({-1, -1, 2}, a, b, c).point_m, a) < 1e-6f);
  // Beyond edge bc (the hypotenuse x + y = 1): (1, 1, 0) projects onto (0.5, 0.5, 0).
  const TrianglePoint on_bc = closest_point_on_triangle({1, 1, 0}, a, b, c);
  QVERIFY(glm::distance(on_bc.point_m, glm::vec3(0.5f, 0.5f, 0.0f)) < 1e-6f);
  QVERIFY(glm::distance(on_bc.barycentric, glm::vec3(0.0f, 0.5f, 0.5f)) < 1e-6f);
}

void TestClosestPoint::degenerate_triangle() {
  const glm::vec3 a(0, 0, 0), b(1, 0, 0), c(2, 0, 0);  // collinear
  const TrianglePoint hit = closest_point_on_triangle({1.5f, 1.0f, 0.0f}, a, b, c);
  QVERIFY(glm::distance(hit.point_m, glm::vec3(1.5f, 0.0f, 0.0f)) < 1e-5f);
}

void TestClosestPoint::segment_parameter() {
  const glm::vec3 a(0, 0, 0), b(2, 0, 0);
  QCOMPARE(closest_parameter_on_segment({1, 5, 0}, a, b), 0.5f);
  QCOMPARE(closest_parameter_on_segment({-3, 1, 0}, a, b), 0.0f);
  QCOMPARE(closest_parameter_on_segment({9, 1, 1}, a, b), 1.0f);
  QCOMPARE(closest_parameter_on_segment({1, 1, 1}, a, a), 0.0f);  // a point-segment
}

void TestClosestPoint::batch_agrees_with_the_region_test() {
  // 64 random triangles (two degenerate) against 500 random points, compared with Ericson.
  std::mt19937 rng(11);
  constexpr int n = 64;
  std::vector<std::array<glm::vec3, 3>> triangles(n);
  TriangleBatch batch;
  batch.resize(n);
  for (int i = 0; i < n; ++i) {
    triangles[i] = {random_vec(rng, 0.3f), random_vec(rng, 0.3f), random_vec(rng, 0.3f)};
    if (i == 5)
      triangles[i][2] = 2.0f * triangles[i][1] - triangles[i][0];  // collinear
    if (i == 9)
      triangles[i][1] = triangles[i][0];  // repeated vertex
    batch.set(i, triangles[i][0], triangles[i][1], triangles[i][2]);
  }
  TriangleBatch::Hits hits;
  hits.resize(n);
  int inside = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const glm::vec3 p = random_vec(rng, 0.4f);
    batch.closest_points(p, hits);
    for (int i = 0; i < n; ++i) {
      const auto& [a, b, c] = triangles[i];
      const TrianglePoint reference = closest_point_on_triangle(p, a, b, c);
      const glm::vec3 got(hits.x[i], hits.y[i], hits.z[i]);
      // Float rounding along an edge grows with the distance to p: 1e-5 m + 5e-5 of it.
      const float tolerance = 1e-5f + 5e-5f * glm::distance(p, got);
      QVERIFY2(glm::distance(got, reference.point_m) < tolerance,
               qPrintable(QString("triangle %1, trial %2: %3 m apart")
                              .arg(i)
                              .arg(trial)
                              .arg(glm::distance(got, reference.point_m))));
      const glm::vec3 rebuilt = (1.0f - hits.v[i] - hits.w[i]) * a + hits.v[i] * b + hits.w[i] * c;
      QVERIFY(glm::distance(rebuilt, got) < tolerance);
      const auto& w = reference.barycentric;
      if (w.x > 0.0f && w.y > 0.0f && w.z > 0.0f)
        ++inside;
    }
  }
  QVERIFY(inside > 1000);  // both the face and the edge cases were exercised
  // A repeated vertex: a zero-length edge must not divide by zero.
  const TrianglePoint repeated =
      closest_point_on_triangle({0.5f, 1.0f, 0.0f}, {0, 0, 0}, {0, 0, 0}, {1, 0, 0});
  QVERIFY(glm::distance(repeated.point_m, glm::vec3(0.5f, 0.0f, 0.0f)) < 1e-6f);
}

QTEST_APPLESS_MAIN(TestClosestPoint)
#include "test_closest_point.moc"
