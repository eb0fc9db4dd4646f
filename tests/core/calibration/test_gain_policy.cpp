// The per-session gain policy: hand-checked decisions for each policy, a censored JND used
// only as far as it is sure to go unnoticed, the safety limits over random histories, and
// clear refusals.
#include <QtTest>

#include <cmath>
#include <vector>

#include "egoreach/core/calibration/gain_policy.h"
#include "egoreach/core/calibration/seeded_rng.h"

using namespace egoreach::calibration;

class TestGainPolicy : public QObject {
  Q_OBJECT
 private slots:
  void jnd_relative_uses_a_fraction_of_the_jnd();
  void jnd_relative_without_calibration_refuses();
  void hindrance_jnd_gives_a_negative_gain();
  void censored_jnd_is_used_conservatively();
  void performance_policy_follows_success_rate();
  void first_session_change_counts_from_zero();
  void limits_always_hold_over_random_histories();
  void tightened_limits_take_precedence();
  void bad_inputs_are_refused();
};

namespace {

bool contains(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

double input(const GainDecision& d, const std::string& name) {
  for (const NamedValue& v : d.inputs) {
    if (v.name == name)
      return v.value;
  }
  return NAN;
}

}  // namespace

void TestGainPolicy::jnd_relative_uses_a_fraction_of_the_jnd() {
  GainInputs inputs;
  inputs.amplification_jnd_db = 3.0;
  inputs.history = {{2.0, 20, 14}};
  const GainDecision d = decide_session_gain(JndRelativeGainPolicy{DistortionSign::amplify, 0.8},
                                             SafetyLimits{}, inputs)
                             .value();
  // 0.8 x 3.0 dB = 2.4 dB; change from 2.0 dB is 0.4 dB < 1 dB; below the +6 dB cap.
  QVERIFY(std::abs(d.gain_db - 2.4) < 1e-12);
  QVERIFY(!d.limited);
  QCOMPARE(d.policy, std::string("jnd-relative"));
  QCOMPARE(input(d, "amplification_jnd"), 3.0);
  QCOMPARE(input(d, "fraction_of_jnd"), 0.8);
  QCOMPARE(input(d, "previous_gain"), 2.0);
  // Factors: 10^(2.4/10) = 1.738 -> x1.7; 10^(3/10) = 1.995 -> x2.0; 10^(6/10) = 3.98 -> x4.0;
  // -3 dB: 10^(-0.3) = 0.501 -> x0.50.
  QVERIFY2(contains(d.reason, "+2.4 dB (x1.7)"), d.reason.c_str());
  QVERIFY2(contains(d.reason, "80 % of the amplification JND 3.0 dB (x2.0)"), d.reason.c_str());
  QVERIFY2(contains(d.reason, "+6.0 dB (x4.0)"), d.reason.c_str());
  QVERIFY2(contains(d.reason, "-3.0 dB (x0.50)"), d.reason.c_str());
}

void TestGainPolicy::jnd_relative_without_calibration_refuses() {
  GainInputs inputs;
  inputs.hindrance_jnd_db = 1.0;  // only the other sign is calibrated
  const auto d = decide_session_gain(JndRelativeGainPolicy{}, SafetyLimits{}, inputs);
  QVERIFY(!d.ok());
  QVERIFY2(contains(d.error(), "no calibrated amplification JND"), d.error().c_str());
  QVERIFY2(contains(d.error(), "calibration"), d.error().c_str());
}

void TestGainPolicy::hindrance_jnd_gives_a_negative_gain() {
  GainInputs inputs;
  inputs.hindrance_jnd_db = 2.0;
  inputs.history = {{-1.0, 20, 10}};
  const GainDecision d = decide_session_gain(JndRelativeGainPolicy{DistortionSign::hinder, 0.5},
                                             SafetyLimits{}, inputs)
                             .value();
  // -(0.5 x 2.0) = -1.0 dB: no change from the previous session.
  QCOMPARE(d.gain_db, -1.0);
  QVERIFY2(contains(d.reason, "-1.0 dB (x0.79)"), d.reason.c_str());  // 10^-0.1 = 0.794
}

void TestGainPolicy::censored_jnd_is_used_conservatively() {
  const JndRelativeGainPolicy policy{DistortionSign::amplify, 0.8};
  const SafetyLimits wide{9.0, 3.0, 9.0};
  // Censored above 4 dB (nothing noticed up to 4 dB): 80 % of the bound, 3.2 dB, below the
  // unknown JND; the reason says it is a bound.
  GainInputs above;
  above.amplification_jnd_db = 4.0;
  above.amplification_jnd_censoring = Censoring::above;
  const GainDecision a = decide_session_gain(policy, wide, above).value();
  QVERIFY(std::abs(a.gain_db - 3.2) < 1e-12);
  QVERIFY2(contains(a.reason, "JND is above 4.0 dB (x2.5)"), a.reason.c_str());
  QVERIFY2(contains(a.reason, "stays below the JND"), a.reason.c_str());
  QCOMPARE(input(a, "amplification_jnd_censored_above"), 1.0);
  // Censored below 1.5 dB (noticed down to there): no positive gain is known to go
  // unnoticed, 0 dB, whatever the fraction; the reason says why and what to do.
  GainInputs below;
  below.amplification_jnd_db = 1.5;
  below.amplification_jnd_censoring = Censoring::below;
  below.history = {{1.0, 20, 10}};
  for (const double fraction : {0.1, 0.8, 1.0}) {
    const GainDecision b =
        decide_session_gain(JndRelativeGainPolicy{DistortionSign::amplify, fraction}, wide, below)
            .value();
    QCOMPARE(b.gain_db, 0.0);
    QCOMPARE(b.proposed_gain_db, 0.0);
    QVERIFY2(contains(b.reason, "JND is below 1.5 dB (x1.4)"), b.reason.c_str());
    QVERIFY2(contains(b.reason, "until a calibration locates the JND"), b.reason.c_str());
    QCOMPARE(input(b, "amplification_jnd_censored_below"), 1.0);
  }
  // The change limit still applies: from +2 dB with 1 dB per session, +1 dB this session.
  below.history = {{2.0, 20, 10}};
  const GainDecision c = decide_session_gain(policy, SafetyLimits{}, below).value();
  QCOMPARE(c.gain_db, 1.0);
  // A hindrance JND censored above: a negative gain of 80 % of the bound.
  GainInputs hinder;
  hinder.hindrance_jnd_db = 2.0;
  hinder.hindrance_jnd_censoring = Censoring::above;
  hinder.amplification_jnd_censoring = Censoring::below;  // the other sign's flag is not read
  const GainDecision h =
      decide_session_gain(JndRelativeGainPolicy{DistortionSign::hinder, 0.8}, wide, hinder).value();
  QVERIFY(std::abs(h.gain_db + 1.6) < 1e-12);
  // Over random bounds and fractions: censored above never proposes more than the bound,
  // censored below never anything but 0 dB.
  SeededRng rng(77);
  for (int i = 0; i < 2000; ++i) {
    GainInputs inputs;
    inputs.amplification_jnd_db = rng.uniform(0.0, 12.0);
    inputs.amplification_jnd_censoring = rng.index(2) == 0 ? Censoring::above : Censoring::below;
    const double fraction = rng.uniform(0.0, 1.0);
    const GainDecision d =
        decide_session_gain(JndRelativeGainPolicy{DistortionSign::amplify, fraction},
                            SafetyLimits{20.0, 3.0, 20.0}, inputs)
            .value();
    if (inputs.amplification_jnd_censoring == Censoring::above)
      QVERIFY(d.gain_db <= *inputs.amplification_jnd_db * fraction + 1e-12);
    else
      QCOMPARE(d.gain_db, 0.0);
  }
}

void TestGainPolicy::performance_policy_follows_success_rate() {
  const PerformanceGainPolicy policy{0.7, 0.1, 0.5, 0.0, 5};
  auto after = [&](int trials, int successes) {
    GainInputs inputs;
    inputs.history = {{0.0, 10, 7}, {1.0, trials, successes}};
    return decide_session_gain(policy, SafetyLimits{}, inputs).value();
  };
  // 5/10 = 50 % < 60 %: more help, 1.0 + 0.5; 9/10 = 90 % > 80 %: less help, 1.0 - 0.5;
  // 7/10 on target and 2/3 with too few trials: unchanged.
  QCOMPARE(after(10, 5).gain_db, 1.5);
  QCOMPARE(after(10, 9).gain_db, 0.5);
  QCOMPARE(after(10, 7).gain_db, 1.0);
  QCOMPARE(after(3, 2).gain_db, 1.0);
  QCOMPARE(input(after(10, 5), "last_session_success_rate"), 0.5);
  QVERIFY2(contains(after(10, 5).reason, "success 50 %"), after(10, 5).reason.c_str());
  QVERIFY2(contains(after(3, 2).reason, "too few"), after(3, 2).reason.c_str());
  // No history: the initial gain.
  QCOMPARE(decide_session_gain(policy, SafetyLimits{}, GainInputs{}).value().gain_db, 0.0);
}

void TestGainPolicy::first_session_change_counts_from_zero() {
  // Fixed +4 dB with at most 1 dB change: the first session starts at +1 dB, the next at +2.
  const SafetyLimits limits{6.0, 3.0, 1.0};
  const GainDecision first = decide_session_gain(FixedGainPolicy{4.0}, limits, {}).value();
  QCOMPARE(first.gain_db, 1.0);
  QCOMPARE(first.proposed_gain_db, 4.0);
  QVERIFY(first.limited);
  QVERIFY2(contains(first.reason, "maximum change of 1.0 dB (x1.3)"), first.reason.c_str());
  GainInputs inputs;
  inputs.history = {{first.gain_db, 20, 15}};
  QCOMPARE(decide_session_gain(FixedGainPolicy{4.0}, limits, inputs).value().gain_db, 2.0);
}

void TestGainPolicy::limits_always_hold_over_random_histories() {
  // 3000 random patients: random limits, policy, JNDs and 1-12 sessions, each session's
  // gain the previous decision, except that 1 session in 5 ran at an arbitrary gain in
  // [-15, 15] dB (e.g. under older, wider limits). Every decision must stay within
  // [-hindrance, +amplification], and within max_change of the previous gain (0 dB before
  // the first session) whenever that previous gain is itself inside the limits.
  SeededRng rng(31337);
  for (int patient = 0; patient < 3000; ++patient) {
    const SafetyLimits limits{rng.uniform(0.0, 9.0), rng.uniform(0.0, 6.0), rng.uniform(0.05, 3.0)};
    GainPolicy policy;
    switch (rng.index(3)) {
      case 0:
        policy = FixedGainPolicy{rng.uniform(-15.0, 15.0)};
        break;
      case 1:
        policy = JndRelativeGainPolicy{
            rng.index(2) == 0 ? DistortionSign::amplify : DistortionSign::hinder,
            rng.uniform(0.0, 1.0)};
        break;
      default:
        policy = PerformanceGainPolicy{rng.uniform(0.3, 0.9), rng.uniform(0.0, 0.2),
                                       rng.uniform(0.1, 4.0), rng.uniform(-12.0, 12.0),
                                       static_cast<int>(rng.index(8))};
    }
    GainInputs inputs;
    inputs.amplification_jnd_db = rng.uniform(0.0, 12.0);
    inputs.hindrance_jnd_db = rng.uniform(0.0, 12.0);
    const std::size_t sessions = 1 + rng.index(12);
    for (std::size_t s = 0; s < sessions; ++s) {
      const GainDecision d = decide_session_gain(policy, limits, inputs).value();
      const double previous = inputs.history.empty() ? 0.0 : inputs.history.back().gain_db;
      QVERIFY(d.gain_db <= limits.max_amplification_db + 1e-12);
      QVERIFY(d.gain_db >= -limits.max_hindrance_db - 1e-12);
      if (previous <= limits.max_amplification_db && previous >= -limits.max_hindrance_db) {
        QVERIFY(std::abs(d.gain_db - previous) <= limits.max_change_db + 1e-12);
      }
      QVERIFY(d.limited == (d.gain_db != d.proposed_gain_db));
      QVERIFY(!d.reason.empty());
      const int trials = static_cast<int>(rng.index(30));
      const int successes =
          trials == 0 ? 0 : static_cast<int>(rng.index(static_cast<std::size_t>(trials) + 1));
      const double used = rng.index(5) == 0 ? rng.uniform(-15.0, 15.0) : d.gain_db;
      inputs.history.push_back({used, trials, successes});
    }
  }
}

void TestGainPolicy::tightened_limits_take_precedence() {
  // The last session ran at +5 dB; the therapist now allows at most +2 dB and 1 dB change:
  // the absolute cap wins (+2 dB, a 3 dB change) and the reason says why.
  GainInputs inputs;
  inputs.history = {{5.0, 20, 10}};
  const GainDecision d =
      decide_session_gain(FixedGainPolicy{5.0}, SafetyLimits{2.0, 3.0, 1.0}, inputs).value();
  QCOMPARE(d.gain_db, 2.0);
  QVERIFY(d.limited);
  QVERIFY2(contains(d.reason, "capped at the maximum amplification +2.0 dB (x1.6)"),
           d.reason.c_str());
  QVERIFY2(contains(d.reason, "take precedence"), d.reason.c_str());
}

void TestGainPolicy::bad_inputs_are_refused() {
  QVERIFY(!decide_session_gain(FixedGainPolicy{1.0}, SafetyLimits{-1.0, 3.0, 1.0}, {}).ok());
  QVERIFY(!decide_session_gain(FixedGainPolicy{1.0}, SafetyLimits{6.0, 3.0, 0.0}, {}).ok());
  QVERIFY(!decide_session_gain(FixedGainPolicy{NAN}, SafetyLimits{}, {}).ok());
  GainInputs inputs;
  inputs.amplification_jnd_db = 2.0;
  QVERIFY(!decide_session_gain(JndRelativeGainPolicy{DistortionSign::amplify, 1.5}, SafetyLimits{},
                               inputs)
               .ok());
  inputs.history = {{0.0, 5, 6}};  // more successes than trials
  const auto d = decide_session_gain(FixedGainPolicy{1.0}, SafetyLimits{}, inputs);
  QVERIFY(!d.ok());
  QVERIFY2(contains(d.error(), "entry 1"), d.error().c_str());
  QVERIFY(
      !decide_session_gain(PerformanceGainPolicy{1.2, 0.1, 0.5, 0.0, 5}, SafetyLimits{}, {}).ok());
}

QTEST_APPLESS_MAIN(TestGainPolicy)
#include "test_gain_policy.moc"
