#include "questionnaires/questionnaires_page.h"

#include <QLabel>
#include <QVBoxLayout>

namespace egoreach::ui {

QuestionnairesPage::QuestionnairesPage(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* label = new QLabel(
      tr("Questionnaires, clinical scales and the PDF report are not part of this version. "
         "Answers recorded with egoreach-cli are kept and will appear here."));
  label->setWordWrap(true);
  label->setAlignment(Qt::AlignCenter);
  layout->addWidget(label);
}

}  // namespace egoreach::ui
