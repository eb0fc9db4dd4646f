#include "egoreach/core/instruments/instrument.h"

#include <algorithm>

namespace egoreach::instruments {

const Item* Instrument::item(const std::string& item_id) const {
  const auto it =
      std::find_if(items.begin(), items.end(), [&](const Item& i) { return i.id == item_id; });
  return it == items.end() ? nullptr : &*it;
}

std::string Instrument::text(const std::string& language, const std::string& key) const {
  for (const std::string& lang : {language, std::string("en")}) {
    const auto by_lang = texts.find(lang);
    if (by_lang == texts.end())
      continue;
    const auto found = by_lang->second.find(key);
    if (found != by_lang->second.end())
      return found->second;
  }
  return key;
}

std::string Instrument::scale_text() const {
  if (items.empty())
    return "none";
  for (const Item& i : items) {
    if (i.min != items.front().min || i.max != items.front().max)
      return "mixed";
  }
  return std::to_string(items.front().min) + ".." + std::to_string(items.front().max);
}

namespace {

const char* kind_name(InstrumentKind k) {
  return k == InstrumentKind::questionnaire ? "questionnaire" : "clinical-scale";
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v)
    out += (out.empty() ? "" : " ") + s;
  return out;
}

}  // namespace

std::string structure_difference(const Instrument& a, const Instrument& b) {
  if (a.id != b.id)
    return "id '" + a.id + "' differs from '" + b.id + "'";
  if (a.version != b.version)
    return "version " + a.version + " differs from " + b.version;
  if (a.kind != b.kind)
    return std::string("kind ") + kind_name(a.kind) + " differs from " + kind_name(b.kind);
  if (a.citation != b.citation)
    return "citation differs";
  if (a.licence != b.licence)
    return "licence differs";
  if (a.unconfirmed != b.unconfirmed)
    return "the unconfirmed facts differ";
  if (a.items.size() != b.items.size()) {
    return std::to_string(a.items.size()) + " items differ from " + std::to_string(b.items.size());
  }
  for (std::size_t k = 0; k < a.items.size(); ++k) {
    const Item& x = a.items[k];
    const Item& y = b.items[k];
    if (x.id != y.id)
      return "item " + std::to_string(k + 1) + " is '" + x.id + "', not '" + y.id + "'";
    if (x.min != y.min || x.max != y.max)
      return "item '" + x.id + "': range differs";
    if (x.reversed != y.reversed)
      return "item '" + x.id + "': reversed differs";
  }
  if (a.credits.size() != b.credits.size())
    return "the credit rules differ";
  for (std::size_t k = 0; k < a.credits.size(); ++k) {
    const CreditRule& x = a.credits[k];
    const CreditRule& y = b.credits[k];
    if (x.when_item != y.when_item || x.value != y.value || x.items != y.items)
      return "credit rule " + std::to_string(k + 1) + " differs";
  }
  if (a.scores.size() != b.scores.size())
    return "the scores differ";
  for (std::size_t k = 0; k < a.scores.size(); ++k) {
    const ScoreRule& x = a.scores[k];
    const ScoreRule& y = b.scores[k];
    if (x.id != y.id)
      return "score " + std::to_string(k + 1) + " is '" + x.id + "', not '" + y.id + "'";
    if (x.aggregate != y.aggregate || x.operands != y.operands || x.times != y.times ||
        x.plus != y.plus) {
      return "score '" + x.id + "': formula differs (" + join(x.operands) + " / " +
             join(y.operands) + ")";
    }
  }
  return {};
}

}  // namespace egoreach::instruments
