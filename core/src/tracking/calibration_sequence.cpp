#include "egoreach/core/tracking/calibration_sequence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

namespace egoreach::tracking {
namespace {

bool is_movement(CalibrationPosture posture) {
  return posture == CalibrationPosture::kTurnWrists || posture == CalibrationPosture::kBendElbows;
}

}  // namespace

CalibrationSequence::CalibrationSequence(const SequenceTiming& timing,
                                         const HeadsetOptions& options)
    : timing_(timing), options_(options) {}

void CalibrationSequence::start_attempt(int attempt) {
  attempt_ = attempt;
  samples_ = {};
  steady_run_.clear();
  window_ = -1;
  state_ = State::kAsking;
}

void CalibrationSequence::fail_attempt(const std::string& why) {
  message_ = why;
  state_ = State::kRetrying;
}

void CalibrationSequence::close_posture() {
  if (is_movement(posture_) || !posture_samples(samples_, posture_).empty())
    return;
  char why[160];
  std::snprintf(why, sizeof why,
                "not held still (under %.0f cm/s for %d frames): hold it until the next "
                "instruction",
                timing_.steady_speed_mps * 100.0, timing_.steady_frames);
  fail_attempt(std::string("calibration, ") + calibration_posture_name(posture_) + ": " + why);
}

bool CalibrationSequence::steady(double time_s, const TrackedDevices& devices) {
  // The newest frame at least the baseline ago (a microsecond's slack for frame times that
  // add up to it in floating point).
  const double baseline_s = timing_.speed_baseline_s - 1e-6;
  recent_.emplace_back(time_s, devices);
  while (recent_.size() > 2 && recent_[1].first <= time_s - baseline_s)
    recent_.pop_front();
  const auto& [then_s, then] = recent_.front();
  if (!(time_s - then_s >= baseline_s))
    return false;
  const double dt = time_s - then_s;
  const DevicePose* now_poses[] = {&devices.head, &devices.grip[kLeft], &devices.grip[kRight]};
  const DevicePose* then_poses[] = {&then.head, &then.grip[kLeft], &then.grip[kRight]};
  for (int i = 0; i < 3; ++i) {
    if (!now_poses[i]->valid || !then_poses[i]->valid)
      return false;
    const double speed = glm::distance(now_poses[i]->position_m, then_poses[i]->position_m) / dt;
    if (!(speed < timing_.steady_speed_mps))
      return false;
  }
  return true;
}

CalibrationSequence::State CalibrationSequence::update(double time_s,
                                                       const TrackedDevices& devices) {
  if (state_ == State::kCalibrated || state_ == State::kFailed)
    return state_;
  const int attempt = static_cast<int>(std::floor(std::max(time_s, 0.0) / timing_.attempt_s()));
  if (attempt != attempt_) {
    if (attempt >= timing_.max_attempts) {
      state_ = State::kFailed;
      return state_;
    }
    start_attempt(attempt);
  }
  const double local_s = time_s - attempt * timing_.attempt_s();
  const int window =
      std::min(static_cast<int>(local_s / timing_.posture_s), kCalibrationPostureCount);
  if (window != window_) {
    if (state_ == State::kAsking && window_ >= 0)
      close_posture();
    window_ = window;
    if (state_ == State::kAsking) {
      if (window == kCalibrationPostureCount) {
        auto calibration = calibrate_in_headset(samples_, options_);
        if (calibration) {
          calibration_ = std::move(calibration).value();
          state_ = State::kCalibrated;
          return state_;
        }
        fail_attempt(calibration.error());
      } else {
        posture_ = static_cast<CalibrationPosture>(window);
        steady_run_.clear();
      }
    }
  }
  const bool still = steady(time_s, devices);
  if (state_ != State::kAsking)
    return state_;
  const double phase_s = local_s - window * timing_.posture_s;
  if (phase_s < timing_.settle_s)
    return state_;
  std::vector<TrackedDevices>& taken = posture_samples(samples_, posture_);
  if (is_movement(posture_)) {
    if (phase_s < timing_.posture_s - 0.1)
      taken.push_back(devices);
  } else if (taken.empty()) {
    if (!still) {
      steady_run_.clear();
    } else {
      steady_run_.push_back(devices);
      if (static_cast<int>(steady_run_.size()) >= timing_.steady_frames)
        taken = steady_run_;
    }
  }
  return state_;
}

Status follow_calibration_schedule(PosturePerformer& performer, const SequenceTiming& timing,
                                   double time_s, Pose& pose) {
  const double local_s = std::fmod(std::max(time_s, 0.0), timing.attempt_s());
  const int window = static_cast<int>(local_s / timing.posture_s);
  if (window >= kCalibrationPostureCount)
    return performer.pose_at(CalibrationPosture::kUpright, 0.0, pose);
  return performer.pose_at(static_cast<CalibrationPosture>(window),
                           local_s - window * timing.posture_s, pose);
}

}  // namespace egoreach::tracking
