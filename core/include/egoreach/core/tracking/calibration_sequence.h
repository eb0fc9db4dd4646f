#pragma once
// The in-headset calibration as a session runs it, frame by frame (headset_calibration.h):
// the postures asked in turn on a fixed schedule, each held posture taken once it is held
// steady, each movement recorded while it is made, then the calibration computed; a failed
// attempt (a posture not held, a movement that cannot determine a hand's offset, implausible
// proportions) is said and the sequence starts again, a bounded number of times.
//
// The schedule is fixed so that a scripted patient who cannot see the game's instructions
// (the simulated runtime's, which only sees OpenXR) can follow it from the session's start:
// attempt a begins at a * attempt_s(); in it, posture k (CalibrationPosture's order) is asked
// during [k, k + 1) * posture_s, and a seventh window of posture_s shows the outcome of a
// failed attempt before the next one. The patient has settle_s to get into a posture; a
// held posture is then taken from the first run of steady_frames consecutive frames in which
// the headset and both controllers move slower than steady_speed_mps, each speed measured
// over the last speed_baseline_s so that a millimetre of tracking jitter between frames does
// not count as motion (steady: still enough for a median to be the posture); a movement is
// recorded
// over the rest of its window but its last tenth of a second. The calibration is computed at
// the end of the sixth window; a success ends the sequence there.
// Units: seconds since the sequence began, metres per second.

#include <deque>
#include <optional>
#include <string>
#include <utility>

#include "egoreach/core/tracking/calibration_postures.h"
#include "egoreach/core/tracking/headset_calibration.h"

namespace egoreach::tracking {

struct SequenceTiming {
  double posture_s = 4.0;
  double settle_s = 1.0;
  double steady_speed_mps = 0.05;
  double speed_baseline_s = 0.1;
  int steady_frames = 30;  // a third of a second at 90 Hz
  int max_attempts = 3;

  double attempt_s() const { return (kCalibrationPostureCount + 1) * posture_s; }
};

class CalibrationSequence {
 public:
  enum class State {
    kAsking,      // a posture is asked (posture())
    kRetrying,    // this attempt failed (message()); the next one starts with its window
    kCalibrated,  // calibration() holds the result
    kFailed,      // every attempt failed (message() says the last reason)
  };

  explicit CalibrationSequence(const SequenceTiming& timing = {},
                               const HeadsetOptions& options = {});

  // One frame: its time (non-decreasing) and what the headset tracks. Returns the state.
  State update(double time_s, const TrackedDevices& devices);

  State state() const { return state_; }
  CalibrationPosture posture() const { return posture_; }
  int attempt() const { return attempt_; }  // 0-based
  // Why the attempt (or the whole sequence) failed: "calibration, <posture>: <why>".
  const std::string& message() const { return message_; }
  // Precondition: state() == kCalibrated.
  const HeadsetCalibration& calibration() const { return *calibration_; }
  const SequenceTiming& timing() const { return timing_; }

 private:
  void start_attempt(int attempt);
  void close_posture();
  void fail_attempt(const std::string& why);
  bool steady(double time_s, const TrackedDevices& devices);

  SequenceTiming timing_;
  HeadsetOptions options_;
  State state_ = State::kAsking;
  int attempt_ = -1;
  CalibrationPosture posture_ = CalibrationPosture::kUpright;
  int window_ = -1;  // the window of the attempt the last frame fell in
  CalibrationSamples samples_;
  std::vector<TrackedDevices> steady_run_;
  std::deque<std::pair<double, TrackedDevices>> recent_;  // the last speed_baseline_s
  std::string message_;
  std::optional<HeadsetCalibration> calibration_;
};

// The scripted patient's side of the schedule: the posture asked at time_s (upright in the
// outcome window), performed by `performer` from the window's start, repeated every attempt.
Status follow_calibration_schedule(PosturePerformer& performer, const SequenceTiming& timing,
                                   double time_s, Pose& pose);

}  // namespace egoreach::tracking
