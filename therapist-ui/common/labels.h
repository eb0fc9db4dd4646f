#pragma once
// The labels every screen uses: a page's title, and the line that says what went wrong
// (red, wrapping; named for accessibility by its own text).

#include <QLabel>

namespace egoreach::ui {

// Bold, `scale` times the default font size.
QLabel* page_title(double scale = 1.3);
QLabel* error_label();

}  // namespace egoreach::ui
