#include "common/labels.h"

namespace egoreach::ui {

QLabel* page_title(double scale) {
  auto* title = new QLabel;
  QFont font = title->font();
  font.setPointSizeF(font.pointSizeF() * scale);
  font.setBold(true);
  title->setFont(font);
  return title;
}

QLabel* error_label() {
  auto* label = new QLabel;
  label->setWordWrap(true);
  // Dark red reads on the light and the dark palette alike.
  label->setStyleSheet(QStringLiteral("color: #c62828;"));
  return label;
}

}  // namespace egoreach::ui
