#include "desktop/desktop_answers.h"

namespace egoreach::desktop {

render::QuestionPanel::Pointing cursor_pointing(const DesktopWindow& window,
                                                const render::QuestionPanel& panel) {
  if (!window.camera() || !window.cursor_pixel())
    return {};
  const render::Ray ray =
      render::ray_through_pixel(*window.camera(), window.viewport(), *window.cursor_pixel());
  return panel.point(ray.origin_world_m, ray.direction_world);
}

std::optional<calibration::Answer> desktop_answer(const DesktopInput& input,
                                                  const DesktopWindow& window,
                                                  const render::QuestionPanel& panel) {
  if (panel.panel() == nullptr)
    return std::nullopt;
  if (input.key_answer)
    return input.key_answer;
  if (input.clicked) {
    const int button = cursor_pointing(window, panel).button;
    if (button >= 0)
      return render::QuestionPanel::answer_of(button);
  }
  return std::nullopt;
}

}  // namespace egoreach::desktop
