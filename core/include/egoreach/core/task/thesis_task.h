#pragma once
// The thesis's reaching task (section 4.4.1, SPEC section 4) as a state machine driven frame
// by frame by the game, with the time passed in:
//   kTouchT1   T1 (a skin target) is shown; a self-contact on it held for a random dwell in
//              [200, 300] ms (seeded) activates it, and the next target appears;
//   kReachT2   T2 (the air target or the other skin target) is shown; held for 100 ms it
//              activates, and T1 is shown again;
//   kReturnT1  back on T1, held for 100 ms (the same dwell as T2: the thesis gives none);
//   kQuestion  the detection question is asked; answer() ends the trial;
//   kDone      the trial is over (answered, or timed out before the question).
// The four target orders are those of calibration::TargetSequence. For the air sequences the
// air target is placed at the trial's start, from T1 and the unused skin target T3 in that
// frame's pose (air_target.h); when that is impossible start_trial() says so. Which hand
// activates the targets is the game's choice (the displayed hand, as the patient sees it).
// Units: seconds, metres, dB; frame: world.

#include <cstdint>
#include <optional>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/body/body_state.h"
#include "egoreach/core/calibration/seeded_rng.h"
#include "egoreach/core/result.h"
#include "egoreach/core/task/dwell_timer.h"
#include "egoreach/core/task/trial_record.h"

namespace egoreach::task {

struct ThesisTaskConfig {
  Handedness handedness = Handedness::kRight;
  double t1_dwell_min_s = 0.2;
  double t1_dwell_max_s = 0.3;
  double next_dwell_s = 0.1;            // T2, and T1 on the return
  float air_distance_fraction = 0.75f;  // d = fraction x arm length
  double timeout_s = 20.0;              // from the trial's start to the question
  float contact_gap_m = kSelfContactGapM;
  float target_radius_m = kThesisTargetRadiusM;
  std::uint64_t seed = 1;
};

// Errors naming the field: dwell bounds, negative or non-finite durations, fractions.
Status validate(const ThesisTaskConfig& config);

enum class TaskPhase { kIdle, kTouchT1, kReachT2, kReturnT1, kQuestion, kDone };
const char* to_string(TaskPhase phase);

// What the game shows this frame.
struct ShownTarget {
  TargetRole role = TargetRole::kChest;
  glm::vec3 position_world_m{0.0f};
  bool held = false;  // the hand is on it and its dwell is running
};

// Per-frame input: the hand that activates targets, and the points recorded.
struct TaskFrame {
  double time_s = 0.0;
  HandSample hand;
  glm::vec3 real_palm_world_m{0.0f};
  glm::vec3 displayed_palm_world_m{0.0f};
  glm::vec3 trunk_world_m{0.0f};  // e.g. the chest joint, for trunk compensation
};

class ThesisTask {
 public:
  // `body` (the patient's, whose surface carries the skin targets) must outlive the task.
  static Result<ThesisTask> create(const BodyModel& body, const ThesisTaskConfig& config);

  // Starts a trial at time_s with the gain in force. `state` is the body in this frame's
  // pose (for the skin targets' positions and the arm length). Errors: a trial running, the
  // air target impossible for this body (the spheres do not intersect).
  Status start_trial(calibration::TargetSequence sequence, double gain_db, const BodyState& state,
                     double time_s);
  // One frame. `state` is the pose the skin targets follow (the one the hand is seen on).
  TaskPhase update(const BodyState& state, const TaskFrame& frame);
  // Answers the question. Precondition: phase() == kQuestion.
  void answer(calibration::Answer answer, double time_s);

  TaskPhase phase() const { return phase_; }
  std::optional<ShownTarget> shown_target() const;
  // The record so far; after kDone, complete but for the metrics (compute_trial_metrics).
  const TrialRecord& record() const { return record_; }
  TrialRecord take_record();
  const ThesisTargets& targets() const { return targets_; }
  const ThesisTaskConfig& config() const { return config_; }

 private:
  ThesisTask(const BodyModel& body, const ThesisTaskConfig& config, ThesisTargets targets);
  const Target& target_of(TargetRole role) const;
  glm::vec3 position_of(TargetRole role, const BodyState& state) const;
  void show(int target_index, const BodyState& state, double time_s);

  const BodyModel* body_;
  ThesisTaskConfig config_;
  ThesisTargets targets_;
  Target air_;
  calibration::SeededRng rng_;
  TaskPhase phase_ = TaskPhase::kIdle;
  int current_ = -1;  // index into record_.targets of the shown target
  glm::vec3 current_pos_world_m_{0.0f};
  DwellTimer dwell_;
  TrialRecord record_;
};

}  // namespace egoreach::task
