#pragma once
// The trial shape most games share: targets shown one after the other, each activated by
// the displayed hand held on it for its dwell (a self-contact on the spot for a skin
// target, the palm centre within the radius for an air target), each with its own time
// limit after which it counts as missed and the next one is shown. The trial is over when
// the last target is activated or missed, or at the overall timeout. The record follows
// task::TrialRecord: targets[0] is the hand's start (activated at the trial's start), so
// compute_trial_metrics gives one reach per activated target.
// Units: seconds (session clock), metres, dB; frame: world.

#include <limits>
#include <optional>
#include <vector>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/task/body_target.h"
#include "egoreach/core/task/dwell_timer.h"
#include "egoreach/core/task/trial_record.h"
#include "framework/game.h"
#include "framework/scene.h"

namespace egoreach::games {

struct SequenceTarget {
  task::Target target;
  // The thesis roles are the only ones trial records have: air targets are kAir, the thigh
  // kLeg, every other skin spot kChest; `target.name` says which spot it is.
  task::TargetRole role = task::TargetRole::kAir;
  double dwell_s = 0.1;
  double time_limit_s = std::numeric_limits<double>::infinity();  // from its appearance
};

class TargetSequenceTrial {
 public:
  // `body` must outlive the trial.
  explicit TargetSequenceTrial(const BodyModel& body, float contact_gap_m = task::kSelfContactGapM)
      : body_(&body), contact_gap_m_(contact_gap_m) {}

  // Starts a trial: `start_palm_world_m` is where the hand is (the record's targets[0]).
  // Precondition: !targets.empty(), timeout_s > 0.
  void start(std::vector<SequenceTarget> targets, const TrialStart& start,
             glm::vec3 start_palm_world_m, task::Handedness hand, double timeout_s);
  TrialPhase update(const GameFrame& frame);
  const Scene& scene() const { return scene_; }

  // Activated targets, counted from the first sequence target (the start excluded).
  bool activated(std::size_t sequence_index) const;
  task::TrialRecord take_record();

 private:
  void show(std::size_t index, const BodyState& state, double time_s);

  const BodyModel* body_;
  float contact_gap_m_;
  std::vector<SequenceTarget> targets_;
  std::size_t current_ = 0;
  double timeout_s_ = 0.0;
  bool over_ = true;
  task::DwellTimer dwell_;
  Scene scene_;
  task::TrialRecord record_;
};

}  // namespace egoreach::games
