// The exact closest pairs of the body's elements against independent double-precision
// references: segment against segment (a convex minimisation by ternary search), segment
// against triangle with the inside rule of triangle_batch.h (a point-by-point definition,
// sampled and refined), segment against capsule; every configuration the encoding meets
// (skew, parallel, crossing, beneath the face, beyond the depth cap, point-like segments,
// degenerate triangles), and the continuity that makes a touch approach smoothly.
#include <QtTest>

#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "../support/distance_reference.h"
#include "egoreach/core/body/capsule_batch.h"
#include "egoreach/core/body/closest_point.h"
#include "egoreach/core/body/triangle_batch.h"

using namespace egoreach;
using namespace egoreach::test;

class TestClosestPoint : public QObject {
  Q_OBJECT
 private slots:
  void segment_parameter();
  void segment_pairs_match_a_convex_minimisation();
  void segment_pairs_in_special_positions();
  void triangle_distances_match_the_pointwise_definition();
  void triangle_cases_worked_by_hand();
  void triangle_distance_is_continuous_outside_and_through_the_face();
  void capsule_distances_match_the_reference();
};

namespace {

glm::vec3 random_vec(std::mt19937& rng, float range) {
  std::uniform_real_distribution<float> u(-range, range);
  return {u(rng), u(rng), u(rng)};
}

}  // namespace

void TestClosestPoint::segment_parameter() {
  const glm::vec3 a(0, 0, 0), b(2, 0, 0);
  QCOMPARE(closest_parameter_on_segment({1, 5, 0}, a, b), 0.5f);
  QCOMPARE(closest_parameter_on_segment({-3, 1, 0}, a, b), 0.0f);
  QCOMPARE(closest_parameter_on_segment({9, 1, 1}, a, b), 1.0f);
  QCOMPARE(closest_parameter_on_segment({1, 1, 1}, a, a), 0.0f);  // a point-segment
}

void TestClosestPoint::segment_pairs_match_a_convex_minimisation() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int trial = 0; trial < 3000; ++trial) {
    const glm::vec3 p = random_vec(rng, 0.5f), q = random_vec(rng, 0.5f);
    glm::vec3 d = random_vec(rng, 0.2f), e = random_vec(rng, 0.3f);
    switch (trial % 6) {
      case 1:  // parallel
        e = (unit(rng) - 0.5f) * 3.0f * d;
        break;
      case 2:  // nearly parallel
        e = 1.5f * d + random_vec(rng, 1e-4f);
        break;
      case 3:  // the first a point
        d = glm::vec3(0.0f);
        break;
      case 4:  // the second a point
        e = glm::vec3(0.0f);
        break;
      case 5:  // crossing: the segments meet at an interior point of both
      {
        const glm::vec3 meet = p + unit(rng) * d;
        const float t = unit(rng);
        e = random_vec(rng, 0.3f);
        const glm::vec3 q_crossing = meet - t * e;
        const SegmentPair pair = closest_pair_of_segments(p, d, 1.0f / glm::dot(d, d), q_crossing,
                                                          e, glm::dot(e, e), 1.0f / glm::dot(e, e));
        QVERIFY2(std::sqrt(pair.distance_sq) < 2e-6f,
                 qPrintable(QString("trial %1: crossing at %2").arg(trial).arg(pair.distance_sq)));
        continue;
      }
      default:
        break;
    }
    const float dd = glm::dot(d, d), ee = glm::dot(e, e);
    const SegmentPair pair = closest_pair_of_segments(p, d, dd > 0 ? 1.0f / dd : 0.0f, q, e, ee,
                                                      ee > 0 ? 1.0f / ee : 0.0f);
    QVERIFY(pair.s >= 0.0f && pair.s <= 1.0f && pair.t >= 0.0f && pair.t <= 1.0f);
    const double reference = segment_segment_distance(p, d, q, e);
    // The pair is a pair of the segments, and its distance the minimum.
    const glm::vec3 between = p + pair.s * d - (q + pair.t * e);
    QVERIFY(std::abs(glm::dot(between, between) - pair.distance_sq) < 1e-6f);
    QVERIFY2(std::abs(std::sqrt(pair.distance_sq) - reference) < 2e-6,
             qPrintable(QString("trial %1: %2 m, reference %3 m")
                            .arg(trial)
                            .arg(std::sqrt(pair.distance_sq))
                            .arg(reference)));
  }
}

void TestClosestPoint::segment_pairs_in_special_positions() {
  // Worked by hand: perpendicular skew lines 1 apart, collinear overlapping and disjoint.
  const SegmentPair skew =
      closest_pair_of_segments({-1, 0, 0}, {2, 0, 0}, 0.25f, {0, -1, 1}, {0, 2, 0}, 4.0f, 0.25f);
  QCOMPARE(skew.s, 0.5f);
  QCOMPARE(skew.t, 0.5f);
  QCOMPARE(skew.distance_sq, 1.0f);
  const SegmentPair overlap =
      closest_pair_of_segments({0, 0, 0}, {2, 0, 0}, 0.25f, {1, 0, 0}, {2, 0, 0}, 4.0f, 0.25f);
  QCOMPARE(overlap.distance_sq, 0.0f);
  const SegmentPair apart =
      closest_pair_of_segments({0, 0, 0}, {1, 0, 0}, 1.0f, {3, 0, 0}, {1, 0, 0}, 1.0f, 1.0f);
  QCOMPARE(apart.s, 1.0f);
  QCOMPARE(apart.t, 0.0f);
  QCOMPARE(apart.distance_sq, 4.0f);
  const SegmentPair points =
      closest_pair_of_segments({0, 0, 0}, {0, 0, 0}, 0.0f, {0, 3, 4}, {0, 0, 0}, 0.0f, 0.0f);
  QCOMPARE(points.distance_sq, 25.0f);
}

void TestClosestPoint::triangle_distances_match_the_pointwise_definition() {
  // 29 triangles (a scalar-tail count: the padding must not disturb the rest) of body
  // sizes, slivers and degenerate ones among them, against segments in every position:
  // random, parallel to a face, crossing it, beneath it at every depth, point-like. Inside
  // depths vary over each face (0 to 10 cm at the corners), and are 0 on some.
  std::mt19937 rng(23);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  constexpr int n = 29;
  std::vector<Triangle> triangles(n);
  std::vector<std::array<glm::vec3, 3>> corners(n);
  TriangleBatch batch;
  batch.resize(n);
  for (int i = 0; i < n; ++i) {
    corners[i] = {random_vec(rng, 0.2f), random_vec(rng, 0.2f), random_vec(rng, 0.2f)};
    if (i == 3)  // collinear
      corners[i][2] = corners[i][0] + 0.5f * (corners[i][1] - corners[i][0]);
    if (i == 7)  // repeated vertex
      corners[i][1] = corners[i][0];
    if (i == 11)  // a sliver
      corners[i][2] =
          corners[i][0] + 0.5f * (corners[i][1] - corners[i][0]) + glm::vec3(0.0f, 0.0f, 1e-3f);
    batch.set_corners(i, corners[i][0], corners[i][1], corners[i][2]);
    const std::array<float, 3> depth_m =
        i % 5 == 4 ? std::array<float, 3>{0.0f, 0.0f, 0.0f}
                   : std::array<float, 3>{0.1f * unit(rng), 0.1f * unit(rng), 0.1f * unit(rng)};
    batch.set_inside_depths(i, depth_m);
    triangles[i] = {corners[i][0], corners[i][1], corners[i][2],
                    dvec3(depth_m[0], depth_m[1], depth_m[2])};
  }
  batch.prepare();
  TriangleBatch::Hits hits;
  hits.resize(n);
  int inside_cases = 0, outside_cases = 0;
  for (int trial = 0; trial < 400; ++trial) {
    // Around one proper triangle, so that near configurations are frequent.
    const int focus = (trial % n == 3 || trial % n == 7) ? 0 : trial % n;
    const auto& [a, b, c] = corners[focus];
    const glm::vec3 on_face = a + 0.3f * unit(rng) * (b - a) + 0.6f * unit(rng) * (c - a);
    const glm::vec3 normal = glm::normalize(glm::cross(b - a, c - a));
    glm::vec3 start = on_face + random_vec(rng, 0.1f);
    glm::vec3 segment = random_vec(rng, 0.12f);
    switch (trial % 5) {
      case 1:  // parallel to the face, above or beneath it
        segment -= glm::dot(segment, normal) * normal;
        start = on_face + (unit(rng) - 0.6f) * 0.2f * normal;
        break;
      case 2:  // crossing the face
        start = on_face + 0.02f * normal - unit(rng) * 0.1f * glm::normalize(segment);
        break;
      case 3:  // a point
        segment = glm::vec3(0.0f);
        break;
      default:
        break;
    }
    batch.closest_to_segment(start, segment, hits);
    for (int i = 0; i < n; ++i) {
      const double reference = reference_signed_distance(triangles[i], start, segment);
      const float got = hits.signed_distance_m[i];
      QVERIFY2(std::abs(got - reference) < 1e-5,
               qPrintable(QString("triangle %1, trial %2: %3 m, reference %4 m")
                              .arg(i)
                              .arg(trial)
                              .arg(got)
                              .arg(reference)));
      // The pair realises it: the triangle's point rebuilt from its weights, the segment's
      // point at the signed distance along the direction.
      const glm::vec3 point(hits.x[i], hits.y[i], hits.z[i]);
      const glm::vec3 rebuilt = (1.0f - hits.v[i] - hits.w[i]) * corners[i][0] +
                                hits.v[i] * corners[i][1] + hits.w[i] * corners[i][2];
      QVERIFY(glm::distance(rebuilt, point) < 2e-6f);
      QVERIFY(hits.s[i] >= 0.0f && hits.s[i] <= 1.0f);
      const glm::vec3 direction(hits.direction_x[i], hits.direction_y[i], hits.direction_z[i]);
      QVERIFY(std::abs(glm::length(direction) - 1.0f) < 1e-5f);
      const glm::vec3 paired = start + hits.s[i] * segment;
      QVERIFY2(glm::distance(point + got * direction, paired) < 5e-6f,
               qPrintable(QString("triangle %1, trial %2: the pair is %3 m off")
                              .arg(i)
                              .arg(trial)
                              .arg(glm::distance(point + got * direction, paired))));
      if (reference < 0.0)
        ++inside_cases;
      else
        ++outside_cases;
    }
  }
  // Every regime was exercised.
  QVERIFY2(inside_cases > 500 && outside_cases > 5000,
           qPrintable(QString("%1 inside, %2 outside").arg(inside_cases).arg(outside_cases)));
}

void TestClosestPoint::triangle_cases_worked_by_hand() {
  // The unit right triangle in the z = 0 plane, normal +z.
  TriangleBatch batch;
  batch.resize(1);
  batch.set_corners(0, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  batch.set_inside_depths(0, {0.08f, 0.08f, 0.08f});
  batch.prepare();
  TriangleBatch::Hits hits;
  hits.resize(1);
  const auto distance = [&](glm::vec3 start, glm::vec3 segment) {
    batch.closest_to_segment(start, segment, hits);
    return hits.signed_distance_m[0];
  };
  // A fingertip 2 cm above the face, pointing down at 45 degrees: its tip is nearest.
  QVERIFY(std::abs(distance({0.2f, 0.2f, 0.1f}, {0.08f, 0.0f, -0.08f}) - 0.02f) < 1e-6f);
  QVERIFY(std::abs(hits.s[0] - 1.0f) < 1e-6f);
  // The same finger pushed through the face: inside, by the tip's depth (2 cm).
  QVERIFY(std::abs(distance({0.2f, 0.2f, 0.06f}, {0.08f, 0.0f, -0.08f}) + 0.02f) < 1e-6f);
  QCOMPARE(hits.direction_z[0], 1.0f);
  // Lying flat 3 cm beneath the face: inside at 3 cm, whatever the depth below the radius.
  QVERIFY(std::abs(distance({0.1f, 0.1f, -0.03f}, {0.3f, 0.2f, 0.0f}) + 0.03f) < 1e-6f);
  // Deeper than the inside depth: no longer inside this triangle (a point behind the back
  // is not inside the chest), at its distance to the face.
  QVERIFY(std::abs(distance({0.1f, 0.1f, -0.3f}, {0.1f, 0.0f, 0.0f}) - 0.3f) < 1e-6f);
  QCOMPARE(hits.direction_z[0], -1.0f);
  // Partly deeper: the inside depth.
  QVERIFY(std::abs(distance({0.2f, 0.2f, -0.05f}, {0.0f, 0.0f, -0.1f}) + 0.08f) < 1e-6f);
  // An inside depth of 0 at corner a and 10 cm at b and c (a thin wedge towards a): at
  // (0.1, 0.1), 2 cm. A point 1 cm beneath is inside, one 3 cm beneath is not.
  batch.set_inside_depths(0, {0.0f, 0.1f, 0.1f});
  QVERIFY(std::abs(distance({0.1f, 0.1f, -0.01f}, {0, 0, 0}) + 0.01f) < 1e-6f);
  QVERIFY(std::abs(distance({0.1f, 0.1f, -0.03f}, {0, 0, 0}) - 0.03f) < 1e-6f);
  // A finger pushed 5 cm in there: inside by the depth the wedge allows, 2 cm.
  QVERIFY(std::abs(distance({0.1f, 0.1f, 0.05f}, {0, 0, -0.1f}) + 0.02f) < 1e-6f);
  // No inside depth: a segment through the face touches it, and one beneath is outside.
  batch.set_inside_depths(0, {0.0f, 0.0f, 0.0f});
  QVERIFY(std::abs(distance({0.2f, 0.2f, 0.05f}, {0, 0, -0.1f})) < 1e-6f);
  QVERIFY(std::abs(distance({0.2f, 0.2f, -0.02f}, {0.1f, 0, 0}) - 0.02f) < 1e-6f);
  batch.set_inside_depths(0, {0.08f, 0.08f, 0.08f});
  // Beside the triangle, beneath its plane: outside, nearest to the edge x + y = 1.
  QVERIFY(std::abs(distance({1.0f, 1.0f, -0.01f}, {0.0f, 0.0f, 0.0f}) - std::sqrt(0.5f + 0.0001f)) <
          1e-6f);
  // Crossing the hypotenuse's line beyond the triangle: the edge is nearest, 0.1 away.
  QVERIFY(std::abs(distance({0.5f + 0.0707107f, 0.5f + 0.0707107f, -0.1f}, {0, 0, 0.2f}) - 0.1f) <
          1e-5f);
  // Degenerate (collinear) triangles have only edges.
  batch.set_corners(0, {0, 0, 0}, {1, 0, 0}, {2, 0, 0});
  batch.prepare();
  QVERIFY(std::abs(distance({1.5f, 0.0f, -0.01f}, {0, 0, 0}) - 0.01f) < 1e-6f);
}

void TestClosestPoint::triangle_distance_is_continuous_outside_and_through_the_face() {
  // Outside, the signed distance is the distance, which is 1-Lipschitz: moving the segment
  // by delta changes it by at most delta (random paths of small steps). Pushed through the
  // face along the normal (a finger pressed into the chest), it goes on smoothly from
  // positive to negative, down to the inside depth.
  std::mt19937 rng(41);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  TriangleBatch batch;
  constexpr int n = 16;
  constexpr float max_depth_m = 0.08f;
  batch.resize(n);
  std::vector<std::array<glm::vec3, 3>> corners(n);
  for (int i = 0; i < n; ++i) {
    corners[i] = {random_vec(rng, 0.2f), random_vec(rng, 0.2f), random_vec(rng, 0.2f)};
    batch.set_corners(i, corners[i][0], corners[i][1], corners[i][2]);
    batch.set_inside_depths(i, {max_depth_m, max_depth_m, max_depth_m});
  }
  batch.prepare();
  TriangleBatch::Hits hits;
  hits.resize(n);
  std::vector<float> previous(n);
  int compared = 0;
  for (int path = 0; path < 40; ++path) {
    glm::vec3 start = random_vec(rng, 0.3f);
    const glm::vec3 segment = random_vec(rng, 0.1f);
    const glm::vec3 velocity = random_vec(rng, 1.0f) * 1e-3f;  // up to 1.7 mm a step
    for (int step = 0; step < 400; ++step) {
      batch.closest_to_segment(start, segment, hits);
      for (int i = 0; i < n; ++i) {
        const float now = hits.signed_distance_m[i];
        if (step > 0 && now >= 0.0f && previous[i] >= 0.0f) {
          ++compared;
          QVERIFY2(std::abs(now - previous[i]) <= glm::length(velocity) + 1e-6f,
                   qPrintable(QString("path %1 step %2 triangle %3: %4 -> %5")
                                  .arg(path)
                                  .arg(step)
                                  .arg(i)
                                  .arg(previous[i])
                                  .arg(now)));
        }
        previous[i] = now;
      }
      start += velocity;
    }
  }
  QVERIFY(compared > 100000);
  for (int i = 0; i < n; ++i) {
    const auto& [a, b, c] = corners[i];
    const glm::vec3 normal = glm::normalize(glm::cross(b - a, c - a));
    for (int push = 0; push < 10; ++push) {
      const float u = unit(rng), v = unit(rng) * (1.0f - u);
      const glm::vec3 spot = a + u * (b - a) + v * (c - a);
      const glm::vec3 segment = random_vec(rng, 0.1f);
      constexpr float step_m = 5e-4f;
      float before = NAN, lowest = INFINITY;
      for (int k = 0; k < 300; ++k) {  // from 5 cm above to 10 cm beneath
        const glm::vec3 start =
            spot + (0.05f - static_cast<float>(k) * step_m) * normal - 0.5f * segment;
        batch.closest_to_segment(start, segment, hits);
        const float now = hits.signed_distance_m[i];
        lowest = std::min(lowest, now);
        if (k > 0 && before > -max_depth_m + 1e-6f) {
          QVERIFY2(std::abs(now - before) <= step_m + 1e-6f,
                   qPrintable(QString("triangle %1 push %2 step %3: %4 -> %5")
                                  .arg(i)
                                  .arg(push)
                                  .arg(k)
                                  .arg(before)
                                  .arg(now)));
        }
        before = now;
      }
      QVERIFY(lowest <= -max_depth_m + 1e-6f);  // the push went all the way to the inside depth
    }
  }
}

void TestClosestPoint::capsule_distances_match_the_reference() {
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
    if (i == 4)
      capsules[i].end = capsules[i].start;  // a sphere
    batch.set(i, capsules[i].start, capsules[i].end, capsules[i].radius_m);
  }
  CapsuleBatch::Hits hits;
  hits.resize(n);
  int inside_cases = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const Capsule& focus = capsules[trial % n];
    glm::vec3 start = focus.start + 0.5f * (focus.end - focus.start) + random_vec(rng, 0.15f);
    glm::vec3 segment = random_vec(rng, 0.1f);
    if (trial % 4 == 1)
      segment = glm::vec3(0.0f);
    if (trial % 4 == 2)  // through the axis
      start = focus.start + 0.3f * (focus.end - focus.start) - 0.5f * segment;
    batch.closest_to_segment(start, segment, hits);
    for (int i = 0; i < n; ++i) {
      const Capsule& c = capsules[i];
      const double reference =
          segment_segment_distance(start, segment, c.start, c.end - c.start) - c.radius_m;
      QVERIFY2(std::abs(hits.signed_distance_m[i] - reference) < 1e-5,
               qPrintable(QString("capsule %1, trial %2: %3 m, reference %4 m")
                              .arg(i)
                              .arg(trial)
                              .arg(hits.signed_distance_m[i])
                              .arg(reference)));
      inside_cases += reference < 0.0 ? 1 : 0;
      const glm::vec3 normal(hits.normal_x[i], hits.normal_y[i], hits.normal_z[i]);
      QVERIFY(std::abs(glm::length(normal) - 1.0f) < 1e-5f);
      const glm::vec3 axis_point = c.start + hits.t[i] * (c.end - c.start);
      const glm::vec3 surface(hits.x[i], hits.y[i], hits.z[i]);
      QVERIFY(glm::distance(surface, axis_point + c.radius_m * normal) < 2e-6f);
      QVERIFY(glm::distance(surface + hits.signed_distance_m[i] * normal,
                            start + hits.s[i] * segment) < 5e-6f);
    }
  }
  QVERIFY(inside_cases > 100);
  // A segment through the axis: the normal is still a unit vector across the axis.
  const glm::vec3 on_axis = 0.5f * (capsules[0].start + capsules[0].end);
  batch.closest_to_segment(on_axis, glm::vec3(0.0f), hits);
  const glm::vec3 normal(hits.normal_x[0], hits.normal_y[0], hits.normal_z[0]);
  QVERIFY(std::abs(glm::length(normal) - 1.0f) < 1e-5f);
  QVERIFY(std::abs(glm::dot(normal, glm::normalize(capsules[0].end - capsules[0].start))) < 1e-5f);
  QVERIFY(std::abs(hits.signed_distance_m[0] + capsules[0].radius_m) < 1e-6f);
}

QTEST_APPLESS_MAIN(TestClosestPoint)
#include "test_closest_point.moc"
