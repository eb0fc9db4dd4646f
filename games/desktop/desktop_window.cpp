#include "desktop/desktop_window.h"

#include <QCoreApplication>
#include <QGuiApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWheelEvent>

namespace egoreach::desktop {

Result<std::unique_ptr<DesktopWindow>> DesktopWindow::open(const std::string& title, int width,
                                                           int height) {
  if (QGuiApplication::instance() == nullptr)
    return make_error("desktop view: no application (QGuiApplication) was created");
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setSwapInterval(0);
  std::unique_ptr<DesktopWindow> w(new DesktopWindow());
  w->setSurfaceType(QSurface::OpenGLSurface);
  w->setFormat(format);
  w->setTitle(QString::fromStdString(title));
  w->resize(width, height);
  w->create();
  w->context_ = std::make_unique<QOpenGLContext>();
  w->context_->setFormat(format);
  if (!w->context_->create())
    return make_error("desktop view: the window system gives no OpenGL 3.3 core context");
  const QSurfaceFormat got = w->context_->format();
  if (got.majorVersion() * 10 + got.minorVersion() < 33) {
    return make_error("desktop view: OpenGL 3.3 or later is needed; the window system offers " +
                      std::to_string(got.majorVersion()) + "." +
                      std::to_string(got.minorVersion()));
  }
  w->teardown_surface_ = std::make_unique<QOffscreenSurface>();
  w->teardown_surface_->setFormat(got);
  w->teardown_surface_->create();
  w->show();
  QCoreApplication::processEvents();
  if (!w->make_current())
    return make_error("desktop view: the OpenGL context cannot be made current on the window");
  return w;
}

DesktopWindow::~DesktopWindow() {
  if (context_)
    context_->doneCurrent();
}

bool DesktopWindow::make_current() {
  if (!closed_ && context_->makeCurrent(this))
    return true;
  return context_->makeCurrent(teardown_surface_.get());
}

void DesktopWindow::swap() {
  context_->swapBuffers(this);
}

render::Viewport DesktopWindow::viewport() const {
  const qreal ratio = devicePixelRatio();
  return {0, 0, std::max(1, static_cast<int>(width() * ratio)),
          std::max(1, static_cast<int>(height() * ratio))};
}

void DesktopWindow::process_events() {
  QCoreApplication::processEvents();
}

DesktopInput DesktopWindow::take_input() {
  DesktopInput out = input_;
  input_.clicked = false;
  input_.wheel_steps = 0.0f;
  input_.key_answer.reset();
  input_.key_moves = 0;
  input_.key_confirm = false;
  return out;
}

glm::vec2 DesktopWindow::to_framebuffer(QPointF logical) const {
  const qreal ratio = devicePixelRatio();
  return {static_cast<float>(logical.x() * ratio),
          static_cast<float>((height() - logical.y()) * ratio)};
}

bool DesktopWindow::event(QEvent* event) {
  if (event->type() == QEvent::Close) {
    closed_ = true;
    if (hide_on_close_) {
      // The window system's window stays (unmapped): a headset session's context lives on it.
      event->ignore();
      hide();
      return true;
    }
  }
  return QWindow::event(event);
}

void DesktopWindow::mouseMoveEvent(QMouseEvent* event) {
  input_.cursor_pixel = to_framebuffer(event->position());
}

void DesktopWindow::mousePressEvent(QMouseEvent* event) {
  input_.cursor_pixel = to_framebuffer(event->position());
  if (event->button() == Qt::LeftButton)
    input_.clicked = true;
}

void DesktopWindow::wheelEvent(QWheelEvent* event) {
  input_.wheel_steps += static_cast<float>(event->angleDelta().y()) / 120.0f;
}

void DesktopWindow::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Y)
    input_.key_answer = calibration::Answer::yes;
  else if (event->key() == Qt::Key_N)
    input_.key_answer = calibration::Answer::no;
  else if (event->key() == Qt::Key_Right)
    ++input_.key_moves;
  else if (event->key() == Qt::Key_Left)
    --input_.key_moves;
  else if (event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter)
    input_.key_confirm = true;
}

}  // namespace egoreach::desktop
