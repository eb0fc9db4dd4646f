// egoreach-cli export --db PATH --patient ID|PSEUDONYM --format csv|fhir|pdf --out PATH
// [--identified]. csv: a new folder with sessions.csv, trials.csv and scores.csv; fhir: a
// FHIR R4 Bundle (JSON). Pseudonymised unless --identified. Reads the database read-only;
// a damaged row of the patient is an error naming it, never left out. Written through the
// atomic output rules of core/io/atomic_file.h (new files 0600, folders 0700), so a failure
// leaves nothing half done.

#include <charconv>
#include <cstdio>

#include "cli/argument_list.h"
#include "cli/commands/commands.h"
#include "cli/commands/database_option.h"
#include "egoreach/core/io/atomic_file.h"
#include "egoreach/db/csv_export.h"
#include "egoreach/db/fhir_export.h"
#include "egoreach/db/patients.h"

namespace egoreach::cli {

namespace {

// A numeric id, or else a pseudonym.
Result<std::int64_t> find_patient(const db::Database& database, const std::string& key) {
  std::int64_t id = 0;
  const auto [ptr, ec] = std::from_chars(key.data(), key.data() + key.size(), id);
  const bool numeric = ec == std::errc() && ptr == key.data() + key.size();
  // Archived patients too: their records are still exported.
  auto list = db::PatientRepository(database).list(db::Principal::local_operator(),
                                                   db::PatientListScope::kAll);
  if (!list)
    return make_error(list.error());
  for (const db::PatientSummary& p : list.value()) {
    if ((numeric && p.id == id) || p.pseudonym == key)
      return p.id;
  }
  return make_error("no patient '" + key + "' in " + database.location().describe() +
                    " (see: egoreach-cli patients list)");
}

}  // namespace

int run_export_command(const std::vector<std::string>& raw) {
  const std::string cmd = "export";
  auto args = ArgumentList::parse(cmd, raw, {{"db", "patient", "format", "out"}, {"identified"}});
  if (!args)
    return report_error(cmd, args.error(), 2);
  for (const char* required : {"db", "patient", "format", "out"}) {
    if (!args.value().has(required)) {
      return report_error(cmd,
                          std::string("missing option --") + required +
                              " (usage: egoreach-cli export --db PATH --patient ID "
                              "--format csv|fhir|pdf --out PATH [--identified])",
                          2);
    }
  }
  const std::string format = *args.value().value("format");
  const std::string out = *args.value().value("out");
  if (format == "pdf") {
    return report_error(cmd,
                        "--format pdf is not available in this build: PDF progress reports "
                        "are a separate issue; use --format csv or --format fhir");
  }
  if (format != "csv" && format != "fhir") {
    return report_error(cmd, "unknown --format '" + format + "' (expected csv, fhir or pdf)", 2);
  }
  auto database = open_database_for_reading(cmd, *args.value().value("db"));
  if (!database)
    return report_error(cmd, database.error());
  auto patient = find_patient(database.value(), *args.value().value("patient"));
  if (!patient)
    return report_error(cmd, patient.error());
  const bool identified = args.value().has("identified");
  const db::Principal who = db::Principal::local_operator();
  if (format == "csv") {
    auto csv = db::export_patient_csv(database.value(), who, patient.value(), identified);
    if (!csv)
      return report_error(cmd, csv.error());
    if (Status s = database.value().check_unchanged(); !s)
      return report_error(cmd, s.error());
    Status s = write_new_folder_atomically(out, {{"sessions.csv", csv.value().sessions},
                                                 {"trials.csv", csv.value().trials},
                                                 {"scores.csv", csv.value().scores}});
    if (!s)
      return report_error(cmd, s.error());
  } else {
    auto bundle = db::export_patient_fhir(database.value(), who, patient.value(), identified);
    if (!bundle)
      return report_error(cmd, bundle.error());
    if (Status s = database.value().check_unchanged(); !s)
      return report_error(cmd, s.error());
    if (Status s = replace_file_atomically(out, bundle.value()); !s) {
      return report_error(cmd, s.error());
    }
  }
  std::printf("exported patient %lld as %s to %s%s\n", static_cast<long long>(patient.value()),
              format.c_str(), out.c_str(), identified ? " (identified)" : " (pseudonymised)");
  return 0;
}

}  // namespace egoreach::cli
