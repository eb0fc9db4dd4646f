// The onset/offset rule on hand-made speed profiles: sustained stretches (a twitch is not a
// movement), the first and last of them bound the reach whatever the order of its
// submovements, tails of movements outside the window are left out, the rule reads the same
// backwards in time (a property over random profiles), and bad input.
#include <QtTest>

#include <vector>

#include "egoreach/core/calibration/seeded_rng.h"
#include "egoreach/core/metrics/movement_rule.h"

using namespace egoreach;

class TestMovementRule : public QObject {
  Q_OBJECT
 private slots:
  void twitches_are_not_movements();
  void slow_first_submovement_is_kept();
  void tails_of_other_movements_are_left_out();
  void reads_the_same_backwards();
  void bad_input_is_an_error();
  void rule_text_states_the_rule();
};

namespace {

constexpr double kDt = 0.01;  // 100 Hz: 0.1 s = 10 intervals

// Concatenated runs of constant speed: {value, samples}.
std::vector<double> profile(std::initializer_list<std::pair<double, int>> runs) {
  std::vector<double> s;
  for (const auto& [value, samples] : runs)
    s.insert(s.end(), static_cast<std::size_t>(samples), value);
  return s;
}

metrics::MovementWindow window(const std::vector<double>& speed,
                               const metrics::MovementRule& rule = {}) {
  const auto w = metrics::find_movement(speed, kDt, rule);
  if (!w)
    qFatal("find_movement: %s", w.error().c_str());
  return w.value();
}

}  // namespace

void TestMovementRule::twitches_are_not_movements() {
  // Peak 1 m/s, threshold 0.05 m/s. A 6-sample twitch (0.05 s) at 0.3 m/s, then the reach.
  const auto s = profile({{0.0, 20}, {0.3, 6}, {0.0, 20}, {1.0, 40}, {0.0, 20}});
  const auto w = window(s);
  QCOMPARE(w.onset, std::size_t{46});
  QCOMPARE(w.offset, std::size_t{85});
  QCOMPARE(w.peak, std::size_t{46});
  // A stretch of exactly the minimum duration (11 samples = 0.1 s) counts.
  const auto exact = profile({{0.0, 20}, {0.3, 11}, {0.0, 20}, {1.0, 40}, {0.0, 20}});
  QCOMPARE(window(exact).onset, std::size_t{20});
  // ... one sample less does not; and without the duration rule every stretch counts.
  const auto short_one = profile({{0.0, 20}, {0.3, 10}, {0.0, 20}, {1.0, 40}, {0.0, 20}});
  QCOMPARE(window(short_one).onset, std::size_t{50});
  QCOMPARE(window(short_one, {0.05, 0.0}).onset, std::size_t{20});
  // A speed at exactly the threshold belongs to the stretch.
  const auto at_threshold = profile({{0.0, 5}, {0.05, 15}, {1.0, 20}, {0.0, 5}});
  QCOMPARE(window(at_threshold).onset, std::size_t{5});
}

void TestMovementRule::slow_first_submovement_is_kept() {
  // A slow primary movement (0.2 m/s, 0.4 s), a full stop (0.3 s), a fast correction
  // (1 m/s, 0.3 s): the reach starts with the slow movement, in either order.
  const auto slow_first = profile({{0.0, 10}, {0.2, 40}, {0.0, 30}, {1.0, 30}, {0.0, 10}});
  const auto w = window(slow_first);
  QCOMPARE(w.onset, std::size_t{10});
  QCOMPARE(w.offset, std::size_t{109});
  QCOMPARE(w.peak, std::size_t{80});
  const auto fast_first = profile({{0.0, 10}, {1.0, 30}, {0.0, 30}, {0.2, 40}, {0.0, 10}});
  const auto v = window(fast_first);
  QCOMPARE(v.onset, std::size_t{10});
  QCOMPARE(v.offset, std::size_t{109});
  // A slow movement below the threshold (4 % of the peak) is not part of the reach.
  const auto below = profile({{0.0, 10}, {0.04, 40}, {0.0, 30}, {1.0, 30}, {0.0, 10}});
  QCOMPARE(window(below).onset, std::size_t{80});
}

void TestMovementRule::tails_of_other_movements_are_left_out() {
  // The window opens while the hand still settles (speed falling from 0.3 m/s), then the
  // reach: the settling tail is left out.
  std::vector<double> settle;
  for (int i = 0; i < 20; ++i)
    settle.push_back(0.3 * (1.0 - i / 20.0));
  auto s = settle;
  const auto reach = profile({{0.0, 20}, {0.5, 10}, {1.0, 20}, {0.5, 10}, {0.0, 20}});
  s.insert(s.end(), reach.begin(), reach.end());
  QCOMPARE(window(s).onset, std::size_t{40});
  // Motion still slowing down into the window's end (its fastest sample inside) stays.
  auto approach = profile({{0.0, 20}, {1.0, 20}, {0.0, 20}, {0.2, 10}});
  approach.push_back(0.15);
  approach.push_back(0.1);
  QCOMPARE(window(approach).offset, approach.size() - 1);
  // Motion speeding up out of the window (its fastest sample the last) is the next
  // movement: left out.
  auto leaving = profile({{0.0, 20}, {1.0, 20}, {0.0, 20}});
  for (int i = 1; i <= 15; ++i)
    leaving.push_back(0.02 * i);
  QCOMPARE(window(leaving).offset, std::size_t{39});
  // A tail alone is the only movement there is: kept.
  QCOMPARE(window(settle).onset, std::size_t{0});
  // The whole window above the threshold (a zero threshold) is one stretch.
  const auto whole = window(reach, {0.0, 0.1});
  QCOMPARE(whole.onset, std::size_t{0});
  QCOMPARE(whole.offset, reach.size() - 1);
}

void TestMovementRule::reads_the_same_backwards() {
  // Random profiles (runs of random speeds and lengths, rest or not at the edges, ties
  // included): the window of the reversed profile is the mirror image.
  calibration::SeededRng rng(5);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<double> s;
    const int runs = 1 + static_cast<int>(rng.index(8));
    for (int r = 0; r < runs; ++r) {
      const double value = rng.index(3) == 0 ? 0.0 : std::round(rng.uniform(0.0, 10.0)) / 10.0;
      s.insert(s.end(), 1 + rng.index(25), value);
    }
    if (*std::max_element(s.begin(), s.end()) == 0.0)
      s.push_back(1.0);
    const metrics::MovementRule rule{rng.uniform(0.0, 0.5), rng.uniform(0.0, 0.2)};
    const std::vector<double> reversed(s.rbegin(), s.rend());
    const auto a = metrics::find_movement(s, kDt, rule);
    const auto b = metrics::find_movement(reversed, kDt, rule);
    QCOMPARE(a.ok(), b.ok());
    if (!a)
      continue;
    const std::size_t last = s.size() - 1;
    QCOMPARE(a.value().onset, last - b.value().offset);
    QCOMPARE(a.value().offset, last - b.value().onset);
    QCOMPARE(s[a.value().peak], reversed[b.value().peak]);
  }
}

void TestMovementRule::bad_input_is_an_error() {
  const auto s = profile({{0.0, 10}, {1.0, 20}, {0.0, 10}});
  QVERIFY(!metrics::find_movement({}, kDt, {}).ok());
  QVERIFY(!metrics::find_movement(std::vector<double>(20, 0.0), kDt, {}).ok());
  QVERIFY(!metrics::find_movement(s, kDt, {1.0, 0.1}).ok());
  QVERIFY(!metrics::find_movement(s, kDt, {-0.1, 0.1}).ok());
  QVERIFY(!metrics::find_movement(s, kDt, {0.05, -0.1}).ok());
  QVERIFY(!metrics::find_movement(s, 0.0, {}).ok());
  // Only twitches: no sustained movement, and the message says how long the longest was.
  const auto twitches = profile({{0.0, 10}, {1.0, 5}, {0.0, 10}, {0.5, 3}, {0.0, 10}});
  const auto w = metrics::find_movement(twitches, kDt, {});
  QVERIFY(!w.ok());
  QVERIFY2(QString::fromStdString(w.error()).contains("sustained") &&
               QString::fromStdString(w.error()).contains("0.04 s"),
           w.error().c_str());
}

void TestMovementRule::rule_text_states_the_rule() {
  const QString text = QString::fromStdString(metrics::describe(metrics::MovementRule{}));
  QVERIFY2(text.startsWith("speed of the filtered positions >= 5% of peak speed for at least "
                           "0.1 s: onset = first sample of the first such stretch, offset = last "
                           "sample of the last one"),
           qPrintable(text));
  QVERIFY2(text.contains("window edge"), qPrintable(text));
}

QTEST_APPLESS_MAIN(TestMovementRule)
#include "test_movement_rule.moc"
