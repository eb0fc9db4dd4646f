#pragma once
// OpenXR results as messages a person can act on: the call, the result's name, and for the
// failures a therapist or technician meets (no runtime, no headset, a lost session) what
// to do about them.

#include <string>

#include <openxr/openxr.h>

#include "egoreach/core/result.h"

namespace egoreach::xr {

// "XR_ERROR_RUNTIME_UNAVAILABLE" (or the number when the name is unknown). `instance` may be
// XR_NULL_HANDLE (then the loader cannot name results of extensions).
std::string result_name(XrInstance instance, XrResult result);

// "<call>: <result name>", with advice for the results people meet.
Error xr_error(XrInstance instance, const char* call, XrResult result);

}  // namespace egoreach::xr
