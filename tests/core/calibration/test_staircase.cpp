// The up/down staircase engine: the thesis rules and a general n-up/n-down example, each on
// an answer sequence whose levels and reversals are worked out by hand in the comments; and
// every run ends (SPEC section 8), whatever the answers, with a censored estimate when the
// answers never cross.
#include <QtTest>

#include <cmath>
#include <limits>
#include <vector>

#include "egoreach/core/calibration/staircase.h"

using namespace egoreach::calibration;

class TestStaircase : public QObject {
  Q_OBJECT
 private slots:
  void thesis_rules_stop_on_reversals();
  void thesis_rules_stop_on_trials_and_no_at_zero();
  void hold_at_floor_keeps_direction();
  void three_down_one_up_three_steps_stop_all();
  void same_answers_with_stop_any();
  void clamp_counts_the_move_hold_does_not();
  void reversal_estimate_with_few_reversals();
  void bad_configurations_are_refused();
  void every_run_ends_whatever_the_answers();
  void the_trial_cap_ends_what_the_stop_rule_cannot();
  void uncrossed_answers_give_a_censored_estimate();
};

namespace {

constexpr Answer Y = Answer::yes;
constexpr Answer N = Answer::no;

struct Expected {
  double level_db;
  Answer answer;
  bool moved;
  bool reversal;
  double next_db;
};

void play_and_check(UpDownStaircase& s, const std::vector<Expected>& expected) {
  for (std::size_t i = 0; i < expected.size(); ++i) {
    QVERIFY2(!s.finished(), qPrintable(QString("finished before trial %1").arg(i + 1)));
    QCOMPARE(s.current_level_db(), expected[i].level_db);
    s.record(expected[i].answer);
    const StaircaseTrial& t = s.trials().back();
    const QString where = QString("trial %1").arg(i + 1);
    QVERIFY2(t.level_db == expected[i].level_db, qPrintable(where));
    QVERIFY2(t.moved == expected[i].moved, qPrintable(where + " moved"));
    QVERIFY2(t.reversal == expected[i].reversal, qPrintable(where + " reversal"));
    QVERIFY2(t.next_level_db == expected[i].next_db, qPrintable(where + " next level"));
  }
}

}  // namespace

void TestStaircase::thesis_rules_stop_on_reversals() {
  UpDownStaircase s = UpDownStaircase::create(thesis_staircase_config(0.0)).value();
  // Start 0 dB, step 0.5, 1-up/1-down, "no" at 0 dB holds.
  //  1: 0.00 no  -> at 0 dB: nothing changes, not a move, not a reversal   next 0.00
  //  2: 0.00 yes -> first move (up), never a reversal                      next 0.50
  //  3: 0.50 yes -> up                                                     next 1.00
  //  4: 1.00 yes -> up                                                     next 1.50
  //  5: 1.50 no  -> down: reversal 1 at 1.50; step halves to 0.25 now      next 1.25
  //  6: 1.25 no  -> down                                                   next 1.00
  //  7: 1.00 yes -> up: reversal 2 at 1.00                                 next 1.25
  //  8: 1.25 no  -> reversal 3 at 1.25                                     next 1.00
  //  9: 1.00 no  -> down                                                   next 0.75
  // 10: 0.75 yes -> reversal 4 at 0.75                                     next 1.00
  // 11: 1.00 no  -> reversal 5 at 1.00                                     next 0.75
  // 12: 0.75 yes -> reversal 6 at 0.75                                     next 1.00
  // 13: 1.00 no  -> reversal 7 at 1.00: 7 reversals, the staircase ends    next 0.75
  play_and_check(s, {{0.0, N, false, false, 0.0},
                     {0.0, Y, true, false, 0.5},
                     {0.5, Y, true, false, 1.0},
                     {1.0, Y, true, false, 1.5},
                     {1.5, N, true, true, 1.25},
                     {1.25, N, true, false, 1.0},
                     {1.0, Y, true, true, 1.25},
                     {1.25, N, true, true, 1.0},
                     {1.0, N, true, false, 0.75},
                     {0.75, Y, true, true, 1.0},
                     {1.0, N, true, true, 0.75},
                     {0.75, Y, true, true, 1.0},
                     {1.0, N, true, true, 0.75}});
  QVERIFY(s.finished());
  QCOMPARE(s.trials().size(), std::size_t{13});
  const std::vector<double> reversals{1.5, 1.0, 1.25, 0.75, 1.0, 0.75, 1.0};
  QCOMPARE(s.reversal_levels_db(), reversals);
  // Last 4 reversals 0.75, 1.0, 0.75, 1.0: mean 0.875; deviations +-0.125, sample variance
  // 4 * 0.015625 / 3 = 0.0208333, sd 0.1443376, se = sd / sqrt(4) = 0.0721688.
  const JndEstimate e = estimate_from_reversals(s, 4).value();
  QCOMPARE(e.jnd_db, 0.875);
  QVERIFY(std::abs(e.se_db - 0.0721688) < 1e-6);
  QCOMPARE(e.trials, 13);
}

void TestStaircase::thesis_rules_stop_on_trials_and_no_at_zero() {
  UpDownStaircase s = UpDownStaircase::create(thesis_staircase_config(9.0)).value();
  // Always "no" from 9 dB: trials 1..18 present 9.0, 8.5, ..., 0.5 (9 - 0.5 (n - 1)), each a
  // move down with no reversal (the direction never changes). Trials 19 and 20 present 0 dB:
  // "no" at 0 dB changes nothing. After 20 trials the staircase ends with 0 reversals.
  for (int n = 1; n <= 20; ++n) {
    QVERIFY(!s.finished());
    const double expected = n <= 19 ? 9.0 - 0.5 * (n - 1) : 0.0;
    QCOMPARE(s.current_level_db(), expected);
    s.record(N);
    QCOMPARE(s.trials().back().moved, n <= 18);
    QVERIFY(!s.trials().back().reversal);
  }
  QVERIFY(s.finished());
  QVERIFY(s.reversal_levels_db().empty());
  QCOMPARE(s.current_step_db(), 0.5);  // never halved: no reversal
  QCOMPARE(s.end(), StaircaseEnd::stop_rule);
  // With no reversal the answers never crossed: the JND lies below the lowest level
  // presented (censored), without a standard error.
  const JndEstimate e = estimate_from_reversals(s, 4).value();
  QCOMPARE(e.jnd_db, 0.0);
  QVERIFY(std::isnan(e.se_db));
  QCOMPARE(e.censoring, Censoring::below);
}

void TestStaircase::hold_at_floor_keeps_direction() {
  UpDownStaircase s = UpDownStaircase::create(thesis_staircase_config(1.0)).value();
  // 1: 1.0 no  -> down (first move)                          next 0.5
  // 2: 0.5 no  -> down                                       next 0.0
  // 3: 0.0 no  -> held: the direction stays "down"           next 0.0
  // 4: 0.0 yes -> up, which reverses "down": reversal at 0.0, step 0.25 already
  //               applies to this move                       next 0.25
  play_and_check(s, {{1.0, N, true, false, 0.5},
                     {0.5, N, true, false, 0.0},
                     {0.0, N, false, false, 0.0},
                     {0.0, Y, true, true, 0.25}});
  QCOMPARE(s.reversal_levels_db(), std::vector<double>{0.0});
}

void TestStaircase::three_down_one_up_three_steps_stop_all() {
  StaircaseConfig c;
  c.start_db = 5.0;
  c.step_sizes_db = {1.0, 0.5, 0.25};
  c.n_up = 1;
  c.n_down = 3;  // three consecutive "no" step down
  c.min_db = 0.0;
  c.max_db = 10.0;
  c.at_bound = BoundRule::clamp;
  c.stop_reversals = 4;
  c.stop_trials = 10;
  c.stop = StopRule::all;
  UpDownStaircase s = UpDownStaircase::create(c).value();
  //  1: 5.00 no  -> before any reversal every answer moves: down, step 1    next 4.00
  //  2: 4.00 no  -> down                                                    next 3.00
  //  3: 3.00 yes -> up: reversal 1 at 3.00, step becomes 0.5 for this move  next 3.50
  //  Now 3-down/1-up; the count restarts after each move.
  //  4: 3.50 no  -> 1 "no"                                                  next 3.50
  //  5: 3.50 no  -> 2 "no"                                                  next 3.50
  //  6: 3.50 no  -> 3 "no": down, reversal 2 at 3.50, step 0.25             next 3.25
  //  7: 3.25 yes -> 1 "yes" = n-up: up, reversal 3 at 3.25, step stays 0.25 next 3.50
  //  8: 3.50 no  -> 1 "no"                                                  next 3.50
  //  9: 3.50 yes -> the answer changed: up, same direction, no reversal     next 3.75
  // 10: 3.75 no  -> 1 "no"; 10 trials reached but only 3 reversals: "all" goes on
  // 11: 3.75 no  -> 2 "no"                                                  next 3.75
  // 12: 3.75 no  -> 3 "no": down, reversal 4 at 3.75: 4 reversals and >= 10 trials: ends
  play_and_check(s, {{5.0, N, true, false, 4.0},
                     {4.0, N, true, false, 3.0},
                     {3.0, Y, true, true, 3.5},
                     {3.5, N, false, false, 3.5},
                     {3.5, N, false, false, 3.5},
                     {3.5, N, true, true, 3.25},
                     {3.25, Y, true, true, 3.5},
                     {3.5, N, false, false, 3.5},
                     {3.5, Y, true, false, 3.75},
                     {3.75, N, false, false, 3.75},
                     {3.75, N, false, false, 3.75},
                     {3.75, N, true, true, 3.5}});
  QVERIFY(s.finished());
  QCOMPARE(s.reversal_levels_db(), (std::vector<double>{3.0, 3.5, 3.25, 3.75}));
  // Mean of the last 3: (3.5 + 3.25 + 3.75) / 3 = 3.5.
  QCOMPARE(estimate_from_reversals(s, 3).value().jnd_db, 3.5);
}

void TestStaircase::same_answers_with_stop_any() {
  StaircaseConfig c;
  c.start_db = 5.0;
  c.step_sizes_db = {1.0, 0.5, 0.25};
  c.n_down = 3;
  c.max_db = 10.0;
  c.stop_reversals = 4;
  c.stop_trials = 10;
  c.stop = StopRule::any;
  UpDownStaircase s = UpDownStaircase::create(c).value();
  // The sequence above: with "any" the 10-trial criterion ends it after trial 10, with the
  // 3 reversals of trials 3, 6 and 7.
  for (const Answer a : {N, N, Y, N, N, N, Y, N, Y, N}) {
    QVERIFY(!s.finished());
    s.record(a);
  }
  QVERIFY(s.finished());
  QCOMPARE(s.reversal_levels_db(), (std::vector<double>{3.0, 3.5, 3.25}));
}

void TestStaircase::clamp_counts_the_move_hold_does_not() {
  StaircaseConfig c;
  c.start_db = 1.5;
  c.step_sizes_db = {1.0};
  c.min_db = 0.0;
  c.max_db = 2.0;
  c.stop_trials = 3;
  c.stop_reversals = 0;
  c.at_bound = BoundRule::clamp;
  UpDownStaircase clamp = UpDownStaircase::create(c).value();
  // clamp: 1.5 yes -> 2.5 clamped to 2.0; 2.0 yes -> up again, clamped, still a move;
  //        2.0 no -> down reverses "up": reversal at 2.0, next 1.0.
  play_and_check(
      clamp, {{1.5, Y, true, false, 2.0}, {2.0, Y, true, false, 2.0}, {2.0, N, true, true, 1.0}});
  c.at_bound = BoundRule::hold;
  UpDownStaircase hold = UpDownStaircase::create(c).value();
  // hold: the second "yes" at the 2.0 ceiling is not a move; the "no" is still a reversal
  //       since the last move was up.
  play_and_check(
      hold, {{1.5, Y, true, false, 2.0}, {2.0, Y, false, false, 2.0}, {2.0, N, true, true, 1.0}});
}

void TestStaircase::reversal_estimate_with_few_reversals() {
  UpDownStaircase s = UpDownStaircase::create(thesis_staircase_config(2.0)).value();
  // 2.0 yes -> 2.5; 2.5 no -> reversal at 2.5 -> 2.25; 2.25 yes -> reversal at 2.25 -> 2.5.
  for (const Answer a : {Y, N, Y})
    s.record(a);
  // Two reversals, k = 4: the mean of those there are, (2.5 + 2.25) / 2 = 2.375;
  // sd = |2.5 - 2.25| / sqrt(2) = 0.1767767, se = sd / sqrt(2) = 0.125.
  const JndEstimate e = estimate_from_reversals(s, 4).value();
  QCOMPARE(e.jnd_db, 2.375);
  QVERIFY(std::abs(e.se_db - 0.125) < 1e-12);
  // k = 1: the last reversal only, no standard error.
  const JndEstimate last = estimate_from_reversals(s, 1).value();
  QCOMPARE(last.jnd_db, 2.25);
  QVERIFY(std::isnan(last.se_db));
  QVERIFY(!estimate_from_reversals(s, 0).ok());
  const UpDownStaircase fresh = UpDownStaircase::create(thesis_staircase_config(2.0)).value();
  QVERIFY(!estimate_from_reversals(fresh, 4).ok());
}

void TestStaircase::bad_configurations_are_refused() {
  auto refused = [](auto change) {
    StaircaseConfig c = thesis_staircase_config(9.0);
    change(c);
    return !UpDownStaircase::create(c).ok();
  };
  QVERIFY(refused([](StaircaseConfig& c) { c.step_sizes_db.clear(); }));
  QVERIFY(refused([](StaircaseConfig& c) { c.step_sizes_db = {0.5, 0.0}; }));
  QVERIFY(refused([](StaircaseConfig& c) { c.step_sizes_db = {-0.5}; }));
  QVERIFY(refused([](StaircaseConfig& c) { c.n_up = 0; }));
  QVERIFY(refused([](StaircaseConfig& c) { c.n_down = 0; }));
  QVERIFY(refused([](StaircaseConfig& c) { c.min_db = 5.0, c.max_db = 1.0; }));
  QVERIFY(refused([](StaircaseConfig& c) { c.start_db = -1.0; }));
  QVERIFY(refused([](StaircaseConfig& c) { c.max_db = 8.0; }));  // start 9 above max
  QVERIFY(refused([](StaircaseConfig& c) { c.stop_reversals = 0, c.stop_trials = 0; }));
  QVERIFY(refused([](StaircaseConfig& c) { c.stop_trials = -1; }));
  QVERIFY(refused([](StaircaseConfig& c) { c.max_db = std::numeric_limits<double>::infinity(); }));
  QVERIFY(refused([](StaircaseConfig& c) { c.min_db = std::nan(""); }));
  QVERIFY(refused([](StaircaseConfig& c) { c.max_trials = 0; }));
  QVERIFY(refused([](StaircaseConfig& c) { c.stop_trials = 201; }));  // above the cap of 200
  QVERIFY(refused([](StaircaseConfig& c) { c.stop_at_bound = -1; }));
  QVERIFY(!refused([](StaircaseConfig&) {}));
  QVERIFY(!refused([](StaircaseConfig& c) { c.stop_trials = 200; }));
}

void TestStaircase::every_run_ends_whatever_the_answers() {
  // The thesis staircase from 9 dB (maximum 20 dB, cap 200 trials, 5 answers past a bound
  // end it) with a patient who always answers the same, under both stop and bound rules.
  struct Case {
    Answer answer;
    StopRule stop;
    StaircaseEnd end;
    int trials;
    double last_level_db;
  };
  // Always "yes" with "any": 9, 9.5, ..., 18.5 dB, then the 20-trial rule. With "all" (7
  // reversals never come): 20 dB at trial 23 (9 + 0.5 x 22), "yes" there 5 times: trial 27.
  // Always "no": 9 down to 0 dB at trial 19 (9 - 0.5 x 18); "any" ends at trial 20, "all"
  // after the fifth "no" at 0 dB, trial 23.
  const Case cases[] = {{Y, StopRule::any, StaircaseEnd::stop_rule, 20, 18.5},
                        {Y, StopRule::all, StaircaseEnd::at_maximum, 27, 20.0},
                        {N, StopRule::any, StaircaseEnd::stop_rule, 20, 0.0},
                        {N, StopRule::all, StaircaseEnd::at_minimum, 23, 0.0}};
  for (const BoundRule bound : {BoundRule::hold, BoundRule::clamp}) {
    for (const Case& c : cases) {
      StaircaseConfig config = thesis_staircase_config(9.0);
      config.stop = c.stop;
      config.at_bound = bound;
      UpDownStaircase s = UpDownStaircase::create(config).value();
      int trials = 0;
      while (!s.finished() && trials < 100000) {
        QVERIFY(s.current_level_db() >= 0.0 && s.current_level_db() <= kDefaultMaxLevelDb);
        s.record(c.answer);
        ++trials;
      }
      const QString where = QString("always %1, stop %2, %3")
                                .arg(c.answer == Y ? "yes" : "no")
                                .arg(c.stop == StopRule::any ? "any" : "all")
                                .arg(bound == BoundRule::hold ? "hold" : "clamp");
      QVERIFY2(s.end() == c.end, qPrintable(where));
      QVERIFY2(trials == c.trials, qPrintable(where + QString(": %1 trials").arg(trials)));
      QCOMPARE(s.trials().back().level_db, c.last_level_db);
      const JndEstimate e = estimate_from_reversals(s, 4).value();
      QVERIFY2(e.censoring == (c.answer == Y ? Censoring::above : Censoring::below),
               qPrintable(where));
      QCOMPARE(e.jnd_db, c.last_level_db);
      QVERIFY(std::isnan(e.se_db));
      const QString why = QString::fromStdString(describe_end(s));
      QVERIFY2(c.end != StaircaseEnd::at_maximum || why.contains("more than the maximum 20 dB"),
               qPrintable(why));
      QVERIFY2(c.end != StaircaseEnd::at_minimum || why.contains("less than the minimum 0 dB"),
               qPrintable(why));
      QVERIFY2(c.end != StaircaseEnd::stop_rule || why.startsWith("stop rule met"),
               qPrintable(why));
    }
  }
}

void TestStaircase::the_trial_cap_ends_what_the_stop_rule_cannot() {
  // Answers alternating yes/no reverse on every trial after the first, but 500 reversals
  // with "all" cannot come before the cap of 200 trials.
  StaircaseConfig config = thesis_staircase_config(3.0);
  config.stop_reversals = 500;
  config.stop = StopRule::all;
  UpDownStaircase s = UpDownStaircase::create(config).value();
  int trials = 0;
  while (!s.finished() && trials < 100000)
    s.record(trials++ % 2 == 0 ? Y : N);
  QCOMPARE(trials, 200);
  QCOMPARE(s.end(), StaircaseEnd::trial_cap);
  QCOMPARE(s.reversal_levels_db().size(), std::size_t{199});
  QVERIFY(QString::fromStdString(describe_end(s)).contains("cap of 200 trials"));
  // Located, not censored: the answers cross on every trial.
  QCOMPARE(estimate_from_reversals(s, 4).value().censoring, Censoring::none);
  // With the stop at a bound turned off, always "yes" climbs to the maximum and stays there
  // until the cap.
  config = thesis_staircase_config(9.0);
  config.stop = StopRule::all;
  config.stop_at_bound = 0;
  config.max_trials = 60;
  UpDownStaircase capped = UpDownStaircase::create(config).value();
  trials = 0;
  while (!capped.finished() && trials < 100000) {
    capped.record(Y);
    ++trials;
  }
  QCOMPARE(trials, 60);
  QCOMPARE(capped.end(), StaircaseEnd::trial_cap);
  QCOMPARE(capped.current_level_db(), 20.0);
  const JndEstimate e = estimate_from_reversals(capped, 4).value();
  QCOMPARE(e.censoring, Censoring::above);
  QCOMPARE(e.jnd_db, 20.0);
}

void TestStaircase::uncrossed_answers_give_a_censored_estimate() {
  // Reversals, then the answers push at the ceiling: 5 "yes" at 4 dB end the run, censored
  // above 4 dB even though the earlier reversals had a mean.
  StaircaseConfig config = thesis_staircase_config(3.0);
  config.max_db = 4.0;
  UpDownStaircase s = UpDownStaircase::create(config).value();
  // 3.0 no -> 2.5; 2.5 yes (reversal) -> 2.75; then yes x 5 -> 3.0, 3.25, 3.5, 3.75, 4.0;
  // then yes x 5 at 4.0.
  for (const Answer a : {N, Y, Y, Y, Y, Y, Y, Y, Y, Y, Y, Y}) {
    QVERIFY(!s.finished());
    s.record(a);
  }
  QVERIFY(s.finished());
  QCOMPARE(s.end(), StaircaseEnd::at_maximum);
  const JndEstimate e = estimate_from_reversals(s, 4).value();
  QCOMPARE(e.censoring, Censoring::above);
  QCOMPARE(e.jnd_db, 4.0);
  // A pause in the pushing (a "no" at the ceiling) restarts the count.
  UpDownStaircase t = UpDownStaircase::create(config).value();
  for (const Answer a : {N, Y, Y, Y, Y, Y, Y, Y, Y, Y, N})
    t.record(a);
  QVERIFY(!t.finished());
  // The first answer alone: "no" from the start, held at 0 dB (no move at all).
  StaircaseConfig floor = thesis_staircase_config(0.0);
  UpDownStaircase u = UpDownStaircase::create(floor).value();
  u.record(N);
  const JndEstimate f = estimate_from_reversals(u, 4).value();
  QCOMPARE(f.censoring, Censoring::below);
  QCOMPARE(f.jnd_db, 0.0);
  // Always "yes" from 0 dB: above the highest level presented.
  UpDownStaircase v = UpDownStaircase::create(floor).value();
  for (int i = 0; i < 5; ++i)
    v.record(Y);
  QCOMPARE(estimate_from_reversals(v, 4).value().censoring, Censoring::above);
  QCOMPARE(estimate_from_reversals(v, 4).value().jnd_db, 2.0);
}

QTEST_APPLESS_MAIN(TestStaircase)
#include "test_staircase.moc"
