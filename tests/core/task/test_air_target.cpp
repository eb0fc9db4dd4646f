// The air target against the analytic construction of the thesis (figure 4.1): equidistant
// d from T1 and T3, on top of the spheres' intersection circle; and the failure cases.
#include <QtTest>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "egoreach/core/task/air_target.h"

using namespace egoreach;

class TestAirTarget : public QObject {
  Q_OBJECT
 private slots:
  void horizontal_pair_by_hand();
  void tilted_pair_is_the_circle_top();
  void spheres_that_do_not_intersect_are_an_error();
  void degenerate_inputs_are_errors();
};

void TestAirTarget::horizontal_pair_by_hand() {
  // T1 = (0,0,0), T3 = (0.4,0,0), d = 0.5: midpoint (0.2,0,0), circle radius
  // sqrt(0.5^2 - 0.2^2) = sqrt(0.21) = 0.458258 in the plane x = 0.2; top = straight up.
  const auto p = task::air_target_position({0, 0, 0}, {0.4f, 0, 0}, 0.5f);
  QVERIFY(p.ok());
  QVERIFY(glm::distance(p.value(), glm::vec3(0.2f, std::sqrt(0.21f), 0.0f)) < 1e-6f);
  // Tangent spheres (|T3 - T1| = 2d): the single point, the midpoint.
  const auto touching = task::air_target_position({0, 0, 0}, {1.0f, 0, 0}, 0.5f);
  QVERIFY(touching.ok());
  QVERIFY(glm::distance(touching.value(), glm::vec3(0.5f, 0, 0)) < 1e-6f);
}

void TestAirTarget::tilted_pair_is_the_circle_top() {
  // A chest target high and left, a thigh target low and forward, as in the seated task.
  const glm::vec3 t1(0.08f, 1.15f, 0.12f), t3(-0.1f, 0.62f, 0.3f);
  const float d = 0.45f;
  const auto p = task::air_target_position(t1, t3, d);
  QVERIFY(p.ok());
  QVERIFY(std::abs(glm::distance(p.value(), t1) - d) < 1e-5f);
  QVERIFY(std::abs(glm::distance(p.value(), t3) - d) < 1e-5f);
  // Scan the whole intersection circle (built here from two axes perpendicular to T1T3):
  // no point is higher than the answer.
  const glm::vec3 n = glm::normalize(t3 - t1);
  const glm::vec3 a = glm::normalize(glm::cross(n, glm::vec3(0, 0, 1)));
  const glm::vec3 b = glm::cross(n, a);
  const float r = std::sqrt(d * d - 0.25f * glm::dot(t3 - t1, t3 - t1));
  float highest = -1e9f;
  for (int i = 0; i < 3600; ++i) {
    const float phi = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / 3600.0f;
    highest = std::max(highest, (0.5f * (t1 + t3) + r * (std::cos(phi) * a + std::sin(phi) * b)).y);
  }
  QVERIFY(p.value().y >= highest - 1e-6f);
  QVERIFY(p.value().y - highest < 1e-4f);  // the scan's resolution
}

void TestAirTarget::spheres_that_do_not_intersect_are_an_error() {
  const auto p = task::air_target_position({0, 0, 0}, {1.2f, 0, 0}, 0.5f);
  QVERIFY(!p.ok());
  QVERIFY2(QString::fromStdString(p.error()).contains("do not intersect"), p.error().c_str());
}

void TestAirTarget::degenerate_inputs_are_errors() {
  QVERIFY(!task::air_target_position({0, 0, 0}, {0, 0, 0}, 0.5f).ok());
  QVERIFY(!task::air_target_position({0, 0, 0}, {0.4f, 0, 0}, 0.0f).ok());
  QVERIFY(!task::air_target_position({0, 0, 0}, {0.4f, 0, 0}, -1.0f).ok());
  // T1 straight above T3: every point of the circle is equally high.
  QVERIFY(!task::air_target_position({0, 1, 0}, {0, 0.6f, 0}, 0.5f).ok());
  QVERIFY(!task::air_target_position({0, 0, 0}, {0.4f, 0, 0}, 0.5f, glm::vec3(0.0f)).ok());
}

QTEST_APPLESS_MAIN(TestAirTarget)
#include "test_air_target.moc"
