#pragma once
// An instrument (questionnaire or clinical scale) as data: its items and their answer
// ranges, reversed items, the hierarchical credits of a scale such as ARAT, its scores
// (sums and means of items or of other scores, with a linear transform), its version,
// citation, licence, what of it is unconfirmed, and its texts in each language. Read from
// a definition file (instrument_reader.h, format in docs/instruments.md), scored by
// scoring.h. Answers are integers on each item's range; scores are plain numbers.

#include <map>
#include <string>
#include <vector>

namespace egoreach::instruments {

enum class InstrumentKind { questionnaire, clinical_scale };

struct Item {
  std::string id;
  int min = 0;  // answer range, inclusive
  int max = 0;
  bool reversed = false;  // scored as min + max - answer
};

// When `when_item` is answered `value`, every item of `items` is credited `value` without
// being tested (ARAT: 3 on a subtest's first item credits 3 to the subtest).
struct CreditRule {
  std::string when_item;
  int value = 0;
  std::vector<std::string> items;
};

enum class Aggregate { sum, mean };

// score = times * aggregate(operands) + plus, where each operand is an item (its scored
// value: reversed where marked) or a score defined before this one.
struct ScoreRule {
  std::string id;
  Aggregate aggregate = Aggregate::sum;
  std::vector<std::string> operands;
  double times = 1.0;
  double plus = 0.0;
};

// Texts by language ("en", "fr", ...) then key: "title", an item id, "anchor.<value>" (the
// instrument's response scale) or "<item>.anchor.<value>" (one item's).
using Texts = std::map<std::string, std::map<std::string, std::string>>;

struct Instrument {
  std::string id;       // e.g. "sus"
  std::string version;  // e.g. "1.0"
  InstrumentKind kind = InstrumentKind::questionnaire;
  std::string citation;
  std::string licence;
  std::vector<std::string> unconfirmed;  // each: what is not confirmed from the source
  std::vector<Item> items;               // in the order they are asked
  std::vector<CreditRule> credits;       // applied in order
  std::vector<ScoreRule> scores;         // in output order
  bool official_wording = false;         // false: texts written in our own words
  Texts texts;

  const Item* item(const std::string& item_id) const;
  // The text in `language`, else in English, else the key itself.
  std::string text(const std::string& language, const std::string& key) const;
  // "1..7" when every item shares one range, else "mixed".
  std::string scale_text() const;
};

// Everything a definition says apart from its texts and whether they are official: two
// definitions with the same structure score every answer alike. Empty when identical,
// else the first difference ("item 'q3': reversed differs").
std::string structure_difference(const Instrument& a, const Instrument& b);

}  // namespace egoreach::instruments
