#pragma once
// The runtime's state: one instance at a time (the loader allows one a process), its
// sessions, spaces, swapchains, action sets and actions, each behind a handle. Every API
// function locks the runtime's mutex for its whole call, except xrWaitFrame while it sleeps.
// Handles are never reused within a process, so a destroyed handle stays invalid
// (XR_ERROR_HANDLE_INVALID) instead of naming a newer object.
// Frames: world = the STAGE space (Y up, metres, floor at y = 0).

#include <array>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <openxr/openxr.h>

#include "device_paths.h"
#include "egoreach/core/skeleton/pose.h"
#include "frame_timing.h"
#include "haptics_log.h"
#include "image_dump.h"
#include "paths.h"
#include "pose_source.h"
#include "settings.h"

namespace egoreach::simxr {

struct Session;

// Handles of one type: a value never handed out twice in the process, and its object.
template <typename Object>
class HandleTable {
 public:
  std::uint64_t insert(std::unique_ptr<Object> object);
  Object* find(std::uint64_t handle) const {
    const auto it = objects_.find(handle);
    return it == objects_.end() ? nullptr : it->second.get();
  }
  void erase(std::uint64_t handle) { objects_.erase(handle); }
  template <typename Predicate>
  void erase_if(Predicate predicate) {
    std::erase_if(objects_, [&](const auto& entry) { return predicate(*entry.second); });
  }
  void clear() { objects_.clear(); }
  std::vector<std::uint64_t> handles() const {
    std::vector<std::uint64_t> all;
    for (const auto& entry : objects_)
      all.push_back(entry.first);
    return all;
  }
  std::size_t size() const { return objects_.size(); }

 private:
  std::unordered_map<std::uint64_t, std::unique_ptr<Object>> objects_;
};

// An action's definition and state. Shared with the action spaces made from it, which stay
// locatable after xrDestroyAction (specification, xrDestroyAction).
struct ActionData {
  std::uint64_t set = 0;  // the action set's handle
  std::string name, localized_name;
  XrActionType type = XR_ACTION_TYPE_BOOLEAN_INPUT;
  std::vector<XrPath> subaction_paths;
  // Components bound in the session's interaction profiles, per device (device_paths.h), set
  // when the action sets are attached.
  std::array<std::vector<std::string>, kDeviceCount> bound;
  struct State {
    bool active = false;
    bool boolean = false;
    float value = 0.0f;
    bool changed = false;
    XrTime last_change = 0;
  };
  std::array<State, kDeviceCount> state{};  // as of the last xrSyncActions
};

struct ActionSet {
  std::string name, localized_name;
  std::uint32_t priority = 0;
  std::vector<std::shared_ptr<ActionData>> actions;  // live actions, in creation order
  std::vector<std::uint64_t> attached_to;            // sessions
};

struct Action {
  std::shared_ptr<ActionData> data;
};

struct SuggestedBinding {
  std::shared_ptr<ActionData> action;
  std::string path;  // e.g. /user/hand/right/input/trigger/value
};

enum class SpaceKind { kReference, kAction };

struct Space {
  std::uint64_t session = 0;
  SpaceKind kind = SpaceKind::kReference;
  XrReferenceSpaceType reference = XR_REFERENCE_SPACE_TYPE_STAGE;
  std::shared_ptr<ActionData> action;  // action spaces
  XrPath subaction_path = XR_NULL_PATH;
  RigidTransform pose_in_parent;  // poseInReferenceSpace / poseInActionSpace
};

struct Swapchain {
  std::uint64_t session = 0;
  XrSwapchainCreateInfo info{};
  std::vector<std::uint32_t> textures;  // GL texture names
  std::deque<std::uint32_t> acquired;   // image indices acquired, oldest first
  bool waited = false;                  // the oldest acquired image has been waited on
  std::uint32_t next_index = 0;
  std::optional<std::uint32_t> last_released;
};

enum class Graphics { kOpenGL, kHeadless };

struct Session {
  Graphics graphics = Graphics::kOpenGL;
  XrTime epoch_ns = 0;  // the session's clock origin (for the pose sources)
  // The state as the application has seen it through xrPollEvent, and as the runtime has
  // queued it (the latest state change event). Transitions the application drives check the
  // first; focus and visibility, which the runtime owns, the second.
  XrSessionState seen_state = XR_SESSION_STATE_UNKNOWN;
  XrSessionState queued_state = XR_SESSION_STATE_UNKNOWN;
  bool running = false;
  bool exit_requested = false;
  bool lost = false;
  bool focused = false;  // a frame was waited for once the session was focused
  XrViewConfigurationType view_configuration = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  // Frame loop: xrWaitFrame -> xrBeginFrame -> xrEndFrame.
  std::optional<FrameTiming> timing;
  int waits_not_begun = 0;   // xrWaitFrame calls not yet followed by xrBeginFrame
  bool frame_begun = false;  // xrBeginFrame called, xrEndFrame not yet
  XrTime last_predicted_ns = 0;
  std::int64_t frames_submitted = 0;  // xrEndFrame calls (xrWaitFrame / xrSyncActions headless)
  std::int64_t syncs = 0, waits = 0;
  // Input.
  std::vector<std::uint64_t> attached_sets;  // action set handles
  std::string profile;                       // the interaction profile chosen for the hands
  bool trackers_bound = false;               // the tracker profile's bindings are in use
  std::unique_ptr<PoseSource> poses;
  std::optional<RigidTransform> local_in_stage;  // LOCAL's origin, fixed at the first sample
  // The OpenGL binding's context, made current around the runtime's own GL calls.
  void* x_display = nullptr;
  std::uint64_t glx_drawable = 0;
  void* glx_context = nullptr;
};

// An XR_EXT_hand_tracking hand tracker.
struct HandTracker {
  std::uint64_t session = 0;
  int hand = 0;  // tracking::kLeft or kRight
};

struct Instance {
  std::string application_name;
  bool opengl = false, headless = false, depth_layers = false, patient = false;  // extensions
  bool trackers = false, hand_tracking = false;
  bool graphics_requirements_queried = false;
  PathTable paths;
  std::deque<XrEventDataBuffer> events;
  std::map<std::string, std::vector<SuggestedBinding>> suggested;  // by profile path
  bool any_attached = false;
  Settings settings;
  std::unique_ptr<PoseSource> spare_poses;  // made with the instance, for its first session
  // The connected trackers' paths (XR_HTCX_vive_tracker_interaction), in role order; their
  // connection events point here, so the array lives as long as the instance.
  std::array<XrViveTrackerPathsHTCX, tracking::kTrackerRoleCount> tracker_paths{};
  std::uint32_t connected_trackers = 0;
};

struct Runtime {
  std::mutex mutex;
  std::condition_variable frame_begun;  // xrWaitFrame waits on it for an earlier frame
  std::optional<std::uint64_t> instance_handle;
  std::unique_ptr<Instance> instance;
  HandleTable<Session> sessions;
  HandleTable<Space> spaces;
  HandleTable<Swapchain> swapchains;
  HandleTable<ActionSet> action_sets;
  HandleTable<Action> actions;
  HandleTable<HandTracker> hand_trackers;
  std::unique_ptr<ImageDump> dump;          // the PNG writer thread, when dumping
  std::unique_ptr<HapticsLog> haptics_log;  // when logging
};

Runtime& runtime();
std::uint64_t next_handle();

template <typename Object>
std::uint64_t HandleTable<Object>::insert(std::unique_ptr<Object> object) {
  const std::uint64_t handle = next_handle();
  objects_.emplace(handle, std::move(object));
  return handle;
}

template <typename Handle>
std::uint64_t raw(Handle handle) {
  return reinterpret_cast<std::uint64_t>(handle);
}
template <typename Handle>
Handle as_handle(std::uint64_t value) {
  return reinterpret_cast<Handle>(value);
}

// The instance of `handle`, or nullptr when it is not the live one.
Instance* find_instance(XrInstance handle);

// Queues a session state change (and the runtime's view of the state).
void queue_session_state(std::uint64_t session_handle, Session& session, XrSessionState state);
// Queues any event.
void queue_event(const XrEventDataBuffer& event);

// Destroys a session and everything it owns (spaces, swapchains with their textures).
void destroy_session_objects(std::uint64_t session_handle);

inline RigidTransform compose(const RigidTransform& a, const RigidTransform& b) {
  return RigidTransform{a.rotation * b.rotation, a.apply(b.translation_m)};
}
inline RigidTransform inverse(const RigidTransform& t) {
  const glm::quat r = glm::conjugate(t.rotation);
  return RigidTransform{r, -(r * t.translation_m)};
}

XrPosef to_xr(const RigidTransform& transform);
RigidTransform from_xr(const XrPosef& pose);
// A pose whose orientation is a unit quaternion (within 1 %) and every value finite.
bool is_valid_pose(const XrPosef& pose);

}  // namespace egoreach::simxr
