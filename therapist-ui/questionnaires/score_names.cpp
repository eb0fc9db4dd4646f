#include "questionnaires/score_names.h"

#include <QCoreApplication>

#include "common/display_text.h"

namespace egoreach::ui {

QString score_name(const std::string& id) {
  static const std::pair<const char*, const char*> names[] = {
      {"total", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "Total")},
      {"ownership", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "Ownership")},
      {"agency", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "Agency")},
      {"change", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "Change")},
      {"appearance", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "Appearance")},
      {"response", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "Response")},
      {"multi_sensory", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "Multi-sensory")},
      {"embodiment", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "Embodiment")},
      {"interest_enjoyment", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "Interest/enjoyment")},
      {"perceived_competence",
       QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "Perceived competence")},
      {"effort_importance", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "Effort/importance")},
      {"pressure_tension", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "Pressure/tension")},
      {"a_shoulder_elbow_forearm",
       QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "A. Shoulder, elbow, forearm")},
      {"b_wrist", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "B. Wrist")},
      {"c_hand", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "C. Hand")},
      {"d_coordination_speed",
       QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "D. Coordination, speed")},
      {"grasp", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "Grasp")},
      {"grip", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "Grip")},
      {"pinch", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "Pinch")},
      {"gross_movement", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "Gross movement")},
      {"left", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "Left hand")},
      {"right", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "Right hand")},
      {"detected", QT_TRANSLATE_NOOP("egoreach::ui::ScoreNames", "Detected")},
  };
  for (const auto& [key, name] : names) {
    if (id == key)
      return QCoreApplication::translate("egoreach::ui::ScoreNames", name);
  }
  return qs(id);
}

}  // namespace egoreach::ui
