#pragma once
// The headset through OpenXR 1.0 and the system's loader: the instance (XR_KHR_opengl_enable
// with the Xlib / GLX binding, or XR_MND_headless for a session that renders nothing; hand
// tracking, Vive trackers and the simulated runtime's patient when the runtime offers
// them), the head-mounted system, the session and its life (session_lifecycle.h), a STAGE
// (or LOCAL) world space, the action set (grip and aim poses of both hands, select,
// haptics; suggested bindings for the simple controller, Oculus Touch, Valve Index and HTC
// Vive), stereo swapchains of a listed colour format, and the frame loop: begin_frame()
// waits for the runtime's next frame, end_frame() renders both eyes and submits them.
//
// Frames: world = the STAGE space (floor at y = 0), or LOCAL lowered by the seated eye
// height when the runtime has no STAGE. Units: metres, seconds (session time from the
// first frame's predicted display time).

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "egoreach/core/result.h"
#include "egoreach/core/tracking/tracked_devices.h"
#include "render/renderer.h"
#include "xr/glx_binding.h"

namespace egoreach::xr {

struct HeadsetOptions {
  // The context to render the eyes in; null: a headless session (XR_MND_headless), which
  // tracks and times frames but shows nothing.
  const GlxBinding* graphics = nullptr;
  // For a runtime without a STAGE space: the floor's depth below the head when the session
  // starts (the seated patient's eye height).
  float local_floor_below_head_m = 1.2f;
};

// A questionnaire's page as the scripted patient sees it: the item's serial, its buttons
// (the scale's points left to right, then confirm) and the point chosen (-1 for none).
struct PatientForm {
  std::uint32_t serial = 0;
  std::vector<glm::vec3> buttons_world_m;
  int selected = -1;
};

// What the simulated runtime's scripted patient is told each frame
// (XR_EGOREACH_simulated_patient), world frame.
struct PatientScene {
  int reaching_hand = tracking::kRight;
  bool target_active = false;
  std::uint32_t target_serial = 0;
  glm::vec3 target_world_m{0.0f};
  float target_radius_m = 0.0f;
  bool target_on_body = false;
  bool target_held = false;
  glm::vec3 displayed_palm_world_m{0.0f};
  bool question_active = false;
  std::uint32_t question_serial = 0;
  float question_gain_db = 0.0f;
  std::optional<std::array<glm::vec3, 2>> answer_buttons_world_m;  // yes, no
  std::optional<PatientForm> form;
};

class HeadsetSession {
 public:
  // Creates everything up to the attached actions and the swapchains; the session begins
  // when the runtime says it is ready (in begin_frame). Errors say what failed and what to
  // do (no runtime, no headset, no usable format, an OpenGL context too old).
  static Result<std::unique_ptr<HeadsetSession>> create(const HeadsetOptions& options);
  ~HeadsetSession();
  HeadsetSession(const HeadsetSession&) = delete;
  HeadsetSession& operator=(const HeadsetSession&) = delete;

  // Handles the runtime's events, waits until the session runs, then for its next frame
  // (xrWaitFrame, xrBeginFrame): that frame's predicted display time, strictly increasing.
  // Errors: the session can go no further (stop_reason()).
  Result<double> begin_frame();
  // Renders the uploaded frame for both eyes (when the runtime wants it shown) and ends
  // the frame. A null renderer submits no layer. Errors: a swapchain or the session failed.
  Status end_frame(render::Renderer* renderer);

  // Every device at the frame's predicted display time (invalid ones marked so), after
  // syncing the actions. Call between begin_frame and end_frame.
  void locate(tracking::TrackedDevices& devices);
  // Select went down since the previous locate(), per hand (tracking::kLeft, kRight).
  bool select_pressed(int hand) const { return select_pressed_[static_cast<std::size_t>(hand)]; }
  // A short vibration of that hand's controller.
  void pulse(int hand);

  bool has_simulated_patient() const;
  // Tells the simulated runtime's patient what it sees this frame; ignored without it.
  void show_patient_scene(const PatientScene& scene);

  // Why the session stopped before the application ended it; empty while it runs or after
  // exit().
  std::optional<std::string> interruption() const;
  // Ends the session the OpenXR way (xrRequestExitSession, empty frames until the runtime
  // says EXITING), waiting at most timeout_s.
  void exit(double timeout_s = 5.0);
  // The runtime, the system, the format and size of the eyes, the world space, the
  // optional devices in use: one line.
  const std::string& description() const;

  struct State;  // OpenXR handles and per-frame state (headset_session.cpp)

 private:
  explicit HeadsetSession(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
  std::array<bool, tracking::kHandCount> select_pressed_{};
};

}  // namespace egoreach::xr
