// egoreach-cli export --db PATH --patient ID|PSEUDONYM --format csv|fhir|pdf --out PATH
// [--identified] [--from DATE --to DATE] [--language CODE]. csv: a new folder with
// sessions.csv, trials.csv and scores.csv; fhir: a FHIR R4 Bundle (JSON); pdf: the
// clinician's progress report over the period (inclusive dates, YYYY-MM-DD; by default
// the active program's start or the first session, whichever is earlier, to today), in
// --language (en, fr, de, it; by default the system's language when the report speaks
// it, else English), with dates and numbers in that language's locale. Pseudonymised
// unless --identified. Reads the database read-only; a damaged row of the patient is an
// error naming it, never left out. Written through the atomic output rules of
// core/io/atomic_file.h (new files 0600, folders 0700), so a failure leaves nothing half
// done.

#include <charconv>
#include <cstdio>
#include <cstdlib>

#include <QGuiApplication>
#include <QLocale>
#include <QTranslator>

#include "cli/argument_list.h"
#include "cli/commands/commands.h"
#include "cli/commands/database_option.h"
#include "egoreach/db/patients.h"
#include "report/report_export.h"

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

constexpr const char* kUsage =
    "usage: egoreach-cli export --db PATH --patient ID --format csv|fhir|pdf --out PATH "
    "[--identified] [--from YYYY-MM-DD --to YYYY-MM-DD] [--language en|fr|de|it]";

Result<QDate> date_option(const ArgumentList& args, const char* name) {
  const std::string text = *args.value(name);
  const QDate date = QDate::fromString(QString::fromStdString(text), Qt::ISODate);
  if (!date.isValid())
    return make_error("--" + std::string(name) + " '" + text + "' is not a date (YYYY-MM-DD)");
  return date;
}

// The report's language: --language, else the system's when the report speaks it.
Result<QString> report_language(const ArgumentList& args) {
  const QStringList spoken{QStringLiteral("en"), QStringLiteral("fr"), QStringLiteral("de"),
                           QStringLiteral("it")};
  if (args.has("language")) {
    const QString code = QString::fromStdString(*args.value("language"));
    if (!spoken.contains(code))
      return make_error("unknown --language '" + code.toStdString() +
                        "' (expected en, fr, de or it)");
    return code;
  }
  const QString system = QLocale::system().name().section(QLatin1Char('_'), 0, 0);
  return spoken.contains(system) ? system : QStringLiteral("en");
}

// The PDF report: fonts need a QGuiApplication, on the offscreen platform unless
// QT_QPA_PLATFORM names another (the command never opens a window).
int export_pdf(const std::string& cmd, const ArgumentList& args, const db::Database& database,
               std::int64_t patient_id, const std::string& out) {
  report::ReportRequest request;
  request.patient_id = patient_id;
  request.identified = args.has("identified");
  auto language = report_language(args);
  if (!language)
    return report_error(cmd, language.error(), 2);
  request.language = language.value();
  if (args.has("to")) {
    auto to = date_option(args, "to");
    if (!to)
      return report_error(cmd, to.error(), 2);
    request.to = to.value();
  } else {
    request.to = QDate::currentDate();
  }
  if (args.has("from")) {
    auto from = date_option(args, "from");
    if (!from)
      return report_error(cmd, from.error(), 2);
    request.from = from.value();
  } else {
    auto from = report::default_period_start(database, db::Principal::local_operator(), patient_id,
                                             request.to);
    if (!from)
      return report_error(cmd, from.error());
    request.from = from.value();
  }
  if (request.from > request.to) {
    return report_error(cmd,
                        "--from " + request.from.toString(Qt::ISODate).toStdString() +
                            " is after --to " + request.to.toString(Qt::ISODate).toStdString(),
                        2);
  }

  if (std::getenv("QT_QPA_PLATFORM") == nullptr)
    qputenv("QT_QPA_PLATFORM", "offscreen");
  static int argc = 1;
  static char name[] = "egoreach-cli";
  static char* argv[] = {name, nullptr};
  QGuiApplication app(argc, argv);
  const QLocale locale = args.has("language") ? QLocale(request.language) : QLocale::system();
  QLocale::setDefault(locale);
  QTranslator translator;
  if (translator.load(QLocale(request.language), QStringLiteral("egoreach"), QStringLiteral("_"),
                      QStringLiteral(":/i18n")))
    QCoreApplication::installTranslator(&translator);

  // Progress in tenths, for the reports long enough to wait for.
  int shown = 0;
  const auto progress = [&](int done, int total) {
    const int tenth = total > 0 ? 10 * done / total : 10;
    if (total >= 100 && tenth > shown) {
      shown = tenth;
      std::fprintf(stderr, "egoreach-cli %s: laying out the report, %d %%\n", cmd.c_str(),
                   10 * tenth);
    }
  };
  auto pages = report::export_patient(database, db::Principal::local_operator(),
                                      report::ExportFormat::kPdf, request, out, progress);
  if (!pages)
    return report_error(cmd, pages.error());
  std::printf("exported patient %lld as pdf to %s (%d pages, %s to %s)%s\n",
              static_cast<long long>(patient_id), out.c_str(), pages.value(),
              request.from.toString(Qt::ISODate).toStdString().c_str(),
              request.to.toString(Qt::ISODate).toStdString().c_str(),
              request.identified ? " (identified)" : " (pseudonymised)");
  return 0;
}

}  // namespace

int run_export_command(const std::vector<std::string>& raw) {
  const std::string cmd = "export";
  auto args = ArgumentList::parse(
      cmd, raw, {{"db", "patient", "format", "out", "from", "to", "language"}, {"identified"}});
  if (!args)
    return report_error(cmd, args.error(), 2);
  for (const char* required : {"db", "patient", "format", "out"}) {
    if (!args.value().has(required)) {
      return report_error(cmd, std::string("missing option --") + required + " (" + kUsage + ")",
                          2);
    }
  }
  const std::string format = *args.value().value("format");
  const std::string out = *args.value().value("out");
  if (format != "csv" && format != "fhir" && format != "pdf") {
    return report_error(cmd, "unknown --format '" + format + "' (expected csv, fhir or pdf)", 2);
  }
  if (format != "pdf") {
    for (const char* pdf_only : {"from", "to", "language"}) {
      if (args.value().has(pdf_only)) {
        return report_error(cmd,
                            std::string("--") + pdf_only +
                                " is an option of --format pdf (the CSV and FHIR exports "
                                "hold the whole record)",
                            2);
      }
    }
  }
  auto database = open_database_for_reading(cmd, *args.value().value("db"));
  if (!database)
    return report_error(cmd, database.error());
  auto patient = find_patient(database.value(), *args.value().value("patient"));
  if (!patient)
    return report_error(cmd, patient.error());
  if (format == "pdf")
    return export_pdf(cmd, args.value(), database.value(), patient.value(), out);
  report::ReportRequest request;
  request.patient_id = patient.value();
  request.identified = args.value().has("identified");
  auto done = report::export_patient(
      database.value(), db::Principal::local_operator(),
      format == "csv" ? report::ExportFormat::kCsv : report::ExportFormat::kFhir, request, out);
  if (!done)
    return report_error(cmd, done.error());
  const bool identified = request.identified;
  std::printf("exported patient %lld as %s to %s%s\n", static_cast<long long>(patient.value()),
              format.c_str(), out.c_str(), identified ? " (identified)" : " (pseudonymised)");
  return 0;
}

}  // namespace egoreach::cli
