#include "hand_tracking.h"

#include "api.h"
#include "entry_points.h"
#include "session.h"
#include "spaces.h"

namespace egoreach::simxr {

void fill_hand_tracking_properties(const Instance& instance, XrSystemProperties& properties) {
  if (!instance.hand_tracking)
    return;
  for (auto* chained = static_cast<XrBaseOutStructure*>(properties.next); chained != nullptr;
       chained = chained->next)
    if (chained->type == XR_TYPE_SYSTEM_HAND_TRACKING_PROPERTIES_EXT)
      reinterpret_cast<XrSystemHandTrackingPropertiesEXT*>(chained)->supportsHandTracking = XR_TRUE;
}

namespace api {
namespace {

XrResult find_hand_tracker(const char* function, XrHandTrackerEXT handle, HandTracker** tracker,
                           Session** session) {
  *tracker = runtime().hand_trackers.find(raw(handle));
  if (*tracker == nullptr)
    return fail(XR_ERROR_HANDLE_INVALID, function, "unknown hand tracker");
  return find_session(function, as_handle<XrSession>((*tracker)->session), session);
}

}  // namespace

XrResult xrCreateHandTrackerEXT(XrSession session, const XrHandTrackerCreateInfoEXT* info,
                                XrHandTrackerEXT* tracker) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if (!has_type(info, XR_TYPE_HAND_TRACKER_CREATE_INFO_EXT) || tracker == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrHandTrackerCreateInfoEXT");
    if (info->hand != XR_HAND_LEFT_EXT && info->hand != XR_HAND_RIGHT_EXT)
      return fail(XR_ERROR_VALIDATION_FAILURE, where,
                  "hand " + std::to_string(info->hand) + " is not an XrHandEXT");
    if (info->handJointSet != XR_HAND_JOINT_SET_DEFAULT_EXT)
      return fail(XR_ERROR_VALIDATION_FAILURE, where,
                  "handJointSet " + std::to_string(info->handJointSet) +
                      " is not XR_HAND_JOINT_SET_DEFAULT_EXT");
    auto created = std::make_unique<HandTracker>();
    created->session = raw(session);
    created->hand = info->hand == XR_HAND_LEFT_EXT ? tracking::kLeft : tracking::kRight;
    *tracker = as_handle<XrHandTrackerEXT>(runtime().hand_trackers.insert(std::move(created)));
    return XR_SUCCESS;
  });
}

XrResult xrDestroyHandTrackerEXT(XrHandTrackerEXT tracker) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    if (runtime().hand_trackers.find(raw(tracker)) == nullptr)
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown hand tracker");
    runtime().hand_trackers.erase(raw(tracker));
    return XR_SUCCESS;
  });
}

XrResult xrLocateHandJointsEXT(XrHandTrackerEXT tracker, const XrHandJointsLocateInfoEXT* info,
                               XrHandJointLocationsEXT* locations) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    HandTracker* found = nullptr;
    Session* s = nullptr;
    if (const XrResult r = find_hand_tracker(where, tracker, &found, &s); XR_FAILED(r))
      return r;
    if (!has_type(info, XR_TYPE_HAND_JOINTS_LOCATE_INFO_EXT) ||
        !has_type(locations, XR_TYPE_HAND_JOINT_LOCATIONS_EXT))
      return fail(XR_ERROR_VALIDATION_FAILURE, where,
                  "not an XrHandJointsLocateInfoEXT / XrHandJointLocationsEXT");
    const Space* base = runtime().spaces.find(raw(info->baseSpace));
    if (base == nullptr)
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown baseSpace");
    if (base->session != found->session)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "baseSpace is of another session");
    if (info->time <= 0)
      return fail(XR_ERROR_TIME_INVALID, where, "time " + std::to_string(info->time));
    if (locations->jointCount != XR_HAND_JOINT_COUNT_EXT || locations->jointLocations == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where,
                  "jointCount must be XR_HAND_JOINT_COUNT_EXT (26) with a jointLocations array");
    XrHandJointVelocitiesEXT* velocities = nullptr;
    for (auto* chained = static_cast<XrBaseOutStructure*>(locations->next); chained != nullptr;
         chained = chained->next)
      if (chained->type == XR_TYPE_HAND_JOINT_VELOCITIES_EXT)
        velocities = reinterpret_cast<XrHandJointVelocitiesEXT*>(chained);
    if (velocities != nullptr && (velocities->jointCount != XR_HAND_JOINT_COUNT_EXT ||
                                  velocities->jointVelocities == nullptr))
      return fail(XR_ERROR_VALIDATION_FAILURE, where,
                  "the chained XrHandJointVelocitiesEXT needs 26 jointVelocities");

    const tracking::HandJoints& hand =
        sample_devices(*s, info->time).devices.hands[static_cast<std::size_t>(found->hand)];
    const auto base_in_stage = locate_in_stage(*s, *base, info->time);
    const bool active =
        hand.valid && base_in_stage.has_value() && s->queued_state == XR_SESSION_STATE_FOCUSED;
    locations->isActive = active ? XR_TRUE : XR_FALSE;
    for (std::uint32_t j = 0; j < XR_HAND_JOINT_COUNT_EXT; ++j) {
      XrHandJointLocationEXT& out = locations->jointLocations[j];
      out.locationFlags = 0;
      out.pose = XrPosef{{0.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 0.0f}};
      out.radius = 0.0f;
      if (active) {
        const tracking::DevicePose& joint = hand.joints[j];
        out.pose = to_xr(
            compose(inverse(*base_in_stage), RigidTransform{joint.orientation, joint.position_m}));
        out.radius = hand.radii_m[j];
        out.locationFlags =
            XR_SPACE_LOCATION_ORIENTATION_VALID_BIT | XR_SPACE_LOCATION_POSITION_VALID_BIT |
            XR_SPACE_LOCATION_ORIENTATION_TRACKED_BIT | XR_SPACE_LOCATION_POSITION_TRACKED_BIT;
      }
      if (velocities != nullptr)
        velocities->jointVelocities[j].velocityFlags = 0;  // the simulated hands report none
    }
    return XR_SUCCESS;
  });
}

}  // namespace api
}  // namespace egoreach::simxr
