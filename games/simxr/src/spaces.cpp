#include "spaces.h"

#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "api.h"
#include "entry_points.h"
#include "session.h"
#include "system.h"

namespace egoreach::simxr {
namespace {

std::optional<RigidTransform> to_transform(const tracking::DevicePose& pose) {
  if (!pose.valid)
    return std::nullopt;
  return RigidTransform{pose.orientation, pose.position_m};
}

bool is_reference_space_type(XrReferenceSpaceType type) {
  return type == XR_REFERENCE_SPACE_TYPE_VIEW || type == XR_REFERENCE_SPACE_TYPE_LOCAL ||
         type == XR_REFERENCE_SPACE_TYPE_STAGE;
}

// The sizes of the stage: a 3 m x 3 m treatment room.
constexpr float kStageHalfExtentM = 1.5f;

}  // namespace

RigidTransform local_space_origin(const DeviceSample& start) {
  const tracking::DevicePose& head = start.devices.head;
  glm::vec3 forward = head.orientation * glm::vec3(0.0f, 0.0f, -1.0f);
  forward.y = 0.0f;
  float yaw = 0.0f;
  if (glm::length(forward) > 1e-4f)
    yaw = std::atan2(-forward.x, -forward.z);  // the rotation about Y taking -Z to forward
  return RigidTransform{glm::angleAxis(yaw, glm::vec3(0.0f, 1.0f, 0.0f)), head.position_m};
}

const DeviceSample& sample_devices(Session& session, XrTime time) {
  return session.poses->sample(session_seconds(session, time));
}

std::optional<RigidTransform> device_pose(const DeviceSample& sample, int device,
                                          const std::string& component) {
  if (is_tracker_device(device))
    return component == "/input/grip/pose"
               ? to_transform(sample.devices.tracker(tracker_role(device)))
               : std::nullopt;
  if (component == "/input/grip/pose")
    return to_transform(sample.devices.grip[static_cast<std::size_t>(device)]);
  if (component == "/input/aim/pose")
    return to_transform(sample.devices.aim[static_cast<std::size_t>(device)]);
  return std::nullopt;
}

std::optional<RigidTransform> locate_in_stage(Session& session, const Space& space, XrTime time) {
  if (space.kind == SpaceKind::kReference) {
    switch (space.reference) {
      case XR_REFERENCE_SPACE_TYPE_STAGE:
        return space.pose_in_parent;
      case XR_REFERENCE_SPACE_TYPE_LOCAL:
        return compose(*session.local_in_stage, space.pose_in_parent);
      default: {
        const auto head = to_transform(sample_devices(session, time).devices.head);
        if (!head)
          return std::nullopt;
        return compose(*head, space.pose_in_parent);
      }
    }
  }
  // An action space: located while its action is active (bound, focused), from the device
  // its subaction path names, or the first bound device.
  if (session.queued_state != XR_SESSION_STATE_FOCUSED || space.action == nullptr)
    return std::nullopt;
  const Instance& instance = *runtime().instance;
  const int wanted =
      space.subaction_path == XR_NULL_PATH ? -1 : device_index(instance, space.subaction_path);
  for (int device = 0; device < kDeviceCount; ++device) {
    if (wanted >= 0 && device != wanted)
      continue;
    const auto& bound = space.action->bound[static_cast<std::size_t>(device)];
    if (bound.empty())
      continue;
    const auto pose = device_pose(sample_devices(session, time), device, bound.front());
    if (!pose)
      return std::nullopt;
    return compose(*pose, space.pose_in_parent);
  }
  return std::nullopt;
}

namespace api {
namespace {

XrResult find_space(const char* function, XrSpace handle, Space** space) {
  *space = runtime().spaces.find(raw(handle));
  return *space == nullptr ? fail(XR_ERROR_HANDLE_INVALID, function, "unknown space") : XR_SUCCESS;
}

}  // namespace

XrResult xrEnumerateReferenceSpaces(XrSession session, uint32_t capacity, uint32_t* count,
                                    XrReferenceSpaceType* spaces) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    constexpr XrReferenceSpaceType kTypes[] = {
        XR_REFERENCE_SPACE_TYPE_VIEW, XR_REFERENCE_SPACE_TYPE_LOCAL, XR_REFERENCE_SPACE_TYPE_STAGE};
    return two_call(where, capacity, count, spaces, 3,
                    [&](XrReferenceSpaceType& type, std::uint32_t i) {
                      type = kTypes[i];
                      return true;
                    });
  });
}

XrResult xrCreateReferenceSpace(XrSession session, const XrReferenceSpaceCreateInfo* info,
                                XrSpace* space) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if (!has_type(info, XR_TYPE_REFERENCE_SPACE_CREATE_INFO) || space == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrReferenceSpaceCreateInfo");
    if (!is_reference_space_type(info->referenceSpaceType)) {
      const bool known = info->referenceSpaceType == XR_REFERENCE_SPACE_TYPE_UNBOUNDED_MSFT ||
                         info->referenceSpaceType == XR_REFERENCE_SPACE_TYPE_COMBINED_EYE_VARJO;
      return fail(known ? XR_ERROR_REFERENCE_SPACE_UNSUPPORTED : XR_ERROR_VALIDATION_FAILURE, where,
                  "reference space type " + std::to_string(info->referenceSpaceType));
    }
    if (!is_valid_pose(info->poseInReferenceSpace))
      return fail(XR_ERROR_POSE_INVALID, where, "poseInReferenceSpace is not a valid pose");
    auto created = std::make_unique<Space>();
    created->session = raw(session);
    created->kind = SpaceKind::kReference;
    created->reference = info->referenceSpaceType;
    created->pose_in_parent = from_xr(info->poseInReferenceSpace);
    *space = as_handle<XrSpace>(runtime().spaces.insert(std::move(created)));
    return XR_SUCCESS;
  });
}

XrResult xrGetReferenceSpaceBoundsRect(XrSession session, XrReferenceSpaceType type,
                                       XrExtent2Df* bounds) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if (bounds == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "null bounds");
    if (!is_reference_space_type(type))
      return fail(XR_ERROR_REFERENCE_SPACE_UNSUPPORTED, where, "unsupported space type");
    if (type != XR_REFERENCE_SPACE_TYPE_STAGE) {
      *bounds = XrExtent2Df{0.0f, 0.0f};
      return XR_SPACE_BOUNDS_UNAVAILABLE;
    }
    *bounds = XrExtent2Df{2.0f * kStageHalfExtentM, 2.0f * kStageHalfExtentM};
    return XR_SUCCESS;
  });
}

XrResult xrCreateActionSpace(XrSession session, const XrActionSpaceCreateInfo* info,
                             XrSpace* space) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Runtime& rt = runtime();
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if (!has_type(info, XR_TYPE_ACTION_SPACE_CREATE_INFO) || space == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrActionSpaceCreateInfo");
    const Action* action = rt.actions.find(raw(info->action));
    if (action == nullptr)
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown action");
    if (action->data->type != XR_ACTION_TYPE_POSE_INPUT)
      return fail(XR_ERROR_ACTION_TYPE_MISMATCH, where, "not a pose action");
    if (info->subactionPath != XR_NULL_PATH) {
      if (rt.instance->paths.find(info->subactionPath) == nullptr)
        return fail(XR_ERROR_PATH_INVALID, where, "unknown subaction path");
      const auto& paths = action->data->subaction_paths;
      if (std::find(paths.begin(), paths.end(), info->subactionPath) == paths.end())
        return fail(XR_ERROR_PATH_UNSUPPORTED, where,
                    "the subaction path is not one of the action's");
    }
    if (!is_valid_pose(info->poseInActionSpace))
      return fail(XR_ERROR_POSE_INVALID, where, "poseInActionSpace is not a valid pose");
    auto created = std::make_unique<Space>();
    created->session = raw(session);
    created->kind = SpaceKind::kAction;
    created->action = action->data;
    created->subaction_path = info->subactionPath;
    created->pose_in_parent = from_xr(info->poseInActionSpace);
    *space = as_handle<XrSpace>(rt.spaces.insert(std::move(created)));
    return XR_SUCCESS;
  });
}

XrResult xrDestroySpace(XrSpace space) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Space* found = nullptr;
    if (const XrResult r = find_space(where, space, &found); XR_FAILED(r))
      return r;
    runtime().spaces.erase(raw(space));
    return XR_SUCCESS;
  });
}

XrResult xrLocateSpace(XrSpace space, XrSpace base, XrTime time, XrSpaceLocation* location) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Space *a = nullptr, *b = nullptr;
    if (const XrResult r = find_space(where, space, &a); XR_FAILED(r))
      return r;
    if (const XrResult r = find_space(where, base, &b); XR_FAILED(r))
      return r;
    if (a->session != b->session)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "spaces of two sessions");
    Session* s = nullptr;
    if (const XrResult r = find_session(where, as_handle<XrSession>(a->session), &s); XR_FAILED(r))
      return r;
    if (!has_type(location, XR_TYPE_SPACE_LOCATION))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrSpaceLocation");
    if (time <= 0)
      return fail(XR_ERROR_TIME_INVALID, where, "time " + std::to_string(time));
    for (auto* chained = static_cast<XrBaseOutStructure*>(location->next); chained != nullptr;
         chained = chained->next)
      if (chained->type == XR_TYPE_SPACE_VELOCITY)  // the simulated devices report none
        reinterpret_cast<XrSpaceVelocity*>(chained)->velocityFlags = 0;
    const auto in_stage = locate_in_stage(*s, *a, time);
    const auto base_in_stage = locate_in_stage(*s, *b, time);
    if (!in_stage || !base_in_stage) {
      location->locationFlags = 0;
      location->pose = XrPosef{{0.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 0.0f}};
      return XR_SUCCESS;
    }
    location->pose = to_xr(compose(inverse(*base_in_stage), *in_stage));
    location->locationFlags =
        XR_SPACE_LOCATION_ORIENTATION_VALID_BIT | XR_SPACE_LOCATION_POSITION_VALID_BIT |
        XR_SPACE_LOCATION_ORIENTATION_TRACKED_BIT | XR_SPACE_LOCATION_POSITION_TRACKED_BIT;
    return XR_SUCCESS;
  });
}

XrResult xrLocateViews(XrSession session, const XrViewLocateInfo* info, XrViewState* state,
                       uint32_t capacity, uint32_t* count, XrView* views) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if (!has_type(info, XR_TYPE_VIEW_LOCATE_INFO) || !has_type(state, XR_TYPE_VIEW_STATE))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrViewLocateInfo / XrViewState");
    if (!is_known_view_configuration(info->viewConfigurationType))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "unknown view configuration type");
    if (!is_supported_view_configuration(info->viewConfigurationType))
      return fail(XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED, where,
                  "only XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO");
    if (info->displayTime <= 0)
      return fail(XR_ERROR_TIME_INVALID, where, "displayTime " + std::to_string(info->displayTime));
    Space* base = nullptr;
    if (const XrResult r = find_space(where, info->space, &base); XR_FAILED(r))
      return r;
    if (base->session != raw(session))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "a space of another session");
    const auto head = to_transform(sample_devices(*s, info->displayTime).devices.head);
    const auto base_in_stage = locate_in_stage(*s, *base, info->displayTime);
    const bool located = head.has_value() && base_in_stage.has_value();
    state->viewStateFlags =
        located ? XR_VIEW_STATE_ORIENTATION_VALID_BIT | XR_VIEW_STATE_POSITION_VALID_BIT |
                      XR_VIEW_STATE_ORIENTATION_TRACKED_BIT | XR_VIEW_STATE_POSITION_TRACKED_BIT
                : 0;
    return two_call(where, capacity, count, views, 2, [&](XrView& view, std::uint32_t i) {
      if (view.type != XR_TYPE_VIEW)
        return false;
      view.fov = eye_fov(static_cast<int>(i));
      view.pose = XrPosef{{0.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 0.0f}};
      if (located) {
        const float side = i == 0 ? -0.5f : 0.5f;
        const RigidTransform eye{head->rotation,
                                 head->apply(glm::vec3(side * kEyeSeparationM, 0.0f, 0.0f))};
        view.pose = to_xr(compose(inverse(*base_in_stage), eye));
      }
      return true;
    });
  });
}

}  // namespace api
}  // namespace egoreach::simxr
