// The PDF progress report (SPEC section 9: a report of 100 sessions in under 2 s), offscreen:
//   BM_ProgressReport100Sessions  gathering, layout and the atomic write of the report of a
//                                 patient with 100 sessions of 20 trials each (a demonstration
//                                 clinic of one patient, made once before timing)
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <optional>

#include <QGuiApplication>
#include <QTemporaryDir>

#include "egoreach/db/demo_clinic.h"
#include "report/report_export.h"

using namespace egoreach;

namespace {

struct Clinic {
  QTemporaryDir dir;
  std::optional<db::Database> database;
  std::int64_t patient_id = 0;
};

const Clinic& clinic() {
  static Clinic* made = [] {
    auto* c = new Clinic;
    auto database = db::Database::open(db::DatabaseLocation::sqlite(
        c->dir.filePath(QStringLiteral("report.sqlite")).toStdString()));
    if (!database) {
      std::fprintf(stderr, "%s\n", database.error().c_str());
      std::exit(1);
    }
    c->database.emplace(std::move(database).value());
    db::DemoOptions options;
    options.patient_count = 1;
    options.sessions_per_patient = 100;
    options.trials_per_session = 20;
    options.password_cost = db::PasswordCost::minimal();
    auto demo = db::create_demo_clinic(*c->database, options);
    if (!demo) {
      std::fprintf(stderr, "%s\n", demo.error().c_str());
      std::exit(1);
    }
    c->patient_id = demo.value().patient_ids.front();
    return c;
  }();
  return *made;
}

void BM_ProgressReport100Sessions(benchmark::State& state) {
  const Clinic& c = clinic();
  report::ReportRequest request;
  request.patient_id = c.patient_id;
  request.from = QDate::currentDate().addYears(-1);
  request.to = QDate::currentDate();
  const std::string out = c.dir.filePath(QStringLiteral("report.pdf")).toStdString();
  int pages = 0;
  for (auto _ : state) {
    auto written = report::export_patient(*c.database, db::Principal::local_operator(),
                                          report::ExportFormat::kPdf, request, out);
    if (!written) {
      state.SkipWithError(written.error().c_str());
      return;
    }
    pages = written.value();
  }
  state.counters["pages"] = pages;
}
BENCHMARK(BM_ProgressReport100Sessions)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  if (std::getenv("QT_QPA_PLATFORM") == nullptr)
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
  QGuiApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
