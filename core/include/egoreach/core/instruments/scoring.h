#pragma once
// Scoring an instrument's answers exactly as its definition says: every answer checked
// against its item's range (an integer, on the item's range, of an item the instrument
// has), the credit rules applied in order (an answer given to a credited item must agree
// with the credit), every item then answered or credited (a missing answer is refused,
// naming the item: none of the built-in instruments defines a rule for missing answers),
// reversed items scored min + max - answer, and each score computed in definition order.

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "egoreach/core/instruments/instrument.h"
#include "egoreach/core/result.h"

namespace egoreach::instruments {

// Item id -> answer, as stored (numbers; each must be an integer of the item's range).
using Answers = std::map<std::string, double>;

struct NamedScore {
  std::string id;
  double value = 0.0;
};

struct ScoredAnswers {
  std::map<std::string, int> answers;  // every item: answered or credited
  std::vector<std::string> credited;   // items credited by a rule, not answered
  std::vector<NamedScore> scores;      // in definition order
};

Result<ScoredAnswers> score_answers(const Instrument& instrument, const Answers& answers);

// The same checks of the answers given and the same credits, for an answer set still
// being entered: an unanswered item is no error, and `scores` holds only the scores whose
// items (and scores) all have a value, in definition order (a form's running sub-totals).
Result<ScoredAnswers> score_available(const Instrument& instrument, const Answers& answers);

// The lowest and highest value of each score, by id: the scores of every item at its
// lowest scored value, and at its highest (a reversed item answered max, min). Exact for
// sums and means with a linear transform, which is every rule the format has.
std::map<std::string, std::pair<double, double>> score_ranges(const Instrument& instrument);

// "a,b,..." with one entry per item in the instrument's order; an empty entry is an
// unanswered item (which a credit rule may fill). Errors name the item.
Result<Answers> parse_answer_list(const Instrument& instrument, std::string_view list);

}  // namespace egoreach::instruments
