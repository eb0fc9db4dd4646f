#pragma once
// A whole session played headlessly by a simulated patient, through the real game code and
// the real database writes: what `egoreach-play --headless` and `egoreach-cli
// simulate-session` run. The simulated patient is synthetic (the default humanoid at the
// patient's height) unless a BVH recording is given to replay; frames step at 90 Hz on a
// fixed clock and nothing is shown.

#include <optional>
#include <string>

#include "session/played_session.h"

namespace egoreach::session {

struct HeadlessOptions : SessionOptions {
  std::optional<std::string> motion_bvh;  // replay this recording instead of the synthetic model
};
using HeadlessResult = SessionResult;

// Errors name the problem (unknown patient or game, a prescription the limits reject, a
// BVH file and line); a session already started ends aborted, its committed trials kept.
Result<HeadlessResult> run_headless_session(const db::Database& database, const db::Principal& who,
                                            const HeadlessOptions& options);

}  // namespace egoreach::session
