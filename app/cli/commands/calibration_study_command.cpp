// egoreach-cli calibration-study: the efficiency study of the JND estimators on simulated
// patients (core/calibration/efficiency_study.h), printed as a whitespace-separated table.

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/argument_list.h"
#include "cli/commands/commands.h"
#include "egoreach/core/calibration/efficiency_study.h"

namespace egoreach::cli {

int run_calibration_study_command(const std::vector<std::string>& args) {
  OptionSpec spec;
  spec.valued = {"runs", "seed"};
  const Result<ArgumentList> parsed = ArgumentList::parse("calibration-study", args, spec);
  auto fail = [](const std::string& message) {
    std::fprintf(stderr, "egoreach-cli calibration-study: %s\n", message.c_str());
    return 2;
  };
  if (!parsed)
    return fail(parsed.error());
  const ArgumentList& list = parsed.value();
  if (!list.positional().empty()) {
    return fail("unexpected argument '" + list.positional().front() + "'");
  }
  calibration::EfficiencyStudyConfig config;
  if (list.has("runs")) {
    // Each run is a whole simulated calibration: beyond 10,000 a study takes hours.
    const Result<int> runs = list.integer_in("runs", 1, 10'000);
    if (!runs)
      return fail(runs.error());
    config.runs = runs.value();
  }
  if (list.has("seed")) {
    const Result<int> seed = list.integer("seed");
    if (!seed)
      return fail(seed.error());
    if (seed.value() < 0)
      return fail("option --seed must not be negative");
    config.seed = static_cast<std::uint64_t>(seed.value());
  }
  const Result<std::vector<calibration::EfficiencyRow>> rows =
      calibration::run_efficiency_study(config);
  if (!rows)
    return fail(rows.error());

  std::printf(
      "# JND estimators on %d simulated patients (seed %llu): thresholds uniform in "
      "[%.1f, %.1f] dB, spreads log-uniform in [%.1f, %.1f] dB, guess %.2f, lapse %.2f\n",
      config.runs, static_cast<unsigned long long>(config.seed), config.min_threshold_db,
      config.max_threshold_db, config.min_spread_db, config.max_spread_db, config.guess_rate,
      config.lapse_rate);
  std::printf("%-20s %10s %8s %8s %8s %8s %8s\n", "method", "staircases", "trials", "rmse_db",
              "bias_db", "censored", "failures");
  for (const calibration::EfficiencyRow& row : rows.value()) {
    std::printf("%-20s %10d %8.1f %8.3f %+8.3f %8d %8d\n", row.method.c_str(), row.staircases,
                row.mean_trials, row.rmse_db, row.bias_db, row.censored, row.failures);
  }
  std::fflush(stdout);
  return 0;
}

}  // namespace egoreach::cli
