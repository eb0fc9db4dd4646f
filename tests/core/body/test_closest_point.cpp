// Ericson's closest point on a triangle against a brute-force reference (a dense grid of
// barycentric samples), and the segment parameter against its closed form.
#include <QtTest>

#include <random>

#include <glm/geometric.hpp>

#include "egoreach/core/body/closest_point.h"

using namespace egoreach;

class TestClosestPoint : public QObject {
  Q_OBJECT
 private slots:
  void triangle_matches_brute_force();
  void triangle_regions_worked_by_hand();
  void degenerate_triangle();
  void segment_parameter();
  void prepared_triangle_agrees_with_the_region_test();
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

void TestClosestPoint::prepared_triangle_agrees_with_the_region_test() {
  std::mt19937 rng(11);
  int inside = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const glm::vec3 a = random_vec(rng, 0.3f), b = random_vec(rng, 0.3f), c = random_vec(rng, 0.3f);
    const glm::vec3 p = random_vec(rng, 0.4f);
    const TrianglePoint reference = closest_point_on_triangle(p, a, b, c);
    const TrianglePoint prepared = closest_point_on_triangle(p, prepare_triangle(a, b, c));
    QVERIFY(glm::distance(reference.point_m, prepared.point_m) < 1e-5f);
    QVERIFY(glm::distance(reference.barycentric, prepared.barycentric) < 1e-4f);
    const auto& w = reference.barycentric;
    if (w.x > 0.0f && w.y > 0.0f && w.z > 0.0f)
      ++inside;
  }
  QVERIFY(inside > 200);  // the fast path was exercised
  // A repeated vertex: a zero-length edge must not divide by zero.
  const TrianglePoint repeated =
      closest_point_on_triangle({0.5f, 1.0f, 0.0f}, {0, 0, 0}, {0, 0, 0}, {1, 0, 0});
  QVERIFY(glm::distance(repeated.point_m, glm::vec3(0.5f, 0.0f, 0.0f)) < 1e-6f);
  QVERIFY(std::abs(repeated.barycentric.x + repeated.barycentric.y + repeated.barycentric.z -
                   1.0f) < 1e-6f);
  // A degenerate triangle takes the region test.
  const TrianglePoint flat = closest_point_on_triangle(
      {1.5f, 1.0f, 0.0f}, prepare_triangle({0, 0, 0}, {1, 0, 0}, {2, 0, 0}));
  QVERIFY(glm::distance(flat.point_m, glm::vec3(1.5f, 0.0f, 0.0f)) < 1e-5f);
}

QTEST_APPLESS_MAIN(TestClosestPoint)
#include "test_closest_point.moc"
