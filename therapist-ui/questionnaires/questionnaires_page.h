#pragma once
// The place of questionnaires, clinical scales and the progress report: the page and its
// menu entry exist so that those screens slot in without moving the others.

#include <QWidget>

namespace egoreach::ui {

class QuestionnairesPage : public QWidget {
  Q_OBJECT

 public:
  explicit QuestionnairesPage(QWidget* parent = nullptr);
};

}  // namespace egoreach::ui
