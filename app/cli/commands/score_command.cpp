// egoreach-cli score --instrument ID --answers a,b,...: one answer per item in the
// definition's order (an empty entry for an item not answered, which a credit rule may
// fill), printed as one JSON object: "instrument", "version", then every score of the
// definition under its id, in definition order. An answer off its item's range, not an
// integer, or missing where no rule fills it is refused naming the item. What of the
// instrument is unconfirmed is said on standard error.

#include <cstdio>

#include "cli/argument_list.h"
#include "cli/commands/commands.h"
#include "cli/commands/database_option.h"
#include "cli/json_writer.h"
#include "egoreach/core/instruments/catalogue.h"
#include "egoreach/core/instruments/scoring.h"

namespace egoreach::cli {

int run_score_command(const std::vector<std::string>& raw) {
  auto args = ArgumentList::parse("score", raw, {{"instrument", "answers"}, {}});
  if (!args)
    return report_error("score", args.error(), 2);
  const auto id = args.value().value("instrument");
  const auto list = args.value().value("answers");
  if (!id || !list || !args.value().positional().empty())
    return report_error("score", "usage: egoreach-cli score --instrument ID --answers a,b,...", 2);
  auto catalogue = instruments::load_default_catalogue();
  if (!catalogue)
    return report_error("score", catalogue.error());
  auto instrument = catalogue.value().lookup(*id);
  if (!instrument)
    return report_error("score", instrument.error());
  const instruments::Instrument& in = *instrument.value();
  auto answers = instruments::parse_answer_list(in, *list);
  if (!answers)
    return report_error("score", answers.error());
  auto scored = instruments::score_answers(in, answers.value());
  if (!scored)
    return report_error("score", scored.error());
  for (const std::string& fact : in.unconfirmed) {
    std::fprintf(stderr, "egoreach-cli score: note: %s %s: unconfirmed: %s\n", in.id.c_str(),
                 in.version.c_str(), fact.c_str());
  }
  JsonWriter json;
  json.begin_object().field("instrument", in.id).field("version", in.version);
  for (const instruments::NamedScore& s : scored.value().scores)
    json.field(s.id, s.value);
  json.end_object();
  std::printf("%s\n", json.str().c_str());
  return 0;
}

}  // namespace egoreach::cli
