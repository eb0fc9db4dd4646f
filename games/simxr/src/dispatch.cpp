// xrGetInstanceProcAddr: the runtime's functions by name. With XR_NULL_HANDLE only the three
// global functions; an extension's functions only when the instance enabled it.

#include <cstring>

#include "api.h"
#include "entry_points.h"
#include "runtime.h"

namespace egoreach::simxr::api {
namespace {

struct Entry {
  const char* name;
  PFN_xrVoidFunction function;
};

#define SIMXR_ENTRY(name) Entry{#name, reinterpret_cast<PFN_xrVoidFunction>(&name)},
const Entry kGlobal[] = {SIMXR_GLOBAL_FUNCTIONS(SIMXR_ENTRY)};
const Entry kCore[] = {SIMXR_CORE_FUNCTIONS(SIMXR_ENTRY)};
const Entry kOpenGL[] = {SIMXR_OPENGL_FUNCTIONS(SIMXR_ENTRY)};
const Entry kPatient[] = {SIMXR_PATIENT_FUNCTIONS(SIMXR_ENTRY)};
const Entry kTrackers[] = {SIMXR_TRACKER_FUNCTIONS(SIMXR_ENTRY)};
const Entry kHandTracking[] = {SIMXR_HAND_TRACKING_FUNCTIONS(SIMXR_ENTRY)};
#undef SIMXR_ENTRY

template <std::size_t N>
PFN_xrVoidFunction find(const Entry (&table)[N], const char* name) {
  for (const Entry& entry : table)
    if (std::strcmp(entry.name, name) == 0)
      return entry.function;
  return nullptr;
}

}  // namespace

XrResult xrGetInstanceProcAddr(XrInstance instance, const char* name,
                               PFN_xrVoidFunction* function) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    if (name == nullptr || function == nullptr)
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "null name or function pointer");
    *function = nullptr;
    std::lock_guard lock(runtime().mutex);
    if (PFN_xrVoidFunction global = find(kGlobal, name)) {
      *function = global;
      return XR_SUCCESS;
    }
    if (instance == XR_NULL_HANDLE)
      return fail(XR_ERROR_HANDLE_INVALID, where,
                  std::string(name) + " needs an instance (XR_NULL_HANDLE given)");
    const Instance* live = find_instance(instance);
    if (live == nullptr)
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown instance");
    PFN_xrVoidFunction found = find(kCore, name);
    if (found == nullptr && live->opengl)
      found = find(kOpenGL, name);
    if (found == nullptr && live->patient)
      found = find(kPatient, name);
    if (found == nullptr && live->trackers)
      found = find(kTrackers, name);
    if (found == nullptr && live->hand_tracking)
      found = find(kHandTracking, name);
    if (found == nullptr)
      return XR_ERROR_FUNCTION_UNSUPPORTED;  // normal: an application probes for functions
    *function = found;
    return XR_SUCCESS;
  });
}

}  // namespace egoreach::simxr::api
