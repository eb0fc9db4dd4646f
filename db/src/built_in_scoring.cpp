#include "built_in_scoring.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "egoreach/core/instruments/catalogue.h"

namespace egoreach::db::detail {

namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

}  // namespace

Result<const instruments::Instrument*> built_in_definition(const std::string& what,
                                                           const std::string& instrument,
                                                           const std::string& version) {
  static const Result<instruments::Catalogue> catalogue = instruments::load_default_catalogue();
  if (!catalogue)
    return make_error(what + " '" + instrument + "': " + catalogue.error());
  auto found = catalogue.value().lookup(instrument);
  if (!found)
    return make_error(what + ": " + found.error());
  if (found.value()->version != version) {
    return make_error(what + " '" + instrument + "': version '" + version +
                      "' is not the built-in definition's (" + found.value()->version + ")");
  }
  return found.value();
}

Status check_given_scores(const std::string& where, const std::map<std::string, double>& given,
                          const instruments::ScoredAnswers& scored) {
  for (const auto& [id, value] : given) {
    const auto computed =
        std::find_if(scored.scores.begin(), scored.scores.end(),
                     [&id = id](const instruments::NamedScore& s) { return s.id == id; });
    if (computed == scored.scores.end())
      return make_error(where + ": score '" + id + "' is not one of its scores");
    if (!std::isfinite(value) ||
        std::abs(value - computed->value) > 1e-9 * std::max(1.0, std::abs(computed->value))) {
      return make_error(where + ": score '" + id + "' " + number(value) +
                        " does not follow from the answers (they score " + number(computed->value) +
                        ")");
    }
  }
  return {};
}

}  // namespace egoreach::db::detail
