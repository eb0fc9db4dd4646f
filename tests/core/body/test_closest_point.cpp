// Ericson's closest point on a triangle against a brute-force reference (a dense grid of
// barycentric samples), the segment parameter against its closed form, and the vectorised
// batches (triangles, capsules) against scalar references.
#include <QtTest>

#include <array>
#include <random>

#include <glm/geometric.hpp>

#include "egoreach/core/body/capsule_batch.h"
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
  void segment_pairs_follow_the_alternating_projections();
  void capsule_batch_agrees_with_the_scalar_projection();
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
    batch.set_corners(i, triangles[i][0], triangles[i][1], triangles[i][2]);
  }
  batch.prepare();
  TriangleBatch::Hits hits;
  hits.resize(n);
  int inside = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const glm::vec3 p = random_vec(rng, 0.4f);
    batch.closest_to_segment(p, glm::vec3(0.0f), p, hits);  // a point: a zero-length segment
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

void TestClosestPoint::segment_pairs_follow_the_alternating_projections() {
  // The batch's two rounds against the same rounds done one triangle at a time with
  // Ericson's test; and the pair is never nearer than the true nearest pair (a dense
  // sampling of the segment) nor farther than the first round's.
  std::mt19937 rng(23);
  constexpr int n = 29;  // not a multiple of 8: the padding triangles must not disturb the rest
  std::vector<std::array<glm::vec3, 3>> triangles(n);
  TriangleBatch batch;
  batch.resize(n);
  for (int i = 0; i < n; ++i) {
    triangles[i] = {random_vec(rng, 0.3f), random_vec(rng, 0.3f), random_vec(rng, 0.3f)};
    if (i == 3)
      triangles[i][2] = triangles[i][0] + 0.5f * (triangles[i][1] - triangles[i][0]);
    batch.set_corners(i, triangles[i][0], triangles[i][1], triangles[i][2]);
  }
  batch.prepare();
  TriangleBatch::Hits hits;
  hits.resize(n);
  for (int trial = 0; trial < 200; ++trial) {
    const glm::vec3 start = random_vec(rng, 0.5f);
    const glm::vec3 segment = random_vec(rng, 0.1f);
    const glm::vec3 first = start + 0.7f * segment;
    batch.closest_to_segment(start, segment, first, hits);
    for (int i = 0; i < n; ++i) {
      const auto& [a, b, c] = triangles[i];
      const TrianglePoint round_1 = closest_point_on_triangle(first, a, b, c);
      const float s_1 = closest_parameter_on_segment(round_1.point_m, start, start + segment);
      const TrianglePoint round_2 = closest_point_on_triangle(start + s_1 * segment, a, b, c);
      const float s_2 = closest_parameter_on_segment(round_2.point_m, start, start + segment);
      const glm::vec3 got(hits.x[i], hits.y[i], hits.z[i]);
      // The second round starts where the first one's rounding left it: on these 30 cm
      // triangles the two implementations may differ by a few hundredths of a millimetre.
      QVERIFY2(glm::distance(got, round_2.point_m) < 1e-4f,
               qPrintable(QString("triangle %1, trial %2: %3 m from the reference")
                              .arg(i)
                              .arg(trial)
                              .arg(glm::distance(got, round_2.point_m))));
      QVERIFY(std::abs(hits.s[i] - s_2) < 2e-3f);  // the same, over a 10 cm segment
      const float pair = glm::distance(got, start + hits.s[i] * segment);
      QVERIFY(pair <= glm::distance(round_1.point_m, start + s_1 * segment) + 1e-5f);
      float nearest = INFINITY;
      for (int k = 0; k <= 200; ++k) {
        const glm::vec3 q = start + (float(k) / 200) * segment;
        nearest =
            std::min(nearest, glm::distance(q, closest_point_on_triangle(q, a, b, c).point_m));
      }
      QVERIFY(pair >= nearest - glm::length(segment) / 200 - 1e-5f);
    }
  }
}

void TestClosestPoint::capsule_batch_agrees_with_the_scalar_projection() {
  std::mt19937 rng(31);
  constexpr int n = 11;
  struct Capsule {
    glm::vec3 start, end;
    float radius_m;
  };
  std::vector<Capsule> capsules(n);
  CapsuleBatch batch;
  batch.resize(n);
  std::uniform_real_distribution<float> radius(0.02f, 0.08f);
  for (int i = 0; i < n; ++i) {
    capsules[i] = {random_vec(rng, 0.4f), random_vec(rng, 0.4f), radius(rng)};
    batch.set(i, capsules[i].start, capsules[i].end, capsules[i].radius_m);
  }
  CapsuleBatch::Hits hits;
  hits.resize(n);
  // The surface point nearest to p, as a reader would write it.
  const auto surface = [](const Capsule& c, glm::vec3 p) {
    const float t = closest_parameter_on_segment(p, c.start, c.end);
    const glm::vec3 axis_point = c.start + t * (c.end - c.start);
    return std::pair{axis_point + c.radius_m * glm::normalize(p - axis_point), t};
  };
  for (int trial = 0; trial < 300; ++trial) {
    const glm::vec3 start = random_vec(rng, 0.6f);
    const glm::vec3 segment = random_vec(rng, 0.1f);
    const glm::vec3 first = start + 0.5f * segment;
    batch.closest_to_segment(start, segment, first, hits);
    for (int i = 0; i < n; ++i) {
      const auto [point_1, t_1] = surface(capsules[i], first);
      const float s_1 = closest_parameter_on_segment(point_1, start, start + segment);
      const auto [point_2, t_2] = surface(capsules[i], start + s_1 * segment);
      const glm::vec3 got(hits.x[i], hits.y[i], hits.z[i]);
      QVERIFY2(glm::distance(got, point_2) < 2e-5f,
               qPrintable(QString("capsule %1, trial %2: %3 m from the reference")
                              .arg(i)
                              .arg(trial)
                              .arg(glm::distance(got, point_2))));
      QVERIFY(std::abs(hits.t[i] - t_2) < 1e-4f);
      const glm::vec3 normal(hits.normal_x[i], hits.normal_y[i], hits.normal_z[i]);
      QVERIFY(std::abs(glm::length(normal) - 1.0f) < 1e-5f);
      QVERIFY(glm::distance(got, capsules[i].start + t_2 * (capsules[i].end - capsules[i].start) +
                                     capsules[i].radius_m * normal) < 2e-5f);
    }
  }
  // A query on the axis itself: the normal is still a unit vector across the axis.
  const glm::vec3 on_axis = 0.5f * (capsules[0].start + capsules[0].end);
  batch.closest_to_segment(on_axis, glm::vec3(0.0f), on_axis, hits);
  const glm::vec3 normal(hits.normal_x[0], hits.normal_y[0], hits.normal_z[0]);
  QVERIFY(std::abs(glm::length(normal) - 1.0f) < 1e-5f);
  QVERIFY(std::abs(glm::dot(normal, glm::normalize(capsules[0].end - capsules[0].start))) < 1e-5f);
  QVERIFY(std::abs(glm::distance(glm::vec3(hits.x[0], hits.y[0], hits.z[0]), on_axis) -
                   capsules[0].radius_m) < 1e-5f);
}

QTEST_APPLESS_MAIN(TestClosestPoint)
#include "test_closest_point.moc"
