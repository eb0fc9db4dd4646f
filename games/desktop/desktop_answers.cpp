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

std::optional<games::FormAction> desktop_form_action(const DesktopInput& input,
                                                     const DesktopWindow& window,
                                                     const render::QuestionPanel& panel) {
  const games::FormPage* page = panel.form();
  if (page == nullptr)
    return std::nullopt;
  if (input.clicked) {
    const int button = cursor_pointing(window, panel).button;
    if (button >= 0)
      return games::FormAction{games::FormAction::Kind::kPress, button};
  }
  if (input.key_confirm) {
    const int confirm = static_cast<int>(page->buttons.size()) - 1;
    return games::FormAction{games::FormAction::Kind::kPress, confirm};
  }
  if (input.key_moves != 0)
    return games::FormAction{games::FormAction::Kind::kMove, input.key_moves > 0 ? 1 : -1};
  return std::nullopt;
}

}  // namespace egoreach::desktop
