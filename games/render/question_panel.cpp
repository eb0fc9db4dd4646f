#include "render/question_panel.h"

#include <cassert>

namespace egoreach::render {

void QuestionPanel::follow(const games::Scene& scene, glm::vec3 eye_world_m,
                           glm::vec3 view_direction_world) {
  if (scene.form) {
    if (form_ && *form_ == *scene.form)
      return;
    question_.clear();
    const bool placed = panel_ && form_;
    const PanelPlacement placement =
        placed ? panel_->placement() : place_panel_before(eye_world_m, view_direction_world);
    if (!form_ || form_->serial != scene.form->serial)
      ++serial_;
    form_ = scene.form;
    panel_.emplace(
        PanelContent{form_->title, form_->text, form_->notes, form_->buttons, form_->selected},
        placement);
    return;
  }
  form_.reset();
  if (scene.question.empty()) {
    panel_.reset();
    question_.clear();
    return;
  }
  if (panel_ && scene.question == question_)
    return;
  question_ = scene.question;
  panel_.emplace(PanelContent{"Question", question_, {}, {"Yes", "No"}, -1},
                 place_panel_before(eye_world_m, view_direction_world));
  ++serial_;
}

QuestionPanel::Pointing QuestionPanel::point(glm::vec3 origin_world_m,
                                             glm::vec3 direction_world) const {
  Pointing p;
  p.ray.origin_world_m = origin_world_m;
  p.ray.direction_world = direction_world;
  p.ray.length_m = kPointerReachM;
  if (!panel_)
    return p;
  if (const auto hit = panel_->hit(origin_world_m, direction_world)) {
    p.button = hit->button;
    p.ray.length_m = hit->distance_m;
    p.ray.on_target = hit->button >= 0;
  }
  return p;
}

glm::vec3 QuestionPanel::button_centre_world_m(int button) const {
  assert(panel_ && button >= 0 && button < static_cast<int>(panel_->buttons().size()));
  const PanelRect& r = panel_->buttons()[static_cast<std::size_t>(button)];
  return panel_->to_world(0.5f * (r.min_local_m + r.max_local_m));
}

}  // namespace egoreach::render
