#pragma once
// How the person at the desktop answers the detection question: the Y or N key, or a click
// on the panel's Yes or No (the ray from the view's camera through the cursor); a
// questionnaire's page with the Left and Right arrows and Enter, or a click on a point and
// on OK.

#include <optional>

#include "desktop/desktop_window.h"
#include "render/question_panel.h"

namespace egoreach::desktop {

// The answer given in this frame's input, if any. Empty while no panel is open.
std::optional<calibration::Answer> desktop_answer(const DesktopInput& input,
                                                  const DesktopWindow& window,
                                                  const render::QuestionPanel& panel);

// What this frame's input did on the questionnaire's page the panel shows, if anything
// (a click wins over keys; one arrow press moves one point). Empty without a page.
std::optional<games::FormAction> desktop_form_action(const DesktopInput& input,
                                                     const DesktopWindow& window,
                                                     const render::QuestionPanel& panel);

// The panel button under the cursor (-1 for none) and the ray through the cursor.
render::QuestionPanel::Pointing cursor_pointing(const DesktopWindow& window,
                                                const render::QuestionPanel& panel);

}  // namespace egoreach::desktop
