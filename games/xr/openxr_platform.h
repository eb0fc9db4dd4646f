#pragma once
// OpenXR with its Xlib / GLX platform types, for the files that create the session and its
// swapchains. GL comes from libepoxy (before any other GL header). Xlib's macros that
// collide with C++ names (Status, Bool, None, ...) are undone after the include.
// Private to games/xr.

#include <epoxy/gl.h>
#include <epoxy/glx.h>

#define XR_USE_PLATFORM_XLIB
#define XR_USE_GRAPHICS_API_OPENGL
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

#undef Status
#undef Bool
#undef None
#undef Always
#undef Success
#undef True
#undef False
