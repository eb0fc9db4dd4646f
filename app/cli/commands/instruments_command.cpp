// egoreach-cli instruments list [--db PATH]: one instrument per line, tab-separated: id,
// version, item count, response scale ("1-7", or "mixed" when items differ), title, then
// its wording ("own" words or the authors' "official" ones) and what of it is unconfirmed
// ("-" when nothing; facts separated by "; "). With --db, the texts that database's
// clinic imported replace the built-in ones (read-only).
// egoreach-cli instruments import FILE [--db PATH]: validates a definition (official
// wording, translations) against the built-in instrument of its id and version and
// stores it (db/instrument_definitions.h); nothing is written when it is refused.

#include <cstdio>

#include "cli/argument_list.h"
#include "cli/commands/commands.h"
#include "cli/commands/database_option.h"
#include "egoreach/core/instruments/catalogue.h"
#include "egoreach/core/instruments/instrument_reader.h"
#include "egoreach/core/io/text_file.h"
#include "egoreach/db/instrument_definitions.h"

namespace egoreach::cli {

namespace {

int list_instruments(const std::vector<std::string>& raw) {
  auto args = ArgumentList::parse("instruments list", raw, {{"db"}, {}});
  if (!args)
    return report_error("instruments list", args.error(), 2);
  if (!args.value().positional().empty())
    return report_error("instruments list",
                        "unexpected argument '" + args.value().positional().front() + "'", 2);
  auto catalogue = instruments::load_default_catalogue();
  if (!catalogue)
    return report_error("instruments list", catalogue.error());
  if (args.value().has("db")) {
    auto db = open_database_for_reading("instruments list", database_path(args.value()));
    if (!db)
      return report_error("instruments list", db.error());
    auto applied = db::InstrumentDefinitionRepository(db.value())
                       .apply(db::Principal::local_operator(), std::move(catalogue).value());
    if (!applied)
      return report_error("instruments list", applied.error());
    if (Status s = db.value().check_unchanged(); !s)
      return report_error("instruments list", s.error());
    catalogue = std::move(applied);
  }
  for (const instruments::Instrument& in : catalogue.value().all()) {
    std::string unconfirmed;
    for (const std::string& fact : in.unconfirmed)
      unconfirmed += (unconfirmed.empty() ? "unconfirmed: " : "; ") + fact;
    std::printf("%s\t%s\t%zu\t%s\t%s\t%s\t%s\n", in.id.c_str(), in.version.c_str(), in.items.size(),
                in.scale_text().c_str(), in.text("en", "title").c_str(),
                in.official_wording ? "official" : "own",
                unconfirmed.empty() ? "-" : unconfirmed.c_str());
  }
  return 0;
}

int import_instrument(const std::vector<std::string>& raw) {
  auto args = ArgumentList::parse("instruments import", raw, {{"db"}, {}});
  if (!args)
    return report_error("instruments import", args.error(), 2);
  if (args.value().positional().size() != 1) {
    return report_error("instruments import",
                        "usage: egoreach-cli instruments import FILE [--db PATH]", 2);
  }
  const std::string file = args.value().positional().front();
  auto text =
      read_text_file(file, {instruments::kMaxDefinitionBytes, instruments::kMaxDefinitionLineBytes,
                            "an instrument definition"});
  if (!text)
    return report_error("instruments import", text.error());
  auto catalogue = instruments::load_default_catalogue();
  if (!catalogue)
    return report_error("instruments import", catalogue.error());
  auto db = open_database_for_writing(database_path(args.value()));
  if (!db)
    return report_error("instruments import", db.error());
  auto id = db::InstrumentDefinitionRepository(db.value())
                .import(db::Principal::local_operator(), catalogue.value(), text.value(), file);
  if (!id)
    return report_error("instruments import", id.error());
  auto imported = instruments::parse_instrument(text.value(), file);
  std::printf("imported the texts of instrument '%s' %s (%zu languages) from %s into %s\n",
              imported.value().id.c_str(), imported.value().version.c_str(),
              imported.value().texts.size(), file.c_str(),
              db.value().location().describe().c_str());
  return 0;
}

}  // namespace

int run_instruments_command(const std::vector<std::string>& raw) {
  const std::string usage =
      "usage: egoreach-cli instruments list [--db PATH] | import FILE [--db PATH]";
  if (raw.empty())
    return report_error("instruments", usage, 2);
  const std::vector<std::string> rest(raw.begin() + 1, raw.end());
  if (raw.front() == "list")
    return list_instruments(rest);
  if (raw.front() == "import")
    return import_instrument(rest);
  return report_error("instruments", usage, 2);
}

}  // namespace egoreach::cli
