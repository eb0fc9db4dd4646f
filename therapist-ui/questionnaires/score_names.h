#pragma once
// The names of the built-in instruments' scores on screen (a definition names its scores
// by id only): "A. Shoulder, elbow, forearm" for Fugl-Meyer's a_shoulder_elbow_forearm.
// An id the dashboard does not know reads as itself.

#include <string>

#include <QString>

namespace egoreach::ui {

QString score_name(const std::string& score_id);

}  // namespace egoreach::ui
