#pragma once
// The simulated system: one stereo head-mounted display with two tracked controllers, an
// opaque display, 63 mm between the eyes and a field of view of 100 x 100 degrees per eye
// (canted 10 degrees outwards, as headsets are).
// Units: radians, metres, pixels.

#include <openxr/openxr.h>

namespace egoreach::simxr {

inline constexpr XrSystemId kSystemId = 0x45474f;  // any non-null value
inline constexpr float kEyeSeparationM = 0.063f;

// The field of view of view 0 (left eye) or 1 (right eye).
XrFovf eye_fov(int view);
// A view configuration type the system has: primary stereo only.
inline bool is_supported_view_configuration(XrViewConfigurationType type) {
  return type == XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
}
// A value of the XrViewConfigurationType enumeration (a core or registered one).
bool is_known_view_configuration(XrViewConfigurationType type);

}  // namespace egoreach::simxr
