#pragma once
// The efficiency study of the JND estimators (SPEC section 9): on simulated
// patients with thresholds drawn uniformly in [min_threshold_db, max_threshold_db], the
// root mean square error and the bias of the JND of
//  - the thesis staircases of one sign (interleaved, 2 start values x 1, 2 or 4 sequences),
//    JND = mean of each staircase's last-k reversal mean;
//  - the maximum-likelihood fit on those same trials;
//  - the psi-marginal method stopped after a given number of trials;
// against the mean number of trials each used. A censored estimate counts with the bound it
// reports (what the product would store), and the row counts how many were censored.
// Seeded: the same config gives the same table.

#include <cstdint>
#include <string>
#include <vector>

#include "egoreach/core/result.h"

namespace egoreach::calibration {

struct EfficiencyStudyConfig {
  int runs = 100;  // simulated patients
  std::uint64_t seed = 1;
  double min_threshold_db = 0.5;
  double max_threshold_db = 6.0;
  double min_spread_db = 0.5;  // each patient's spread, log-uniform in this range
  double max_spread_db = 2.0;
  double guess_rate = 0.02;  // of the simulated patients (and assumed by fit and psi)
  double lapse_rate = 0.02;
  std::vector<int> staircase_sequences{1, 2, 4};  // target sequences: 2, 4, 8 staircases
  std::vector<int> psi_trials{10, 20, 30, 40, 60, 80};
  int last_k = 4;  // reversals averaged per staircase
};

Status validate(const EfficiencyStudyConfig& config);

struct EfficiencyRow {
  std::string method;  // "staircase-reversals", "staircase-fit", "psi"
  int staircases = 0;  // staircases per sign (0 for psi)
  double mean_trials = 0.0;
  double rmse_db = 0.0;  // of (estimate - patient's P(no) = 0.5 level)
  double bias_db = 0.0;  // mean of (estimate - truth)
  int censored = 0;      // runs whose estimate was a bound (included, with that bound)
  int failures = 0;      // runs where the estimator gave no value (excluded from the stats)
};

Result<std::vector<EfficiencyRow>> run_efficiency_study(const EfficiencyStudyConfig& config);

}  // namespace egoreach::calibration
