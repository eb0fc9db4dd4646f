#pragma once
// Where the simulated headset's poses come from: a BVH recording replayed in a loop
// (EGOREACH_SIMXR_MOTION), or a scripted seated patient (core's simulated patient on the
// default humanoid) who reaches for the targets the application describes through
// XR_EGOREACH_simulated_patient and answers the detection question
// and questionnaires. Both turn a body pose
// into what a headset reports with core's derive_tracked_devices (with the trackers and hand
// joints the settings ask for, both controllers held as EGOREACH_SIMXR_GRIP_OFFSET says).
// Unless EGOREACH_SIMXR_CALIBRATION=0, both first perform the in-headset calibration
// (tracking/calibration_sequence.h) on its fixed schedule from the session's first focused
// frame, with their own skeleton (the replay's postures start from the recording's first
// frame), for the six postures' windows of one attempt; then the patient plays, or the
// recording plays from its first frame. A restless patient (EGOREACH_SIMXR_RESTLESS=1)
// sways on the chair through every attempt instead of holding still.
// Units: seconds of the session clock, metres; frame: world = STAGE.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "egoreach/core/result.h"
#include "egoreach/core/tracking/tracked_devices.h"
#include "settings.h"

namespace egoreach::simxr {

// What the devices report at one time.
struct DeviceSample {
  tracking::TrackedDevices devices;
  std::array<bool, 2> select{};  // the select button (trigger) of each hand
};

// The scene the application describes (XR_EGOREACH_simulated_patient), in world and seconds.
struct PatientScene {
  double time_s = 0.0;
  std::optional<task::Handedness> hand;  // the hand that plays, when the application says
  bool target_active = false;
  std::uint32_t target_serial = 0;
  glm::vec3 target_m{0.0f};
  float target_radius_m = 0.05f;
  bool target_on_body = false;
  bool target_held = false;
  std::optional<glm::vec3> displayed_hand_m;
  bool question_active = false;
  std::uint32_t question_serial = 0;
  float question_gain_db = 0.0f;
  std::optional<std::array<glm::vec3, 2>> buttons_m;  // yes, no
  // A questionnaire's page: its item's serial, its buttons (the scale's points from the
  // lowest, then confirm) and the point chosen (-1 for none).
  struct Form {
    std::uint32_t serial = 0;
    std::vector<glm::vec3> buttons_m;
    int selected = -1;
  };
  std::optional<Form> form;
};

struct PatientAnswer {
  std::uint32_t question_serial = 0;
  bool noticed = false;  // "no": the distortion was noticed
};

class PoseSource {
 public:
  virtual ~PoseSource() = default;
  // The devices at time_s. Times may come in any order; a scripted patient moves forward
  // with the latest time asked and answers an earlier one from the frames it has kept.
  virtual const DeviceSample& sample(double time_s) = 0;
  virtual void observe(const PatientScene& /*scene*/) {}
  // The session's first focused frame is displayed at time_s: a patient who calibrates
  // (Settings::calibration) performs the in-headset calibration's schedule from there.
  virtual void focus(double /*time_s*/) {}
  // The answer to the latest question, once given.
  virtual std::optional<PatientAnswer> answer() const { return std::nullopt; }
};

// The source the settings ask for: the BVH replay when EGOREACH_SIMXR_MOTION is set, the
// scripted patient otherwise. Errors name the file (and line) or the setting.
Result<std::unique_ptr<PoseSource>> make_pose_source(const Settings& settings);

}  // namespace egoreach::simxr
