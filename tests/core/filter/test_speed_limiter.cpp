// The speed limiter never exceeds its bound and passes slow motion untouched.
#include <QtTest>

#include <random>

#include <glm/geometric.hpp>

#include "egoreach/core/filter/speed_limiter.h"

using namespace egoreach;

class TestSpeedLimiter : public QObject {
  Q_OBJECT
 private slots:
  void never_exceeds_bound_on_random_input();
  void slow_motion_passes_unchanged();
  void jump_is_spread_over_frames();
  void repeated_timestamp_holds();
};

void TestSpeedLimiter::never_exceeds_bound_on_random_input() {
  const float max_speed = 2.0f;
  SpeedLimiter limiter(max_speed);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> pos(-1.0f, 1.0f);
  std::uniform_real_distribution<double> dt(0.001, 0.05);
  double t = 0.0;
  glm::vec3 previous = limiter.limit({pos(rng), pos(rng), pos(rng)}, t);
  for (int i = 0; i < 20000; ++i) {
    const double step_s = dt(rng);
    t += step_s;
    const glm::vec3 out = limiter.limit({pos(rng), pos(rng), pos(rng)}, t);
    const double speed = glm::distance(out, previous) / step_s;
    QVERIFY2(speed <= max_speed * (1.0 + 1e-5), qPrintable(QString::number(speed)));
    previous = out;
  }
}

void TestSpeedLimiter::slow_motion_passes_unchanged() {
  SpeedLimiter limiter(3.0f);
  for (int i = 0; i < 200; ++i) {
    const double t = i / 90.0;
    // 1 m/s circle of radius 0.2 m: well below 3 m/s.
    const float a = static_cast<float>(t * 5.0);
    const glm::vec3 x(0.2f * std::cos(a), 1.0f, 0.2f * std::sin(a));
    QCOMPARE(limiter.limit(x, t), x);
  }
}

void TestSpeedLimiter::jump_is_spread_over_frames() {
  // A 0.5 m jump under a 3 m/s bound at 100 Hz moves 0.03 m per frame along the jump:
  // 16 frames to 0.48 m, the 17th arrives.
  SpeedLimiter limiter(3.0f);
  limiter.limit(glm::vec3(0.0f), 0.0);
  const glm::vec3 goal(0.0f, 0.3f, 0.4f);
  for (int i = 1; i <= 16; ++i) {
    const glm::vec3 out = limiter.limit(goal, i * 0.01);
    QVERIFY(std::abs(glm::length(out) - 0.03f * static_cast<float>(i)) < 1e-5f);
    QVERIFY(glm::dot(glm::normalize(out), glm::normalize(goal)) > 1.0f - 1e-6f);
  }
  QVERIFY(glm::distance(limiter.limit(goal, 0.17), goal) < 1e-6f);
}

void TestSpeedLimiter::repeated_timestamp_holds() {
  SpeedLimiter limiter(1.0f);
  const glm::vec3 start(1.0f, 2.0f, 3.0f);
  limiter.limit(start, 5.0);
  QCOMPARE(limiter.limit({9.0f, 9.0f, 9.0f}, 5.0), start);
  QCOMPARE(limiter.limit({9.0f, 9.0f, 9.0f}, 4.0), start);
  limiter.reset();
  QCOMPARE(limiter.limit({9.0f, 9.0f, 9.0f}, 4.0), glm::vec3(9.0f));
}

QTEST_APPLESS_MAIN(TestSpeedLimiter)
#include "test_speed_limiter.moc"
