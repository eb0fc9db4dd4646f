#pragma once
// The simulated runtime's settings, read from the environment once per instance (SPEC section
// 8 and docs/architecture.md). A malformed value refuses the instance with a message naming
// the variable, so a test never runs on a setting it did not mean.
// Units: seconds, metres, dB, Hz, pixels.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "egoreach/core/result.h"
#include "egoreach/core/task/thesis_targets.h"
#include "egoreach/core/tracking/grip_offset.h"
#include "egoreach/core/tracking/tracked_devices.h"

namespace egoreach::simxr {

// How the scripted patient answers the detection question.
struct AnswerPolicy {
  enum class Kind {
    kObserver,   // a seeded psychometric observer whose JND is threshold_db (SPEC section 5)
    kYes,        // always "yes" (never notices)
    kNo,         // always "no" (always notices)
    kThreshold,  // "no" exactly when |gain| >= threshold_db
  };
  Kind kind = Kind::kObserver;
  double threshold_db = 2.0;
};

struct Settings {
  std::optional<std::string> motion_bvh;          // EGOREACH_SIMXR_MOTION: replay (looped)
  std::optional<std::int64_t> exit_after_frames;  // EGOREACH_SIMXR_FRAMES
  std::optional<std::string> dump_dir;            // EGOREACH_SIMXR_DUMP
  std::int64_t dump_every = 1;                    // EGOREACH_SIMXR_DUMP_EVERY
  std::optional<std::int64_t> lose_after_frames;  // EGOREACH_SIMXR_FAIL_AFTER_FRAMES
  std::optional<std::string> haptics_log;         // EGOREACH_SIMXR_HAPTICS_LOG
  AnswerPolicy answer;                            // EGOREACH_SIMXR_ANSWER
  // How the scripted patient answers a questionnaire's items: the point it chooses on item
  // k (0-based, every item of every questionnaire in turn) is entry k modulo the list's
  // length, counted from the scale's lowest point (0) and kept on the scale; empty: the
  // middle point. EGOREACH_SIMXR_QUESTIONNAIRE_ANSWERS=3,6,0,... (each 0 to 15).
  std::vector<int> questionnaire_answers;
  double refresh_hz = 90.0;       // EGOREACH_SIMXR_REFRESH_HZ
  std::uint32_t eye_width = 720;  // EGOREACH_SIMXR_EYE_SIZE=WxH
  std::uint32_t eye_height = 800;
  task::Handedness hand = task::Handedness::kRight;  // EGOREACH_SIMXR_HAND
  float patient_height_m = 1.70f;                    // EGOREACH_SIMXR_PATIENT_HEIGHT_M
  std::uint64_t seed = 1;                            // EGOREACH_SIMXR_SEED
  // Vive trackers worn (XR_HTCX_vive_tracker_interaction is offered when any is), by role:
  // EGOREACH_SIMXR_TRACKERS=left_elbow,right_elbow,chest,waist (any of them, comma-separated).
  std::array<bool, tracking::kTrackerRoleCount> trackers{};
  bool hand_tracking = false;  // EGOREACH_SIMXR_HAND_TRACKING=1: XR_EXT_hand_tracking offered
  bool controllers = true;     // EGOREACH_SIMXR_CONTROLLERS=0: grips and aims never tracked
  // How the patient holds both controllers off the default (grip_offset.h):
  // EGOREACH_SIMXR_GRIP_OFFSET=depth_m,lateral_m,roll_deg,pitch_deg,yaw_deg.
  tracking::GripHold grip_hold;
  // EGOREACH_SIMXR_CALIBRATION=0: the patient does not perform the in-headset calibration's
  // postures from the first focused frame (for clients that do not ask for them).
  bool calibration = true;
  // EGOREACH_SIMXR_RESTLESS=1: the patient sways on the chair through the calibration, never
  // holding a posture still.
  bool restless = false;
  // EGOREACH_SIMXR_PACING=free: frames come as fast as the application asks, their display
  // times still one period apart (a virtual clock; for tests), instead of real time.
  bool free_pacing = false;
  // What xrEnumerateSwapchainFormats lists, in order (GL internal formats):
  // EGOREACH_SIMXR_SWAPCHAIN_FORMATS=GL_SRGB8_ALPHA8,GL_RGBA8,... (default_swapchain_formats()).
  std::vector<std::int64_t> swapchain_formats;

  bool any_tracker() const;
};

// The variables' value or nullptr; std::getenv in the runtime, a map in tests.
using Environment = std::function<const char*(const char*)>;

// Errors name the variable, the value and the accepted range.
Result<Settings> read_settings(const Environment& environment);

}  // namespace egoreach::simxr
