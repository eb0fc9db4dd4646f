#pragma once
// The desktop view's window: a Qt window with its own OpenGL 3.3 core context (swap interval
// 0: the session's clock paces the frames, not the monitor), drawn by the shared renderer.
// It collects what the person at the desktop does between two frames: where the cursor is,
// clicks, the mouse wheel, the Y / N keys for the detection question, and whether the window
// was closed. A QGuiApplication must exist; everything runs on its thread.
// Pixels: the framebuffer's (device pixels), (0, 0) at the lower left as in OpenGL.

#include <memory>
#include <optional>
#include <string>

#include <QWindow>

#include <glm/vec2.hpp>

#include "egoreach/core/calibration/answer.h"
#include "egoreach/core/result.h"
#include "render/camera.h"

class QOffscreenSurface;
class QOpenGLContext;

namespace egoreach::desktop {

struct DesktopInput {
  std::optional<glm::vec2> cursor_pixel;          // inside the window, framebuffer pixels
  bool clicked = false;                           // the left button went down
  float wheel_steps = 0.0f;                       // away from the viewer positive
  std::optional<calibration::Answer> key_answer;  // Y or N pressed
  int key_moves = 0;                              // Right arrow presses minus Left ones
  bool key_confirm = false;                       // Enter or Return pressed
};

class DesktopWindow final : public QWindow {
 public:
  // Opens the window (width x height logical pixels) with a current OpenGL context. Errors:
  // no display, no OpenGL 3.3 core context.
  static Result<std::unique_ptr<DesktopWindow>> open(const std::string& title, int width,
                                                     int height);
  ~DesktopWindow() override;

  QOpenGLContext& context() { return *context_; }
  // On the window; once it is closed, on an offscreen surface, so that the GL objects made in
  // the context can still be deleted.
  bool make_current();
  void swap();
  render::Viewport viewport() const;
  // Handles the window system's pending events (input, resizes, closing).
  void process_events();
  bool closed() const { return closed_; }
  // Closing only hides the window, which keeps its drawable (the spectator of a headset
  // session, whose OpenGL context is bound to it).
  void set_hide_on_close(bool hide) { hide_on_close_ = hide; }
  // What the person did since the last call; the cursor stays where it was last seen.
  DesktopInput take_input();
  const std::optional<glm::vec2>& cursor_pixel() const { return input_.cursor_pixel; }

  // The camera of the last frame drawn, for mapping the cursor into the room.
  void set_camera(const render::Camera& camera) { camera_ = camera; }
  const std::optional<render::Camera>& camera() const { return camera_; }

 protected:
  bool event(QEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  DesktopWindow() = default;
  glm::vec2 to_framebuffer(QPointF logical) const;

  std::unique_ptr<QOpenGLContext> context_;
  std::unique_ptr<QOffscreenSurface> teardown_surface_;
  DesktopInput input_;
  std::optional<render::Camera> camera_;
  bool closed_ = false;
  bool hide_on_close_ = false;
};

}  // namespace egoreach::desktop
