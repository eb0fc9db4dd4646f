// Scoring of every built-in instrument (core/instruments/scoring.h) on the shipped
// definitions: hand-computed cases, the minimum and maximum possible scores, reversed
// items, ARAT's hierarchical credits, and 20,000 random answer sets per instrument
// against a reference written here from the published scoring rules
// (../shared/instruments.md), not from the definitions; then every kind of invalid
// answer, each refused naming the item.
#include <QtTest>

#include <random>

#include "built_in_instruments.h"
#include "egoreach/core/instruments/scoring.h"

using namespace egoreach;
using namespace egoreach::instruments;
using namespace egoreach::test;

namespace {

std::map<std::string, double> scores_of(const Instrument& in, const Answers& answers) {
  auto scored = score_answers(in, answers);
  if (!scored)
    qFatal("%s", scored.error().c_str());
  std::map<std::string, double> out;
  for (const NamedScore& s : scored.value().scores)
    out[s.id] = s.value;
  return out;
}

// Answers in item order.
Answers in_order(const Instrument& in, const std::vector<int>& values) {
  Answers out;
  for (std::size_t k = 0; k < values.size(); ++k)
    out[in.items.at(k).id] = values[k];
  return out;
}

std::vector<int> uniform(std::size_t n, int value) {
  return std::vector<int>(n, value);
}

double mean(const std::vector<int>& v, const std::vector<int>& indices) {
  double s = 0;
  for (int i : indices)
    s += v[static_cast<std::size_t>(i)];
  return s / static_cast<double>(indices.size());
}

// The references, from the published rules.
std::map<std::string, double> sus_reference(const std::vector<int>& x) {
  double sum = 0;
  for (int k = 0; k < 10; ++k)
    sum += k % 2 == 0 ? x[k] - 1 : 5 - x[k];  // item k + 1: odd items positive
  return {{"total", 2.5 * sum}};
}

std::map<std::string, double> veq_reference(const std::vector<int>& x) {
  return {{"ownership", mean(x, {0, 1, 2, 3})},
          {"agency", mean(x, {4, 5, 6, 7})},
          {"change", mean(x, {8, 9, 10, 11})}};
}

std::map<std::string, double> aeq_reference(const std::vector<int>& x) {
  // Items numbered from 1 as in the questionnaire.
  auto m = [&](std::vector<int> items) {
    for (int& i : items)
      --i;
    return mean(x, items);
  };
  const double appearance = m({1, 2, 3, 4, 5, 6, 9, 16});
  const double response = m({4, 6, 7, 8, 9, 15});
  const double ownership = m({5, 10, 11, 12, 13, 14});
  const double multi = m({3, 12, 13, 14, 15, 16});
  return {{"appearance", appearance},
          {"response", response},
          {"ownership", ownership},
          {"multi_sensory", multi},
          {"embodiment", (appearance + response + ownership + multi) / 4}};
}

std::map<std::string, double> imi_reference(const std::vector<int>& raw) {
  std::vector<int> x = raw;
  for (int reversed : {2, 3, 12, 14, 17, 19, 21})  // ie3 ie4 pc6 ei2 ei5 pt2 pt4
    x[static_cast<std::size_t>(reversed)] = 8 - x[static_cast<std::size_t>(reversed)];
  return {{"interest_enjoyment", mean(x, {0, 1, 2, 3, 4, 5, 6})},
          {"perceived_competence", mean(x, {7, 8, 9, 10, 11, 12})},
          {"effort_importance", mean(x, {13, 14, 15, 16, 17})},
          {"pressure_tension", mean(x, {18, 19, 20, 21, 22})}};
}

std::map<std::string, double> fugl_meyer_reference(const std::vector<int>& x) {
  auto sum = [&](int from, int to) {
    double s = 0;
    for (int k = from; k < to; ++k)
      s += x[static_cast<std::size_t>(k)];
    return s;
  };
  const double a = sum(0, 18), b = sum(18, 23), c = sum(23, 30), d = sum(30, 33);
  return {{"a_shoulder_elbow_forearm", a},
          {"b_wrist", b},
          {"c_hand", c},
          {"d_coordination_speed", d},
          {"total", a + b + c + d}};
}

// ARAT as the therapist scores it: `ability` is what the patient would score on every
// item; the answers entered are those the protocol tests (first item; the second unless
// the first scored 3; the rest unless one of those ended the subtest).
struct AratCase {
  Answers entered;
  std::map<std::string, double> expected;
};
AratCase arat_reference(const Instrument& in, const std::vector<int>& ability) {
  AratCase out;
  const std::vector<std::pair<const char*, int>> subtests = {
      {"grasp", 6}, {"grip", 4}, {"pinch", 6}, {"gross_movement", 3}};
  std::size_t first = 0;
  double total = 0;
  for (const auto& [name, n] : subtests) {
    const auto item = [&](int k) { return in.items[first + static_cast<std::size_t>(k)].id; };
    const auto a = [&](int k) { return ability[first + static_cast<std::size_t>(k)]; };
    double score = 0;
    out.entered[item(0)] = a(0);
    if (a(0) == 3) {
      score = 3.0 * n;
    } else {
      out.entered[item(1)] = a(1);
      if (a(1) == 0) {
        score = a(0);
      } else {
        for (int k = 0; k < n; ++k) {
          out.entered[item(k)] = a(k);
          score += a(k);
        }
      }
    }
    out.expected[name] = score;
    total += score;
    first += static_cast<std::size_t>(n);
  }
  out.expected["total"] = total;
  return out;
}

void compare_scores(const std::map<std::string, double>& got,
                    const std::map<std::string, double>& want, const QString& context) {
  QCOMPARE(got.size(), want.size());
  for (const auto& [id, value] : want) {
    QVERIFY2(got.count(id), qPrintable(context + ": no score " + QString::fromStdString(id)));
    // Means of integers are one division; the references compute the same expression
    // through other groupings, so agree to the last bits.
    QVERIFY2(std::abs(got.at(id) - value) <= 1e-12 * std::max(1.0, std::abs(value)),
             qPrintable(context + ": " + QString::fromStdString(id) + " " +
                        QString::number(got.at(id), 'g', 17) +
                        " != " + QString::number(value, 'g', 17)));
  }
}

std::string error_of(const Instrument& in, const Answers& answers) {
  auto scored = score_answers(in, answers);
  return scored ? std::string() : scored.error();
}

}  // namespace

class TestScoring : public QObject {
  Q_OBJECT
 private slots:
  void sus_hand_computed_and_bounds();
  void veq_hand_computed_and_bounds();
  void aeq_hand_computed_and_bounds();
  void imi_reversed_items_and_bounds();
  void fugl_meyer_sections_and_bounds();
  void arat_hierarchical_credits();
  void box_and_block_per_hand();
  void detection_and_characterisation();
  void random_answers_match_the_references();
  void every_invalid_answer_is_refused_naming_the_item();
  void every_missing_answer_is_refused_naming_the_item();
  void answer_lists();
  void partial_answers_score_the_complete_sections();
  void score_ranges_are_the_published_ranges();
};

void TestScoring::sus_hand_computed_and_bounds() {
  const Instrument& sus = built_in("sus");
  // Best: 5 on odd items, 1 on even items; worst the opposite; neutral 3 everywhere.
  QCOMPARE(scores_of(sus, in_order(sus, {5, 1, 5, 1, 5, 1, 5, 1, 5, 1}))["total"], 100.0);
  QCOMPARE(scores_of(sus, in_order(sus, {1, 5, 1, 5, 1, 5, 1, 5, 1, 5}))["total"], 0.0);
  QCOMPARE(scores_of(sus, in_order(sus, uniform(10, 3)))["total"], 50.0);
  // 4,2,4,2,4,2,4,2,4,2: each term 3 -> 2.5 x 30 = 75. Then 5,2,4,1,3,3,4,2,5,1: odd terms
  // 4+3+2+3+4 = 16, even terms 3+4+2+3+4 = 16 -> 80.
  QCOMPARE(scores_of(sus, in_order(sus, {4, 2, 4, 2, 4, 2, 4, 2, 4, 2}))["total"], 75.0);
  QCOMPARE(scores_of(sus, in_order(sus, {5, 2, 4, 1, 3, 3, 4, 2, 5, 1}))["total"], 80.0);
  // All 5s: odd terms 4 x 5 = 20, even terms 0 -> 50.
  QCOMPARE(scores_of(sus, in_order(sus, uniform(10, 5)))["total"], 50.0);
}

void TestScoring::veq_hand_computed_and_bounds() {
  const Instrument& veq = built_in("veq");
  auto s = scores_of(veq, in_order(veq, {7, 6, 5, 4, 1, 2, 3, 4, 7, 7, 7, 6}));
  QCOMPARE(s["ownership"], 5.5);
  QCOMPARE(s["agency"], 2.5);
  QCOMPARE(s["change"], 6.75);
  QCOMPARE(s.size(), std::size_t{3});  // no total
  for (int bound : {1, 7}) {
    s = scores_of(veq, in_order(veq, uniform(12, bound)));
    for (const char* f : {"ownership", "agency", "change"})
      QCOMPARE(s[f], double(bound));
  }
}

void TestScoring::aeq_hand_computed_and_bounds() {
  const Instrument& aeq = built_in("aeq");
  QVERIFY(!aeq.unconfirmed.empty());
  // q1..q16 = -3, -2, -1, 0, 1, 2, 3, -3, -2, -1, 0, 1, 2, 3, -3, -2.
  std::vector<int> x;
  for (int k = 0; k < 16; ++k)
    x.push_back((k % 7) - 3);
  auto s = scores_of(aeq, in_order(aeq, x));
  // appearance q1-q6, q9, q16: (-3-2-1+0+1+2-2-2)/8 = -7/8
  QCOMPARE(s["appearance"], -0.875);
  // response q4 q6 q7 q8 q9 q15: (0+2+3-3-2-3)/6 = -0.5
  QCOMPARE(s["response"], -0.5);
  // ownership q5 q10-q14: (1-1+0+1+2+3)/6 = 1
  QCOMPARE(s["ownership"], 1.0);
  // multi-sensory q3 q12-q16: (-1+1+2+3-3-2)/6 = 0
  QCOMPARE(s["multi_sensory"], 0.0);
  QCOMPARE(s["embodiment"], (-0.875 - 0.5 + 1.0 + 0.0) / 4);
  for (int bound : {-3, 3}) {
    s = scores_of(aeq, in_order(aeq, uniform(16, bound)));
    for (const auto& [id, v] : s)
      QCOMPARE(v, double(bound));
  }
}

void TestScoring::imi_reversed_items_and_bounds() {
  const Instrument& imi = built_in("imi");
  // All 7s: each subscale's reversed items count 1.
  auto s = scores_of(imi, in_order(imi, uniform(23, 7)));
  QCOMPARE(s["interest_enjoyment"], (5 * 7 + 2 * 1) / 7.0);
  QCOMPARE(s["perceived_competence"], (5 * 7 + 1) / 6.0);
  QCOMPARE(s["effort_importance"], (3 * 7 + 2 * 1) / 5.0);
  QCOMPARE(s["pressure_tension"], (3 * 7 + 2 * 1) / 5.0);
  // The maximum of every subscale: 7 on the items, 1 on the reversed ones; the minimum
  // the opposite.
  std::vector<int> best(23, 7), worst(23, 1);
  for (int r : {2, 3, 12, 14, 17, 19, 21}) {
    best[static_cast<std::size_t>(r)] = 1;
    worst[static_cast<std::size_t>(r)] = 7;
  }
  for (const auto& [id, v] : scores_of(imi, in_order(imi, best)))
    QCOMPARE(v, 7.0);
  for (const auto& [id, v] : scores_of(imi, in_order(imi, worst)))
    QCOMPARE(v, 1.0);
  // Reversal is 8 - x: ie3 = 2 scores 6.
  std::vector<int> mid(23, 4);
  mid[2] = 2;
  QCOMPARE(scores_of(imi, in_order(imi, mid))["interest_enjoyment"], (6 * 4 + 6) / 7.0);
}

void TestScoring::fugl_meyer_sections_and_bounds() {
  const Instrument& fm = built_in("fugl_meyer_ue");
  QCOMPARE(fm.items.size(), std::size_t{33});
  auto s = scores_of(fm, in_order(fm, uniform(33, 2)));
  QCOMPARE(s["a_shoulder_elbow_forearm"], 36.0);
  QCOMPARE(s["b_wrist"], 10.0);
  QCOMPARE(s["c_hand"], 14.0);
  QCOMPARE(s["d_coordination_speed"], 6.0);
  QCOMPARE(s["total"], 66.0);
  s = scores_of(fm, in_order(fm, uniform(33, 0)));
  QCOMPARE(s["total"], 0.0);
  // 1 on A, 2 on B, 0 on C, 1 on D: 18 + 10 + 0 + 3.
  std::vector<int> x(33, 1);
  for (int k = 18; k < 23; ++k)
    x[static_cast<std::size_t>(k)] = 2;
  for (int k = 23; k < 30; ++k)
    x[static_cast<std::size_t>(k)] = 0;
  s = scores_of(fm, in_order(fm, x));
  QCOMPARE(s["a_shoulder_elbow_forearm"], 18.0);
  QCOMPARE(s["b_wrist"], 10.0);
  QCOMPARE(s["c_hand"], 0.0);
  QCOMPARE(s["d_coordination_speed"], 3.0);
  QCOMPARE(s["total"], 31.0);
}

void TestScoring::arat_hierarchical_credits() {
  const Instrument& arat = built_in("arat");
  QCOMPARE(arat.items.size(), std::size_t{19});
  // The maximum from the four first items alone: 3 on each credits the whole subtest.
  Answers top{{"grasp1", 3}, {"grip1", 3}, {"pinch1", 3}, {"gross1", 3}};
  auto scored = score_answers(arat, top);
  QVERIFY(scored.ok());
  QCOMPARE(scored.value().credited.size(), std::size_t{15});
  auto s = scores_of(arat, top);
  QCOMPARE(s["grasp"], 18.0);
  QCOMPARE(s["grip"], 12.0);
  QCOMPARE(s["pinch"], 18.0);
  QCOMPARE(s["gross_movement"], 9.0);
  QCOMPARE(s["total"], 57.0);
  // The minimum: 0 on the first two items of each subtest credits 0 on the rest.
  Answers none{{"grasp1", 0}, {"grasp2", 0}, {"grip1", 0},  {"grip2", 0},
               {"pinch1", 0}, {"pinch2", 0}, {"gross1", 0}, {"gross2", 0}};
  QCOMPARE(scores_of(arat, none)["total"], 0.0);
  // 2 on the first and 0 on the second: the subtest scores the first item's 2.
  Answers mixed = none;
  mixed["grasp1"] = 2;
  QCOMPARE(scores_of(arat, mixed)["grasp"], 2.0);
  // Every item tested: grip 2, 1, 3, 2 = 8 (the first item's 2 credits nothing).
  Answers tested = none;
  tested["grip1"] = 2;
  tested["grip2"] = 1;
  tested["grip3"] = 3;
  tested["grip4"] = 2;
  QCOMPARE(scores_of(arat, tested)["grip"], 8.0);
  QCOMPARE(scores_of(arat, tested)["total"], 8.0);
  // grip1 2, grip2 1 and grip3 missing: not credited, refused naming it.
  tested.erase("grip3");
  QVERIFY(error_of(arat, tested).find("item 'grip3': no answer") != std::string::npos);
  // An answer that contradicts a credit is refused.
  Answers contradiction = top;
  contradiction["grasp4"] = 2;
  const std::string e = error_of(arat, contradiction);
  QVERIFY2(
      e.find("item 'grasp4'") != std::string::npos && e.find("contradicts") != std::string::npos,
      e.c_str());
  // Giving the credited value explicitly is the same as leaving it to the rule.
  Answers explicit_top = top;
  explicit_top["grasp4"] = 3;
  QCOMPARE(scores_of(arat, explicit_top)["total"], 57.0);
}

void TestScoring::box_and_block_per_hand() {
  const Instrument& bbt = built_in("box_and_block");
  auto s = scores_of(bbt, {{"blocks_left", 12}, {"blocks_right", 61}});
  QCOMPARE(s["left"], 12.0);
  QCOMPARE(s["right"], 61.0);
  s = scores_of(bbt, {{"blocks_left", 0}, {"blocks_right", 150}});
  QCOMPARE(s["left"], 0.0);
  QCOMPARE(s["right"], 150.0);
  QVERIFY(error_of(bbt, {{"blocks_left", 151}, {"blocks_right", 3}}).find("item 'blocks_left'") !=
          std::string::npos);
}

void TestScoring::detection_and_characterisation() {
  const Instrument& d = built_in("detection");
  QCOMPARE(scores_of(d, {{"noticed", 1}})["detected"], 1.0);
  QCOMPARE(scores_of(d, {{"noticed", 0}})["detected"], 0.0);
  QVERIFY(!error_of(d, {{"noticed", 2}}).empty());
  const Instrument& c = built_in("characterisation");
  auto scored = score_answers(c, in_order(c, {67, 1, 2, 0, 3}));
  QVERIFY(scored.ok());
  QVERIFY(scored.value().scores.empty());
  QCOMPARE(scored.value().answers.at("age"), 67);
  QVERIFY(error_of(c, in_order(c, {17, 1, 2, 0, 3})).find("item 'age'") != std::string::npos);
  QVERIFY(error_of(c, in_order(c, {40, 4, 2, 0, 3})).find("item 'sex'") != std::string::npos);
}

void TestScoring::random_answers_match_the_references() {
  std::mt19937 rng(17);
  const auto draw = [&](const Instrument& in) {
    std::vector<int> x;
    for (const Item& item : in.items)
      x.push_back(std::uniform_int_distribution<int>(item.min, item.max)(rng));
    return x;
  };
  for (int n = 0; n < 20000; ++n) {
    const QString context = QStringLiteral("case %1").arg(n);
    std::vector<int> x = draw(built_in("sus"));
    auto sus = scores_of(built_in("sus"), in_order(built_in("sus"), x));
    compare_scores(sus, sus_reference(x), "sus " + context);
    QVERIFY(sus["total"] >= 0 && sus["total"] <= 100);
    x = draw(built_in("veq"));
    compare_scores(scores_of(built_in("veq"), in_order(built_in("veq"), x)), veq_reference(x),
                   "veq " + context);
    x = draw(built_in("aeq"));
    compare_scores(scores_of(built_in("aeq"), in_order(built_in("aeq"), x)), aeq_reference(x),
                   "aeq " + context);
    x = draw(built_in("imi"));
    auto imi = scores_of(built_in("imi"), in_order(built_in("imi"), x));
    compare_scores(imi, imi_reference(x), "imi " + context);
    for (const auto& [id, v] : imi)
      QVERIFY(v >= 1 && v <= 7);
    x = draw(built_in("fugl_meyer_ue"));
    auto fm = scores_of(built_in("fugl_meyer_ue"), in_order(built_in("fugl_meyer_ue"), x));
    compare_scores(fm, fugl_meyer_reference(x), "fugl-meyer " + context);
    QVERIFY(fm["total"] >= 0 && fm["total"] <= 66);
    // ARAT abilities biased towards the credits' values, so every branch is common.
    x = draw(built_in("arat"));
    for (int& v : x) {
      const int r = std::uniform_int_distribution<int>(0, 3)(rng);
      v = r == 0 ? 0 : r == 1 ? 3 : v;
    }
    const AratCase arat = arat_reference(built_in("arat"), x);
    auto a = scores_of(built_in("arat"), arat.entered);
    compare_scores(a, arat.expected, "arat " + context);
    QVERIFY(a["total"] >= 0 && a["total"] <= 57);
  }
}

void TestScoring::every_invalid_answer_is_refused_naming_the_item() {
  for (const Instrument& in : built_in_catalogue().all()) {
    Answers valid;
    for (const Item& item : in.items)
      valid[item.id] = item.min;
    QVERIFY2(score_answers(in, valid).ok(), in.id.c_str());
    for (const Item& item : in.items) {
      const std::string name = "item '" + item.id + "'";
      for (double bad : {double(item.min) - 1, double(item.max) + 1, item.min + 0.5,
                         std::numeric_limits<double>::quiet_NaN(),
                         std::numeric_limits<double>::infinity(), -1e300}) {
        Answers a = valid;
        a[item.id] = bad;
        const std::string e = error_of(in, a);
        QVERIFY2(e.find(name) != std::string::npos && e.find(in.id) != std::string::npos,
                 qPrintable(QString::fromStdString(in.id + " " + item.id + ": " + e)));
      }
    }
    Answers unknown = valid;
    unknown["no_such_item"] = 1;
    QVERIFY(error_of(in, unknown).find("'no_such_item' is not one of its items") !=
            std::string::npos);
  }
}

void TestScoring::every_missing_answer_is_refused_naming_the_item() {
  for (const Instrument& in : built_in_catalogue().all()) {
    // Answers that fire no credit rule: every item needs its own answer.
    Answers valid;
    for (const Item& item : in.items)
      valid[item.id] = item.min == 0 && item.max == 3 ? 1 : item.min;
    QVERIFY2(score_answers(in, valid).ok(), in.id.c_str());
    for (const Item& item : in.items) {
      Answers a = valid;
      a.erase(item.id);
      const std::string e = error_of(in, a);
      QVERIFY2(e.find("item '" + item.id + "': no answer") != std::string::npos,
               qPrintable(QString::fromStdString(in.id + ": " + e)));
    }
  }
}

void TestScoring::answer_lists() {
  const Instrument& sus = built_in("sus");
  auto parsed = parse_answer_list(sus, "5,1,5,1,5,1,5,1,5,1");
  QVERIFY(parsed.ok());
  QCOMPARE(parsed.value().at("q10"), 1.0);
  auto short_list = parse_answer_list(sus, "5,1,5");
  QVERIFY(!short_list.ok());
  QVERIFY(short_list.error().find("3 answers given, 10 expected") != std::string::npos);
  auto word = parse_answer_list(sus, "5,1,5,x,5,1,5,1,5,1");
  QVERIFY(!word.ok());
  QVERIFY(word.error().find("item 'q4'") != std::string::npos);
  auto gap = parse_answer_list(sus, "5,1,5,,5,1,5,1,5,1");
  QVERIFY(gap.ok());
  QVERIFY(!gap.value().count("q4"));
  QVERIFY(error_of(sus, gap.value()).find("item 'q4': no answer") != std::string::npos);
  auto trailing = parse_answer_list(sus, "5,1,5,1,5,1,5,1,5,1,");
  QVERIFY(!trailing.ok());
  auto arat = parse_answer_list(built_in("arat"), "3,,,,,,3,,,,3,,,,,,3,,");
  QVERIFY(arat.ok());
  QCOMPARE(scores_of(built_in("arat"), arat.value())["total"], 57.0);
}

void TestScoring::partial_answers_score_the_complete_sections() {
  // Fugl-Meyer with random items left out: a section is scored exactly when all its items
  // are answered, at the reference's value; the total only when every item is.
  const Instrument& fm = built_in("fugl_meyer_ue");
  const std::vector<std::pair<std::string, std::pair<int, int>>> sections = {
      {"a_shoulder_elbow_forearm", {0, 18}},
      {"b_wrist", {18, 23}},
      {"c_hand", {23, 30}},
      {"d_coordination_speed", {30, 33}},
      {"total", {0, 33}}};
  std::mt19937 rng(23);
  for (int n = 0; n < 5000; ++n) {
    std::vector<int> x;
    std::vector<bool> kept;
    Answers given;
    for (const Item& item : fm.items) {
      x.push_back(std::uniform_int_distribution<int>(0, 2)(rng));
      kept.push_back(std::uniform_int_distribution<int>(0, 9)(rng) != 0);
      if (kept.back())
        given[item.id] = x.back();
    }
    auto partial = score_available(fm, given);
    QVERIFY(partial.ok());
    std::map<std::string, double> got;
    for (const NamedScore& s : partial.value().scores)
      got[s.id] = s.value;
    const auto reference = fugl_meyer_reference(x);
    for (const auto& [id, range] : sections) {
      bool complete = true;
      for (int k = range.first; k < range.second; ++k)
        complete = complete && kept[static_cast<std::size_t>(k)];
      QCOMPARE(got.count(id), std::size_t(complete ? 1 : 0));
      if (complete)
        QCOMPARE(got.at(id), reference.at(id));
    }
  }
  // ARAT: 3 on a subtest's first item scores the subtest from that answer alone.
  auto arat = score_available(built_in("arat"), {{"grip1", 3}, {"grasp1", 2}});
  QVERIFY(arat.ok());
  QCOMPARE(arat.value().scores.size(), std::size_t{1});
  QCOMPARE(arat.value().scores[0].id, std::string("grip"));
  QCOMPARE(arat.value().scores[0].value, 12.0);
  QCOMPARE(arat.value().credited.size(), std::size_t{3});
  // Nothing answered: no score, no error; complete answers score as score_answers does;
  // an invalid answer is refused alike.
  for (const Instrument& in : built_in_catalogue().all()) {
    auto none = score_available(in, {});
    QVERIFY(none.ok() && none.value().scores.empty());
    Answers full;
    for (const Item& item : in.items)
      full[item.id] = item.max;
    QCOMPARE(score_available(in, full).value().scores.size(),
             score_answers(in, full).value().scores.size());
    full[in.items.back().id] = in.items.back().max + 1;
    QCOMPARE(score_available(in, full).error(), error_of(in, full));
  }
}

void TestScoring::score_ranges_are_the_published_ranges() {
  using Range = std::pair<double, double>;
  const std::map<std::string, std::map<std::string, Range>> expected = {
      {"sus", {{"total", {0, 100}}}},
      {"veq", {{"ownership", {1, 7}}, {"agency", {1, 7}}, {"change", {1, 7}}}},
      {"fugl_meyer_ue",
       {{"a_shoulder_elbow_forearm", {0, 36}},
        {"b_wrist", {0, 10}},
        {"c_hand", {0, 14}},
        {"d_coordination_speed", {0, 6}},
        {"total", {0, 66}}}},
      {"arat",
       {{"grasp", {0, 18}},
        {"grip", {0, 12}},
        {"pinch", {0, 18}},
        {"gross_movement", {0, 9}},
        {"total", {0, 57}}}},
      {"box_and_block", {{"left", {0, 150}}, {"right", {0, 150}}}},
      {"aeq",
       {{"appearance", {-3, 3}},
        {"response", {-3, 3}},
        {"ownership", {-3, 3}},
        {"multi_sensory", {-3, 3}},
        {"embodiment", {-3, 3}}}},
      {"imi",
       {{"interest_enjoyment", {1, 7}},
        {"perceived_competence", {1, 7}},
        {"effort_importance", {1, 7}},
        {"pressure_tension", {1, 7}}}},
      {"detection", {{"detected", {0, 1}}}},
      {"characterisation", {}}};
  for (const auto& [id, ranges] : expected)
    QCOMPARE(score_ranges(built_in(id)), ranges);
  // Every score of every instrument: no random answer set leaves its range.
  std::mt19937 rng(5);
  for (const Instrument& in : built_in_catalogue().all()) {
    const auto ranges = score_ranges(in);
    QCOMPARE(ranges.size(), in.scores.size());
    for (int n = 0; n < 2000; ++n) {
      Answers a;
      for (const Item& item : in.items)
        a[item.id] = std::uniform_int_distribution<int>(item.min, item.max)(rng);
      auto scored = score_available(in, a);
      if (!scored)
        continue;  // an ARAT set contradicting a credit
      for (const NamedScore& s : scored.value().scores) {
        QVERIFY2(
            s.value >= ranges.at(s.id).first - 1e-12 && s.value <= ranges.at(s.id).second + 1e-12,
            qPrintable(QString::fromStdString(in.id + " " + s.id)));
      }
    }
  }
}

QTEST_APPLESS_MAIN(TestScoring)
#include "test_scoring.moc"
