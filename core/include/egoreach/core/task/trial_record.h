#pragma once
// What a game records of one trial (SPEC section 4): its targets, timings, success, whether
// it timed out, the gain in force, the real and displayed hand trajectories (palm centres)
// and the trunk's, and per reach the kinematic metrics of both hands with the rules used.
// Units: seconds (the game's clock), metres, dB; frame: world.

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "egoreach/core/calibration/answer.h"
#include "egoreach/core/calibration/calibration_run.h"
#include "egoreach/core/metrics/reach_metrics.h"
#include "egoreach/core/task/thesis_targets.h"

namespace egoreach::task {

enum class TargetRole { kChest, kLeg, kAir };
const char* to_string(TargetRole role);

struct TargetRecord {
  TargetRole role = TargetRole::kChest;
  std::string name;
  glm::vec3 position_world_m{0.0f};   // where it was at activation (when shown, until then)
  std::optional<double> shown_s;      // when it appeared (the go signal of its reach)
  std::optional<double> contact_s;    // when the uninterrupted hold that activated it began
  std::optional<double> activated_s;  // when its dwell completed
};

struct ReachRecord {
  int target = 0;        // index into TrialRecord::targets: the target this reach goes to
  double start_s = 0.0;  // the target's appearance
  double end_s = 0.0;    // its activation
  glm::vec3 target_world_m{0.0f};
  std::optional<metrics::ReachMetrics> real;
  std::optional<metrics::ReachMetrics> displayed;
  std::string real_error;  // why `real` is empty (e.g. an unbridgeable tracking gap)
  std::string displayed_error;
};

struct TrialRecord {
  calibration::TargetSequence sequence = calibration::TargetSequence::chest_air_chest;
  Handedness handedness = Handedness::kRight;
  double gain_db = 0.0;  // the gain in force during the trial
  double start_s = 0.0;
  std::optional<double> question_s;  // when the detection question was asked
  std::optional<double> answered_s;
  std::optional<calibration::Answer> answer;
  double t1_dwell_s = 0.0;  // the random T1 dwell drawn for this trial
  // T1, T2, then T1 again for the return (the same spot, its own timings).
  std::vector<TargetRecord> targets;
  bool success = false;    // every target activated before the timeout
  bool timed_out = false;  // the trial's time limit passed first
  metrics::Trajectory real_hand;
  metrics::Trajectory displayed_hand;
  metrics::Trajectory trunk;
  std::vector<ReachRecord> reaches;
};

// One reach per activated target after the first (T1 -> T2, T2 -> T1): the samples from the
// target's appearance to its activation, with that target as the reach's target and the
// trunk trajectory for compensation. Replaces `record.reaches`.
void compute_trial_metrics(TrialRecord& record, const metrics::MetricsOptions& options = {});

}  // namespace egoreach::task
