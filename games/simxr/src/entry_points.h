#pragma once
// The OpenXR functions the runtime implements, declared with the exact types of openxr.h's
// PFN_ typedefs so that the dispatch table cannot point at a function of another signature.
// They live in egoreach::simxr::api; the library exports none of them (XR_NO_PROTOTYPES is
// defined for this target, so nothing here can call the loader's by mistake).

#include <type_traits>

#include <openxr/openxr.h>
// clang-format off
#include <GL/glx.h>
#include <openxr/openxr_platform.h>
// clang-format on
// Xlib's macro would hide egoreach::Status in the files that include this one.
#undef Status

#include "egoreach/simxr/simulated_patient_ext.h"

// Callable with XR_NULL_HANDLE as the instance (xrGetInstanceProcAddr's rule).
#define SIMXR_GLOBAL_FUNCTIONS(X)           \
  X(xrEnumerateApiLayerProperties)          \
  X(xrEnumerateInstanceExtensionProperties) \
  X(xrCreateInstance)

#define SIMXR_CORE_FUNCTIONS(X)          \
  X(xrGetInstanceProcAddr)               \
  X(xrDestroyInstance)                   \
  X(xrGetInstanceProperties)             \
  X(xrPollEvent)                         \
  X(xrResultToString)                    \
  X(xrStructureTypeToString)             \
  X(xrGetSystem)                         \
  X(xrGetSystemProperties)               \
  X(xrEnumerateEnvironmentBlendModes)    \
  X(xrCreateSession)                     \
  X(xrDestroySession)                    \
  X(xrEnumerateReferenceSpaces)          \
  X(xrCreateReferenceSpace)              \
  X(xrGetReferenceSpaceBoundsRect)       \
  X(xrCreateActionSpace)                 \
  X(xrLocateSpace)                       \
  X(xrDestroySpace)                      \
  X(xrEnumerateViewConfigurations)       \
  X(xrGetViewConfigurationProperties)    \
  X(xrEnumerateViewConfigurationViews)   \
  X(xrEnumerateSwapchainFormats)         \
  X(xrCreateSwapchain)                   \
  X(xrDestroySwapchain)                  \
  X(xrEnumerateSwapchainImages)          \
  X(xrAcquireSwapchainImage)             \
  X(xrWaitSwapchainImage)                \
  X(xrReleaseSwapchainImage)             \
  X(xrBeginSession)                      \
  X(xrEndSession)                        \
  X(xrRequestExitSession)                \
  X(xrWaitFrame)                         \
  X(xrBeginFrame)                        \
  X(xrEndFrame)                          \
  X(xrLocateViews)                       \
  X(xrStringToPath)                      \
  X(xrPathToString)                      \
  X(xrCreateActionSet)                   \
  X(xrDestroyActionSet)                  \
  X(xrCreateAction)                      \
  X(xrDestroyAction)                     \
  X(xrSuggestInteractionProfileBindings) \
  X(xrAttachSessionActionSets)           \
  X(xrGetCurrentInteractionProfile)      \
  X(xrGetActionStateBoolean)             \
  X(xrGetActionStateFloat)               \
  X(xrGetActionStateVector2f)            \
  X(xrGetActionStatePose)                \
  X(xrSyncActions)                       \
  X(xrEnumerateBoundSourcesForAction)    \
  X(xrGetInputSourceLocalizedName)       \
  X(xrApplyHapticFeedback)               \
  X(xrStopHapticFeedback)

#define SIMXR_OPENGL_FUNCTIONS(X) X(xrGetOpenGLGraphicsRequirementsKHR)

#define SIMXR_PATIENT_FUNCTIONS(X)      \
  X(xrSetSimulatedPatientSceneEGOREACH) \
  X(xrGetSimulatedPatientAnswerEGOREACH)

#define SIMXR_TRACKER_FUNCTIONS(X) X(xrEnumerateViveTrackerPathsHTCX)

#define SIMXR_HAND_TRACKING_FUNCTIONS(X) \
  X(xrCreateHandTrackerEXT)              \
  X(xrDestroyHandTrackerEXT)             \
  X(xrLocateHandJointsEXT)

namespace egoreach::simxr::api {

#define SIMXR_DECLARE(name) std::remove_pointer_t<PFN_##name> name;
SIMXR_GLOBAL_FUNCTIONS(SIMXR_DECLARE)
SIMXR_CORE_FUNCTIONS(SIMXR_DECLARE)
SIMXR_OPENGL_FUNCTIONS(SIMXR_DECLARE)
SIMXR_PATIENT_FUNCTIONS(SIMXR_DECLARE)
SIMXR_TRACKER_FUNCTIONS(SIMXR_DECLARE)
SIMXR_HAND_TRACKING_FUNCTIONS(SIMXR_DECLARE)
#undef SIMXR_DECLARE

}  // namespace egoreach::simxr::api
