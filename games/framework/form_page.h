#pragma once
// A page of a form the patient answers on a panel (framework/questionnaire_form.h), as data
// the scene carries, and what the patient did on it this frame.

#include <string>
#include <vector>

namespace egoreach::games {

// One page of a form as the panel shows it: the progress as its title, the item's text,
// the anchors (one line each), the scale's points then the confirm button, left to right.
struct FormPage {
  std::string title;
  std::string text;
  std::vector<std::string> notes;
  std::vector<std::string> buttons;
  int selected = -1;  // the point chosen and not yet confirmed; -1 for none
  int serial = 0;     // changes with each new item (not with a change of the chosen point)

  bool operator==(const FormPage&) const = default;
};

// What the patient did this frame: pressed a button of the page (a point or confirm), or
// moved the chosen point left or right (a keyboard, a thumbstick).
struct FormAction {
  enum class Kind { kPress, kMove };
  Kind kind = Kind::kPress;
  int value = 0;  // the button pressed, or the move (-1 left, +1 right)
};

}  // namespace egoreach::games
