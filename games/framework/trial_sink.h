#pragma once
// Where a session's data leaves the game: every frame's tracked pose (and the avatar's, and
// the gain the pipeline applied), each finished trial with its metrics, and the session's
// end. The database-backed sink lives in app/ (games never link the database); tests use an
// in-memory one. on_frame is called from the game loop every frame: it must not block.
// Units: seconds (session clock), metres, dB; frame: world.

#include <span>
#include <string>
#include <vector>

#include "egoreach/core/calibration/gain_policy.h"
#include "egoreach/core/result.h"
#include "egoreach/core/skeleton/pose.h"
#include "egoreach/core/task/trial_record.h"

namespace egoreach::games {

struct FrameSample {
  double time_s = 0.0;
  double gain_db = 0.0;  // the gain the motion pipeline applied in this frame
  int trial = 0;         // the trial this frame belongs to (0-based)
  std::span<const RigidTransform> tracked_global;  // the patient's tracked pose, world
  std::span<const RigidTransform> avatar_global;   // the displayed pose, world
};

struct TrialResult {
  int index = 0;  // 0-based within the session
  std::string game;
  task::TrialRecord record;  // metrics computed (record.reaches)
};

struct SessionReport {
  std::string game;
  calibration::GainDecision gain;  // the session's gain decision
  int trials = 0;
  int successes = 0;
  double end_time_s = 0.0;
  std::vector<calibration::NamedValue> summary;  // the game's (e.g. JND estimates)
};

class TrialSink {
 public:
  virtual ~TrialSink() = default;
  virtual void on_frame(const FrameSample& frame) = 0;
  // A failure (e.g. the database refused the trial) ends the session.
  virtual Status on_trial(const TrialResult& trial) = 0;
  virtual Status on_session_end(const SessionReport& report) = 0;
};

}  // namespace egoreach::games
