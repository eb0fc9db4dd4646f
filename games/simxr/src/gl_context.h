#pragma once
// The application's OpenGL context, which XR_KHR_opengl_enable's Xlib binding names: the
// runtime creates, deletes and reads its swapchain textures in it, on the calling thread,
// where the application keeps it current (as hello_xr and egoreach-play do). The runtime
// never makes a context current itself: doing so while the application uses it on another
// thread would be an X error.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <openxr/openxr.h>

namespace egoreach::simxr {

struct Session;
struct Swapchain;

// True when the session's context is current on this thread.
bool session_context_current(const Session& session);

// The colour and depth formats the runtime can make (GL internal formats), by their GL
// names ("GL_SRGB8_ALPHA8"). The default list, in the runtime's preference, has no sRGB
// format (hello_xr accepts none); EGOREACH_SIMXR_SWAPCHAIN_FORMATS lists any of them.
std::vector<std::int64_t> default_swapchain_formats();
std::optional<std::int64_t> swapchain_format_named(std::string_view name);
std::string swapchain_format_names();  // every name, comma-separated
bool is_depth_format(std::int64_t format);

// Creates the swapchain's textures in the current context (every level of every image, the
// array layers in a GL_TEXTURE_2D_ARRAY when arraySize > 1). Errors say why.
bool create_textures(Swapchain& swapchain, std::uint32_t image_count, std::string& why);
// Deletes them when the session's context is current (otherwise they go with the context).
void delete_textures(const Session& session, Swapchain& swapchain);

// The rectangle of one image (layer) as RGBA8, rows top to bottom (GL's are bottom to top),
// read in the current context; the application's GL state (bindings, pack state) is kept.
std::vector<std::uint8_t> read_image_rgba8(const Swapchain& swapchain, std::uint32_t image,
                                           std::uint32_t layer, const XrRect2Di& rect);

}  // namespace egoreach::simxr
