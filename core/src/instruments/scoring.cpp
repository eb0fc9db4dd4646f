#include "egoreach/core/instruments/scoring.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "egoreach/core/io/excerpt.h"

namespace egoreach::instruments {

namespace {

// Checks every answer, applies the credit rules, then computes each score whose operands
// all have a value; with `require_all`, a missing answer is refused instead.
Result<ScoredAnswers> score(const Instrument& in, const Answers& answers, bool require_all) {
  const std::string where = "instrument '" + in.id + "' " + in.version;
  ScoredAnswers out;
  for (const auto& [id, value] : answers) {
    const Item* item = in.item(id);
    if (item == nullptr)
      return make_error(where + ": " + excerpt(id) + " is not one of its items");
    if (!std::isfinite(value) || value != std::floor(value) || value < item->min ||
        value > item->max) {
      char text[32];
      std::snprintf(text, sizeof text, "%.17g", value);
      return make_error(where + ": item '" + id + "': answer " + text + " is not an integer from " +
                        std::to_string(item->min) + " to " + std::to_string(item->max));
    }
    out.answers[id] = static_cast<int>(value);
  }
  for (const CreditRule& rule : in.credits) {
    const auto when = out.answers.find(rule.when_item);
    if (when == out.answers.end() || when->second != rule.value)
      continue;
    for (const std::string& id : rule.items) {
      const auto given = out.answers.find(id);
      if (given == out.answers.end()) {
        out.answers[id] = rule.value;
        out.credited.push_back(id);
      } else if (given->second != rule.value) {
        return make_error(where + ": item '" + id + "': answer " + std::to_string(given->second) +
                          " contradicts the credit of " + std::to_string(rule.value) +
                          " that item '" + rule.when_item + "' answered " +
                          std::to_string(rule.value) + " gives it");
      }
    }
  }
  for (const Item& item : in.items) {
    if (require_all && !out.answers.count(item.id)) {
      return make_error(where + ": item '" + item.id +
                        "': no answer (every item is required, unless a credit rule fills it)");
    }
  }
  std::map<std::string, double> values;
  for (const Item& item : in.items) {
    const auto found = out.answers.find(item.id);
    if (found != out.answers.end())
      values[item.id] = item.reversed ? item.min + item.max - found->second : found->second;
  }
  for (const ScoreRule& rule : in.scores) {
    double sum = 0.0;
    bool complete = true;
    for (const std::string& op : rule.operands) {
      const auto found = values.find(op);
      complete = complete && found != values.end();
      if (found != values.end())
        sum += found->second;
    }
    if (!complete)
      continue;
    const double aggregate =
        rule.aggregate == Aggregate::sum ? sum : sum / static_cast<double>(rule.operands.size());
    const double value = rule.times * aggregate + rule.plus;
    values[rule.id] = value;
    out.scores.push_back({rule.id, value});
  }
  return out;
}

}  // namespace

Result<ScoredAnswers> score_answers(const Instrument& in, const Answers& answers) {
  return score(in, answers, true);
}

Result<ScoredAnswers> score_available(const Instrument& in, const Answers& answers) {
  return score(in, answers, false);
}

std::map<std::string, std::pair<double, double>> score_ranges(const Instrument& in) {
  Answers lowest;
  Answers highest;
  for (const Item& item : in.items) {
    lowest[item.id] = item.reversed ? item.max : item.min;
    highest[item.id] = item.reversed ? item.min : item.max;
  }
  // Scored items only rise with their scored value, so the extremes of every score come
  // from the extremes of the items (a credit of the lowest or highest value agrees).
  std::map<std::string, std::pair<double, double>> out;
  auto low = score_answers(in, lowest);
  auto high = score_answers(in, highest);
  if (!low || !high)
    return out;
  for (std::size_t k = 0; k < low.value().scores.size(); ++k) {
    const double a = low.value().scores[k].value;
    const double b = high.value().scores[k].value;
    out[low.value().scores[k].id] = {std::min(a, b), std::max(a, b)};
  }
  return out;
}

Result<Answers> parse_answer_list(const Instrument& in, std::string_view list) {
  const std::string where = "instrument '" + in.id + "' " + in.version;
  std::vector<std::string_view> entries;
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = list.find(',', pos);
    entries.push_back(list.substr(pos, comma == std::string_view::npos ? comma : comma - pos));
    if (comma == std::string_view::npos)
      break;
    pos = comma + 1;
  }
  if (entries.size() != in.items.size()) {
    return make_error(where + ": " + std::to_string(entries.size()) + " answers given, " +
                      std::to_string(in.items.size()) + " expected (one per item, in order; " +
                      "an empty entry for an unanswered item)");
  }
  Answers out;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const std::string_view e = entries[k];
    if (e.empty())
      continue;
    double v = 0.0;
    const auto [end, ec] = std::from_chars(e.data(), e.data() + e.size(), v);
    if (ec != std::errc() || end != e.data() + e.size()) {
      return make_error(where + ": item '" + in.items[k].id + "' (answer " + std::to_string(k + 1) +
                        "): " + excerpt(e) + " is not a number");
    }
    out[in.items[k].id] = v;
  }
  return out;
}

}  // namespace egoreach::instruments
