#pragma once
// The sessions of the demonstration clinic, played by simulated patients through the real
// games (SPEC section 8, `egoreach-cli demo`): each demo patient gets a program prescribing
// the reaching and self-touch games (same gain policy and safety limits as the demo's
// program), then its sessions, alternating the two games, dated every other day up to
// now, each played headlessly like `simulate-session`.

#include <cstdint>
#include <vector>

#include "egoreach/db/database.h"

namespace egoreach::session {

struct DemoSessionsSummary {
  int sessions = 0;
  int trials = 0;
};

Result<DemoSessionsSummary> play_demo_sessions(const db::Database& database,
                                               const std::vector<std::int64_t>& patient_ids,
                                               int sessions_per_patient, int trials_per_session,
                                               std::uint64_t seed);

}  // namespace egoreach::session
