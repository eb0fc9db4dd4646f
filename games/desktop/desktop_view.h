#pragma once
// Drawing a frame in the desktop window: the observer camera (observer_camera.h) for the
// window's shape, and the frame's list (already uploaded to the renderer) drawn from it into
// the window's own framebuffer (sRGB bytes), then shown. Shared by the desktop's own
// presenter and the headset's spectator.

#include "desktop/desktop_window.h"
#include "egoreach/core/task/thesis_targets.h"
#include "render/renderer.h"
#include "render/room.h"

namespace egoreach::desktop {

render::Camera window_camera(const DesktopWindow& window, const render::RoomLayout& room,
                             task::Handedness hand);

// Also keeps the camera in the window, for the cursor's ray.
void draw_in_window(DesktopWindow& window, render::Renderer& renderer,
                    const render::Camera& camera);

}  // namespace egoreach::desktop
