#pragma once
// Swapchains of real OpenGL textures, created in the application's context (XR_KHR_opengl_enable):
// three images (one for a static image), acquired in turn, waited on and released oldest
// first. The last released image is what xrEndFrame composes (and dumps).

#include "gl_context.h"
#include "runtime.h"

namespace egoreach::simxr {

inline constexpr std::uint32_t kSwapchainImageCount = 3;

}  // namespace egoreach::simxr
