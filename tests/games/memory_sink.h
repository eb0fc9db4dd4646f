#pragma once
// A TrialSink that keeps everything in memory, for the games tests: every frame's gain and
// tracked pose, each trial, the session's report.

#include <vector>

#include "framework/trial_sink.h"

namespace egoreach::games::testing {

struct RecordedFrame {
  double time_s = 0.0;
  double gain_db = 0.0;
  int trial = 0;
  std::size_t tracked_joints = 0;
  std::size_t avatar_joints = 0;
};

class MemorySink final : public TrialSink {
 public:
  void on_frame(const FrameSample& frame) override {
    frames.push_back({frame.time_s, frame.gain_db, frame.trial, frame.tracked_global.size(),
                      frame.avatar_global.size()});
  }
  Status on_trial(const TrialResult& trial) override {
    trials.push_back(trial);
    return {};
  }
  Status on_session_end(const SessionReport& r) override {
    report = r;
    ended = true;
    return {};
  }

  std::vector<RecordedFrame> frames;
  std::vector<TrialResult> trials;
  SessionReport report;
  bool ended = false;
};

}  // namespace egoreach::games::testing
