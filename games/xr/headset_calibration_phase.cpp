#include "xr/headset_calibration_phase.h"

#include <array>
#include <cmath>
#include <optional>
#include <string>

#include <glm/geometric.hpp>

#include "egoreach/core/simulation/default_humanoid.h"
#include "render/draw_list.h"
#include "render/panel.h"

namespace egoreach::xr {
namespace {

using tracking::CalibrationPosture;
using tracking::CalibrationSequence;

const char* instruction(CalibrationPosture posture) {
  switch (posture) {
    case CalibrationPosture::kUpright:
      return "Sit upright, look straight ahead and let both arms hang at your sides.";
    case CalibrationPosture::kArmsOut:
      return "Hold both arms straight out to the sides at shoulder height, palms down.";
    case CalibrationPosture::kTouchLeftShoulder:
      return "Lay your right hand, holding its controller, on top of your left shoulder.";
    case CalibrationPosture::kTouchRightShoulder:
      return "Lay your left hand, holding its controller, on top of your right shoulder.";
    case CalibrationPosture::kTurnWrists:
      return "Keep your forearms still and slowly circle both hands at the wrists.";
    case CalibrationPosture::kBendElbows:
      return "Keep your upper arms still, thumbs forward, and bend and straighten both "
             "elbows.";
  }
  return "";
}

// Where the grip of a controller held the default way sits in the hand-tracking wrist's
// frame, per hand: both mounts of the default humanoid, which hang from the same Hand joint.
std::array<RigidTransform, tracking::kHandCount> grip_in_tracked_wrist() {
  const Skeleton skeleton = simulation::make_default_humanoid(1.7f);
  tracking::HeadsetOptions options;
  options.hand_tracking = true;
  const tracking::HeadsetModel model =
      tracking::make_headset_model(skeleton, simulation::make_seated_pose(skeleton), options)
          .value();  // the default humanoid has every role and upright directions
  std::array<RigidTransform, tracking::kHandCount> out{};
  const int wrist = static_cast<int>(tracking::HandJoint::kWrist);
  for (int side = 0; side < tracking::kHandCount; ++side) {
    const RigidTransform& w = model.hand_joints[side][wrist].in_joint;
    const RigidTransform& g = model.grip[side].in_joint;
    out[side] = {glm::normalize(glm::conjugate(w.rotation) * g.rotation),
                 w.apply_inverse(g.translation_m)};
  }
  return out;
}

// A hand without its controller but tracked gets the grip its wrist implies.
void grips_from_hands(const std::array<RigidTransform, tracking::kHandCount>& grip_in_wrist,
                      tracking::TrackedDevices& devices) {
  const int wrist = static_cast<int>(tracking::HandJoint::kWrist);
  for (int side = 0; side < tracking::kHandCount; ++side) {
    tracking::DevicePose& grip = devices.grip[side];
    const tracking::HandJoints& hand = devices.hands[side];
    if (grip.valid || !hand.valid || !hand.joints[wrist].valid)
      continue;
    const tracking::DevicePose& w = hand.joints[wrist];
    grip.position_m = w.position_m + w.orientation * grip_in_wrist[side].translation_m;
    grip.orientation = glm::normalize(w.orientation * grip_in_wrist[side].rotation);
    grip.valid = true;
  }
}

// The panel's words for the sequence's state at time_s.
render::PanelContent panel_content(const CalibrationSequence& sequence, double time_s) {
  const tracking::SequenceTiming& timing = sequence.timing();
  const double attempt_start_s = sequence.attempt() * timing.attempt_s();
  const double local_s = time_s - attempt_start_s;
  const int window = static_cast<int>(local_s / timing.posture_s);
  const int left_s =
      std::max(1, static_cast<int>(std::ceil((window + 1) * timing.posture_s - local_s)));
  const std::string attempt = "Attempt " + std::to_string(sequence.attempt() + 1) + " of " +
                              std::to_string(timing.max_attempts) + ". ";
  render::PanelContent content;
  if (sequence.state() == CalibrationSequence::State::kRetrying) {
    const int next_s =
        std::max(1, static_cast<int>(std::ceil(attempt_start_s + timing.attempt_s() - time_s)));
    content.title = "Calibration: once more";
    content.text =
        sequence.message() + ". The next attempt starts in " + std::to_string(next_s) + " s.";
    return content;
  }
  const CalibrationPosture posture = sequence.posture();
  const int step = static_cast<int>(posture) + 1;
  content.title = "Calibration " + std::to_string(step) + "/" +
                  std::to_string(tracking::kCalibrationPostureCount) + ": " +
                  tracking::calibration_posture_name(posture);
  content.text =
      std::string(instruction(posture)) + " " + attempt + std::to_string(left_s) + " s left.";
  return content;
}

}  // namespace

tracking::HeadsetOptions calibration_mount_options() {
  tracking::HeadsetOptions options;
  options.trackers.fill(true);
  options.hand_tracking = true;
  return options;
}

Result<CalibrationOutcome> run_headset_calibration(HeadsetSession& session,
                                                   const CalibrationPhaseOptions& options) {
  CalibrationSequence sequence(options.timing, calibration_mount_options());
  const std::array<RigidTransform, tracking::kHandCount> grip_in_wrist = grip_in_tracked_wrist();
  PatientScene scene;
  scene.reaching_hand =
      options.hand == task::Handedness::kLeft ? tracking::kLeft : tracking::kRight;
  std::optional<render::PanelPlacement> placement;
  std::optional<render::Panel> panel;
  render::DrawList list;
  tracking::TrackedDevices devices;
  CalibrationSequence::State last = sequence.state();
  for (;;) {
    if (options.stop != nullptr && options.stop->load(std::memory_order_relaxed))
      return make_error("stopped on request during the calibration");
    auto time_s = session.begin_frame();
    if (!time_s)
      return make_error("calibration: " + time_s.error());
    session.locate(devices);
    session.show_patient_scene(scene);
    grips_from_hands(grip_in_wrist, devices);
    const CalibrationSequence::State state = sequence.update(time_s.value(), devices);
    if (state == CalibrationSequence::State::kRetrying && last != state && options.log != nullptr) {
      std::fprintf(options.log, "egoreach-play: %s (attempt %d of %d)\n",
                   sequence.message().c_str(), sequence.attempt() + 1,
                   sequence.timing().max_attempts);
      std::fflush(options.log);
    }
    last = state;
    if (state == CalibrationSequence::State::kCalibrated) {
      (void)session.end_frame(nullptr);
      return CalibrationOutcome{sequence.calibration(), sequence.attempt() + 1};
    }
    if (state == CalibrationSequence::State::kFailed) {
      (void)session.end_frame(nullptr);
      return make_error("calibration failed after " +
                        std::to_string(sequence.timing().max_attempts) +
                        " attempts: " + sequence.message());
    }
    if (options.renderer != nullptr) {
      // The panel stays where it first opened, before the eyes; its words change with the
      // posture and the countdown.
      if (!placement && devices.head.valid) {
        placement = render::place_panel_before(
            devices.head.position_m, devices.head.orientation * glm::vec3(0.0f, 0.0f, -1.0f));
      }
      if (placement) {
        render::PanelContent content = panel_content(sequence, time_s.value());
        if (!panel || panel->content().title != content.title ||
            panel->content().text != content.text)
          panel.emplace(std::move(content), *placement);
        list.clear();
        panel->append(list, -1);
        options.renderer->upload(list);
      }
    }
    if (Status ended = session.end_frame(options.renderer); !ended)
      return make_error("calibration: " + ended.error());
    if (options.spectator != nullptr && options.renderer != nullptr)
      options.spectator->show(*options.renderer, render::RoomLayout{});
  }
}

}  // namespace egoreach::xr
