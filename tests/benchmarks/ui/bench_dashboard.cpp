// Dashboard benchmarks (SPEC section 9: under 200 ms each), on the benchmarks' clinic of
// bench_clinic.h (10,000 patients, 1,000,000 trials), drawn offscreen:
//   BM_PatientListOpen     the patient list page built, filled from the database and shown
//   BM_PatientListFilter   typing a search that leaves one patient of 10,000, then clearing it
//   BM_ProgressPageOpen    a patient's progress page (its sessions' means, the JND, the
//                          per-trial metrics) shown for a different patient each time
#include <benchmark/benchmark.h>

#include <cstdlib>

#include <QApplication>
#include <QTableView>

#include "bench_clinic.h"
#include "common/dashboard_context.h"
#include "patients/patient_list_page.h"
#include "progress/progress_page.h"

using namespace egoreach;

namespace {

ui::DashboardContext bench_context() {
  return {&bench::big_database(), db::Principal::local_operator(), QString()};
}

void settle(QWidget& page) {
  page.show();
  QApplication::processEvents();
}

void BM_PatientListOpen(benchmark::State& state) {
  const ui::DashboardContext context = bench_context();
  int rows = 0;
  for (auto _ : state) {
    ui::PatientListPage page(context);
    page.resize(1100, 700);
    settle(page);
    rows = page.table()->model()->rowCount();
    benchmark::DoNotOptimize(rows);
  }
  state.counters["patients"] = rows;
}
BENCHMARK(BM_PatientListOpen)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PatientListFilter(benchmark::State& state) {
  const ui::DashboardContext context = bench_context();
  ui::PatientListPage page(context);
  page.resize(1100, 700);
  settle(page);
  int rows = 0;
  for (auto _ : state) {
    page.set_search(QStringLiteral("P04321"));
    QApplication::processEvents();
    rows = page.table()->model()->rowCount();
    page.set_search(QString());
    QApplication::processEvents();
    benchmark::DoNotOptimize(rows);
  }
  state.counters["matches"] = rows;
}
BENCHMARK(BM_PatientListFilter)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ProgressPageOpen(benchmark::State& state) {
  const ui::DashboardContext context = bench_context();
  ui::ProgressPage page(context);
  page.resize(1100, 700);
  std::int64_t patient = 1;
  for (auto _ : state) {
    page.show_patient(patient);
    settle(page);
    patient = patient % bench::kPatients + 4999;  // a different patient each time
  }
}
BENCHMARK(BM_ProgressPageOpen)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  if (std::getenv("QT_QPA_PLATFORM") == nullptr)
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
