#pragma once
// The haptic pulses an application asked for, kept in order and, when EGOREACH_SIMXR_HAPTICS_LOG
// names a file, appended to it as one line each, flushed at once, so a test or a person sees
// every pulse even if the application crashes afterwards:
//   apply <time_ns> <action name> <user path> duration_ns=<d> frequency_hz=<f> amplitude=<a>
//   stop <time_ns> <action name> <user path>
// <time_ns> is the runtime's clock (CLOCK_MONOTONIC) when the call was made; a duration of
// XR_MIN_HAPTIC_DURATION (-1) is the runtime's minimum, a frequency of 0 unspecified.

#include <cstdio>
#include <memory>
#include <string>

#include "egoreach/core/result.h"

namespace egoreach::simxr {

class HapticsLog {
 public:
  // Opens `path` for appending. Errors name the path.
  static Result<std::unique_ptr<HapticsLog>> open(const std::string& path);
  ~HapticsLog();
  HapticsLog(const HapticsLog&) = delete;
  HapticsLog& operator=(const HapticsLog&) = delete;

  void apply(long long time_ns, const std::string& action, const std::string& user_path,
             long long duration_ns, float frequency_hz, float amplitude);
  void stop(long long time_ns, const std::string& action, const std::string& user_path);

 private:
  explicit HapticsLog(std::FILE* file) : file_(file) {}
  std::FILE* file_;
};

}  // namespace egoreach::simxr
