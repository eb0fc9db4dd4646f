#pragma once
// A demonstration clinic: an administrator and a therapist account, several patients
// with kiosk accounts, calibrations, staircase runs, prescriptions and a few sessions per
// patient played by simulated patients (trials with metrics and motion), and over the
// four weeks before now each patient's questionnaires (characterisation, VEQ and IMI
// weekly, SUS and AEQ at the end) and clinical scales (Fugl-Meyer, ARAT, Box and Block at
// baseline, mid-program and the end, improving), answered item by item and scored by
// core's scorer on the built-in definitions (instruments::load_default_catalogue()).
// Deterministic for a given seed.

#include <cstdint>
#include <string>
#include <vector>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/password_hasher.h"

namespace egoreach::db {

struct DemoOptions {
  int patient_count = 6;
  int sessions_per_patient = 3;
  int trials_per_session = 20;
  std::uint32_t seed = 1;
  PasswordCost password_cost = PasswordCost::interactive();
};

struct DemoAccount {
  std::string username;
  std::string password;
  std::string role;
};

struct DemoSummary {
  std::vector<DemoAccount> accounts;
  std::vector<std::int64_t> patient_ids;
  int sessions = 0;
  int trials = 0;
};

// Refuses a database that already has patients (a demo never mixes with real data).
Result<DemoSummary> create_demo_clinic(const Database& db, const DemoOptions& options = {});

}  // namespace egoreach::db
