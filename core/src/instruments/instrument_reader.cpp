#include "egoreach/core/instruments/instrument_reader.h"

#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "egoreach/core/io/excerpt.h"
#include "egoreach/core/io/text_file.h"

namespace egoreach::instruments {
namespace {

constexpr TextLimits kLimits{kMaxDefinitionBytes, kMaxDefinitionLineBytes,
                             "an instrument definition"};
// Answers are small integers: a range beyond this is a typing error, not a scale.
constexpr int kMaxAnswerMagnitude = 100000;

bool is_identifier(std::string_view s) {
  if (s.empty() || s.size() > 64 || !(s[0] >= 'a' && s[0] <= 'z'))
    return false;
  for (char c : s) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'))
      return false;
  }
  return true;
}

bool is_language(std::string_view s) {
  const bool base = s.size() >= 2 && s[0] >= 'a' && s[0] <= 'z' && s[1] >= 'a' && s[1] <= 'z';
  if (s.size() == 2)
    return base;
  return s.size() == 5 && base && s[2] == '-' && s[3] >= 'A' && s[3] <= 'Z' && s[4] >= 'A' &&
         s[4] <= 'Z';
}

// Valid UTF-8 without control characters (no tab either: listings separate by tabs).
bool is_clean_text(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      if (c < 0x20 || c == 0x7f)
        return false;
      ++i;
      continue;
    }
    int extra = 0;
    if (c >= 0xc2 && c <= 0xdf)
      extra = 1;
    else if (c >= 0xe0 && c <= 0xef)
      extra = 2;
    else if (c >= 0xf0 && c <= 0xf4)
      extra = 3;
    else
      return false;
    if (i + static_cast<std::size_t>(extra) >= s.size())
      return false;
    for (int k = 1; k <= extra; ++k) {
      if ((static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]) & 0xc0) != 0x80)
        return false;
    }
    i += static_cast<std::size_t>(extra) + 1;
  }
  return true;
}

std::optional<int> parse_int(std::string_view s) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size())
    return std::nullopt;
  return v;
}

std::optional<double> parse_double(std::string_view s) {
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

// The words of a line, and where each starts (for the free text after a directive).
struct Words {
  std::vector<std::string_view> words;
  std::vector<std::size_t> starts;
};

Words split(std::string_view line) {
  Words w;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
      ++i;
    if (i == line.size())
      break;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t')
      ++i;
    w.words.push_back(line.substr(start, i - start));
    w.starts.push_back(start);
  }
  return w;
}

class Reader {
 public:
  explicit Reader(std::string_view source) : source_(source) {}

  Result<Instrument> read(std::string_view text) {
    if (Status s = check_text_limits(text, source_, kLimits); !s)
      return make_error(s.error());
    std::size_t pos = 0;
    while (pos <= text.size()) {
      const std::size_t end = std::min(text.find('\n', pos), text.size());
      std::string_view line = text.substr(pos, end - pos);
      if (!line.empty() && line.back() == '\r')
        line.remove_suffix(1);
      ++line_;
      if (Status s = directive(line); !s)
        return make_error(s.error());
      if (end == text.size())
        break;
      pos = end + 1;
    }
    if (Status s = finish(); !s)
      return make_error(s.error());
    return std::move(out_);
  }

 private:
  Error fail(const std::string& message) const {
    return make_error(std::string(source_) + ":" + std::to_string(line_) + ": " + message);
  }
  Error fail_at(int line, const std::string& message) const {
    return make_error(std::string(source_) + ":" + std::to_string(line) + ": " + message);
  }

  Status directive(std::string_view line) {
    const Words w = split(line);
    if (w.words.empty() || w.words[0].front() == '#')
      return {};
    const std::string_view d = w.words[0];
    if (!header_seen_) {
      if (d != "egoreach-instrument" || w.words.size() != 2 || w.words[1] != "1") {
        return fail("expected 'egoreach-instrument 1' first (the definition format), found " +
                    excerpt(line));
      }
      header_seen_ = true;
      return {};
    }
    const auto rest = [&](std::size_t word) {
      return word < w.words.size() ? line.substr(w.starts[word]) : std::string_view{};
    };
    if (d == "id" || d == "version" || d == "kind" || d == "wording" || d == "citation" ||
        d == "licence") {
      if (seen_.count(std::string(d)))
        return fail("'" + std::string(d) + "' given twice");
      seen_.insert(std::string(d));
      if (w.words.size() < 2)
        return fail("'" + std::string(d) + "' needs a value");
      const std::string value(rest(1));
      if (!is_clean_text(value))
        return fail("'" + std::string(d) + "': not UTF-8 text without control characters");
      if (d == "id") {
        if (w.words.size() != 2 || !is_identifier(value))
          return fail("id " + excerpt(value) + " is not a lower-case identifier (a-z, 0-9, _)");
        out_.id = value;
      } else if (d == "version") {
        if (w.words.size() != 2)
          return fail("version " + excerpt(value) + " has spaces");
        out_.version = value;
      } else if (d == "kind") {
        if (value == "questionnaire")
          out_.kind = InstrumentKind::questionnaire;
        else if (value == "clinical-scale")
          out_.kind = InstrumentKind::clinical_scale;
        else
          return fail("kind " + excerpt(value) + " is not questionnaire or clinical-scale");
      } else if (d == "wording") {
        if (value != "own" && value != "official")
          return fail("wording " + excerpt(value) + " is not own or official");
        out_.official_wording = value == "official";
      } else if (d == "citation") {
        out_.citation = value;
      } else {
        out_.licence = value;
      }
      return {};
    }
    if (d == "unconfirmed") {
      const std::string value(rest(1));
      if (value.empty() || !is_clean_text(value))
        return fail("'unconfirmed' needs the text of what is unconfirmed");
      out_.unconfirmed.push_back(value);
      return {};
    }
    if (d == "scale") {
      if (w.words.size() != 3)
        return fail("scale needs MIN MAX");
      auto range = parse_range(w.words[1], w.words[2], "scale");
      if (!range)
        return make_error(range.error());
      scale_ = range.value();
      return {};
    }
    if (d == "item")
      return item(w);
    if (d == "credit")
      return credit(w);
    if (d == "score")
      return score(w);
    if (d == "text")
      return text_line(w, line);
    return fail("unknown directive " + excerpt(d) +
                " (expected id, version, kind, citation, licence, wording, unconfirmed, "
                "scale, item, credit, score or text)");
  }

  Result<std::pair<int, int>> parse_range(std::string_view a, std::string_view b,
                                          const std::string& what) const {
    const auto lo = parse_int(a);
    const auto hi = parse_int(b);
    if (!lo || !hi)
      return fail(what + ": range " + excerpt(a) + " " + excerpt(b) + " is not two integers");
    if (*lo > *hi)
      return fail(what + ": range " + std::string(a) + " " + std::string(b) + " is empty");
    if (*lo < -kMaxAnswerMagnitude || *hi > kMaxAnswerMagnitude)
      return fail(what + ": range beyond +-" + std::to_string(kMaxAnswerMagnitude));
    return std::make_pair(*lo, *hi);
  }

  Status new_id(std::string_view id, const char* what) {
    if (!is_identifier(id))
      return fail(std::string(what) + " id " + excerpt(id) +
                  " is not a lower-case identifier (a-z, 0-9, _)");
    if (!ids_.insert(std::string(id)).second)
      return fail(std::string(what) + " '" + std::string(id) + "': id already used");
    return {};
  }

  Status item(const Words& w) {
    if (w.words.size() < 2)
      return fail("item needs an id");
    const std::string id(w.words[1]);
    if (Status s = new_id(id, "item"); !s)
      return s;
    if (!scores_by_id_.empty())
      return fail("item '" + id + "': declared after the scores (items come first)");
    Item it;
    it.id = id;
    std::optional<std::pair<int, int>> range = scale_;
    for (std::size_t k = 2; k < w.words.size(); ++k) {
      if (w.words[k] == "reversed") {
        it.reversed = true;
      } else if (w.words[k] == "range") {
        if (k + 2 >= w.words.size())
          return fail("item '" + id + "': range needs MIN MAX");
        auto r = parse_range(w.words[k + 1], w.words[k + 2], "item '" + id + "'");
        if (!r)
          return make_error(r.error());
        range = r.value();
        k += 2;
      } else {
        return fail("item '" + id + "': unknown word " + excerpt(w.words[k]) +
                    " (expected reversed or range MIN MAX)");
      }
    }
    if (!range)
      return fail("item '" + id + "': no range (give 'scale MIN MAX' before it, or range MIN MAX)");
    it.min = range->first;
    it.max = range->second;
    item_lines_[id] = line_;
    out_.items.push_back(it);
    return {};
  }

  Result<const Item*> known_item(std::string_view id, const std::string& what) const {
    const Item* found = out_.item(std::string(id));
    if (found == nullptr)
      return fail(what + ": " + excerpt(id) + " is not an item declared above");
    return found;
  }

  Status credit(const Words& w) {
    if (w.words.size() < 4)
      return fail("credit needs ITEM VALUE and the items it credits");
    CreditRule rule;
    const std::string what = "credit on item " + excerpt(w.words[1]);
    auto when = known_item(w.words[1], what);
    if (!when)
      return make_error(when.error());
    const auto value = parse_int(w.words[2]);
    if (!value || *value < when.value()->min || *value > when.value()->max)
      return fail(what + ": value " + excerpt(w.words[2]) + " is not on the item's range");
    rule.when_item = when.value()->id;
    rule.value = *value;
    for (std::size_t k = 3; k < w.words.size(); ++k) {
      auto credited = known_item(w.words[k], what);
      if (!credited)
        return make_error(credited.error());
      const Item& c = *credited.value();
      if (c.id == rule.when_item)
        return fail(what + ": credits itself");
      if (rule.value < c.min || rule.value > c.max)
        return fail(what + ": item '" + c.id + "' cannot be credited " +
                    std::to_string(rule.value));
      for (const std::string& already : rule.items) {
        if (already == c.id)
          return fail(what + ": item '" + c.id + "' listed twice");
      }
      rule.items.push_back(c.id);
    }
    out_.credits.push_back(std::move(rule));
    return {};
  }

  Status score(const Words& w) {
    if (w.words.size() < 4)
      return fail("score needs ID, sum or mean, and its operands");
    ScoreRule rule;
    rule.id = std::string(w.words[1]);
    if (Status s = new_id(rule.id, "score"); !s)
      return s;
    const std::string what = "score '" + rule.id + "'";
    if (w.words[2] == "sum")
      rule.aggregate = Aggregate::sum;
    else if (w.words[2] == "mean")
      rule.aggregate = Aggregate::mean;
    else
      return fail(what + ": " + excerpt(w.words[2]) + " is not sum or mean");
    std::size_t k = 3;
    std::set<std::string_view> operands;
    for (; k < w.words.size() && w.words[k] != "times" && w.words[k] != "plus"; ++k) {
      const std::string op(w.words[k]);
      if (out_.item(op) == nullptr && scores_by_id_.count(op) == 0)
        return fail(what + ": " + excerpt(op) + " is neither an item nor a score defined above");
      if (!operands.insert(w.words[k]).second)
        return fail(what + ": operand '" + op + "' listed twice");
      rule.operands.push_back(op);
    }
    if (rule.operands.empty())
      return fail(what + ": no operands");
    bool times_seen = false, plus_seen = false;
    while (k < w.words.size()) {
      const std::string_view word = w.words[k];
      bool& seen = word == "times" ? times_seen : plus_seen;
      if (seen || k + 1 >= w.words.size())
        return fail(what + ": '" + std::string(word) + "' needs one number, once");
      const auto number = parse_double(w.words[k + 1]);
      if (!number)
        return fail(what + ": " + excerpt(w.words[k + 1]) + " after '" + std::string(word) +
                    "' is not a finite number");
      (word == "times" ? rule.times : rule.plus) = *number;
      seen = true;
      k += 2;
      if (k < w.words.size() && w.words[k] != "times" && w.words[k] != "plus")
        return fail(what + ": unexpected " + excerpt(w.words[k]) + " after the transform");
    }
    scores_by_id_.insert(rule.id);
    out_.scores.push_back(std::move(rule));
    return {};
  }

  Status text_line(const Words& w, std::string_view line) {
    if (w.words.size() < 4)
      return fail("text needs LANGUAGE KEY and the text");
    const std::string lang(w.words[1]);
    const std::string key(w.words[2]);
    if (!is_language(lang))
      return fail("text: language " + excerpt(lang) + " is not a code such as en, fr or pt-BR");
    const std::string value(line.substr(w.starts[3]));
    if (!is_clean_text(value))
      return fail("text " + lang + " " + excerpt(key) +
                  ": not UTF-8 text without control characters");
    if (key != "title") {
      const std::size_t dot = key.find(".anchor.");
      const bool scale_anchor = key.rfind("anchor.", 0) == 0;
      const std::string item_id = scale_anchor ? "" : key.substr(0, dot);
      const Item* it = item_id.empty() ? nullptr : out_.item(item_id);
      if (!scale_anchor && it == nullptr)
        return fail("text " + lang + ": key " + excerpt(key) +
                    " is not title, an item declared above, anchor.N or ITEM.anchor.N");
      if (scale_anchor || dot != std::string::npos) {
        const std::string number =
            scale_anchor ? key.substr(7) : key.substr(dot + std::string(".anchor.").size());
        const auto v = parse_int(number);
        const bool in_range =
            v && (scale_anchor ? scale_ && *v >= scale_->first && *v <= scale_->second
                               : *v >= it->min && *v <= it->max);
        if (!in_range)
          return fail("text " + lang + " " + key + ": anchor " + excerpt(number) +
                      " is not a value of the " + (scale_anchor ? "scale" : "item's range"));
      }
    }
    if (!out_.texts[lang].emplace(key, value).second)
      return fail("text " + lang + " " + key + " given twice");
    return {};
  }

  Status finish() {
    if (!header_seen_)
      return fail("empty: expected 'egoreach-instrument 1' first");
    for (const char* required : {"id", "version", "kind", "wording", "citation", "licence"}) {
      if (!seen_.count(required))
        return fail(std::string("no '") + required + "' directive");
    }
    if (out_.items.empty())
      return fail("no items");
    const auto en = out_.texts.find("en");
    if (en == out_.texts.end() || !en->second.count("title"))
      return fail("no English title ('text en title ...')");
    for (const Item& it : out_.items) {
      if (!en->second.count(it.id))
        return fail_at(item_lines_.at(it.id), "item '" + it.id + "': no English text");
    }
    return {};
  }

  std::string_view source_;
  int line_ = 0;
  bool header_seen_ = false;
  std::set<std::string> seen_;
  std::set<std::string> ids_;
  std::set<std::string> scores_by_id_;
  std::map<std::string, int> item_lines_;
  std::optional<std::pair<int, int>> scale_;
  Instrument out_;
};

}  // namespace

Result<Instrument> parse_instrument(std::string_view text, std::string_view source) {
  return Reader(source).read(text);
}

Result<Instrument> read_instrument_file(const std::string& path) {
  auto text = read_text_file(path, kLimits);
  if (!text)
    return make_error(text.error());
  return parse_instrument(text.value(), path);
}

}  // namespace egoreach::instruments
