#pragma once
// The detection question as a panel the patient answers by pointing: when the scene asks a
// question, a panel with its text and Yes / No buttons opens before the patient's eyes (and
// stays put there, as panels in a headset should); pointing rays hover over its buttons; a
// select on a button answers; the panel closes once the scene no longer asks. The same for
// the headset (controllers' aim rays) and the desktop (the mouse's ray). A questionnaire's
// page (Scene::form) is shown on the same panel, which stays where it opened from one item
// to the next.
// Units: metres; frame: world.

#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "egoreach/core/calibration/answer.h"
#include "framework/scene.h"
#include "render/panel.h"
#include "render/scene_geometry.h"

namespace egoreach::render {

class QuestionPanel {
 public:
  static constexpr int kYesButton = 0;
  static constexpr int kNoButton = 1;
  static constexpr float kPointerReachM = 1.5f;  // a ray drawn this long when it hits nothing

  // Opens a panel for a new question or form (placed before the eye, place_panel_before),
  // keeps it while the scene asks it (a form's pages replace each other in place), closes
  // it when the scene stops asking.
  void follow(const games::Scene& scene, glm::vec3 eye_world_m, glm::vec3 view_direction_world);

  const Panel* panel() const { return panel_ ? &*panel_ : nullptr; }
  // Incremented each time a panel opens (a new question) or a form shows a new item.
  int serial() const { return serial_; }
  // The form page shown, when the panel shows one.
  const games::FormPage* form() const { return form_ ? &*form_ : nullptr; }

  // The button a ray (unit direction) points at, -1 for none, and the ray as drawn: to the
  // panel when it meets it, kPointerReachM long otherwise.
  struct Pointing {
    int button = -1;
    PointerRay ray;
  };
  Pointing point(glm::vec3 origin_world_m, glm::vec3 direction_world) const;

  static calibration::Answer answer_of(int button) {
    return button == kYesButton ? calibration::Answer::yes : calibration::Answer::no;
  }
  // A button's centre, world. Precondition: panel() and 0 <= button < its button count.
  glm::vec3 button_centre_world_m(int button) const;

 private:
  std::optional<Panel> panel_;
  std::string question_;
  std::optional<games::FormPage> form_;
  int serial_ = 0;
};

}  // namespace egoreach::render
