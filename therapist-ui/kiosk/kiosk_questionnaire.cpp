#include "kiosk/kiosk_questionnaire.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QStackedWidget>
#include <QVBoxLayout>

#include "common/display_text.h"
#include "common/labels.h"
#include "questionnaires/item_input.h"

namespace egoreach::ui {

namespace {

constexpr double kLargeType = 1.6;

QLabel* large_label(const QString& text) {
  QLabel* label = page_title(kLargeType);
  label->setText(text);
  label->setWordWrap(true);
  label->setAlignment(Qt::AlignCenter);
  return label;
}

}  // namespace

KioskQuestionnaire::KioskQuestionnaire(const instruments::Instrument& instrument,
                                       const QString& language, QWidget* parent)
    : QWidget(parent), instrument_(instrument) {
  const std::string lang = language.toStdString();
  auto* layout = new QVBoxLayout(this);
  auto* title = large_label(qs(instrument_.text(lang, "title")));
  layout->addWidget(title);
  counter_ = new QLabel;
  counter_->setAlignment(Qt::AlignCenter);
  layout->addWidget(counter_);
  screens_ = new QStackedWidget;
  layout->addWidget(screens_, 1);
  for (const instruments::Item& item : instrument_.items) {
    auto* screen = new QWidget;
    auto* column = new QVBoxLayout(screen);
    const QString text = qs(instrument_.text(lang, item.id));
    column->addStretch();
    column->addWidget(large_label(text));
    auto* input = new ItemInput(instrument_, item, language, text);
    input->set_text_scale(kLargeType * 0.8);
    column->addWidget(input, 0, Qt::AlignHCenter);
    column->addStretch();
    screens_->addWidget(screen);
    inputs_.push_back(input);
  }
  auto* end = new QWidget;
  auto* end_column = new QVBoxLayout(end);
  end_column->addStretch();
  end_column->addWidget(large_label(tr("Thank you! Send your answers?")));
  end_column->addWidget(new QLabel(tr("You can go back to change an answer.")), 0,
                        Qt::AlignHCenter);
  end_column->addStretch();
  screens_->addWidget(end);
  problem_ = error_label();
  problem_->setAlignment(Qt::AlignCenter);
  layout->addWidget(problem_);
  auto* buttons = new QHBoxLayout;
  back_ = new QPushButton(tr("Back"));
  next_ = new QPushButton(tr("Next"));
  confirm_ = new QPushButton(tr("Send my answers"));
  back_->setObjectName(QStringLiteral("questionnaire_back"));
  next_->setObjectName(QStringLiteral("questionnaire_next"));
  confirm_->setObjectName(QStringLiteral("questionnaire_confirm"));
  for (QPushButton* b : {back_, next_, confirm_}) {
    QFont f = b->font();
    f.setPointSizeF(f.pointSizeF() * kLargeType);
    b->setFont(f);
    b->setMinimumHeight(64);
    buttons->addWidget(b);
  }
  layout->addLayout(buttons);
  connect(back_, &QPushButton::clicked, this, [this] { back(); });
  connect(next_, &QPushButton::clicked, this, [this] { next(); });
  connect(confirm_, &QPushButton::clicked, this, [this] { confirm(); });
  show_screen(0);
}

int KioskQuestionnaire::screen() const {
  return screens_->currentIndex();
}

void KioskQuestionnaire::show_screen(int screen) {
  screens_->setCurrentIndex(screen);
  const int items = static_cast<int>(inputs_.size());
  const bool last = screen == items;
  counter_->setText(last ? QString() : tr("Question %1 of %2").arg(screen + 1).arg(items));
  back_->setEnabled(screen > 0);
  next_->setVisible(!last);
  confirm_->setVisible(last);
  problem_->clear();
  if (!last)
    inputs_[static_cast<std::size_t>(screen)]->first_control()->setFocus();
  else
    confirm_->setFocus();
}

bool KioskQuestionnaire::next() {
  const int s = screen();
  if (s >= static_cast<int>(inputs_.size()))
    return false;
  if (!inputs_[static_cast<std::size_t>(s)]->value()) {
    problem_->setText(tr("Please choose an answer."));
    return false;
  }
  show_screen(s + 1);
  return true;
}

void KioskQuestionnaire::back() {
  if (screen() > 0)
    show_screen(screen() - 1);
}

instruments::Answers KioskQuestionnaire::answers() const {
  instruments::Answers out;
  for (const ItemInput* i : inputs_) {
    if (const std::optional<int> v = i->value())
      out[i->item().id] = *v;
  }
  return out;
}

bool KioskQuestionnaire::confirm() {
  if (screen() != static_cast<int>(inputs_.size()))
    return false;
  // Every screen was passed with an answer; the data layer checks them again.
  auto scored = instruments::score_answers(instrument_, answers());
  if (!scored) {
    problem_->setText(qs(scored.error()));
    return false;
  }
  emit confirmed(answers());
  return true;
}

void KioskQuestionnaire::show_problem(const QString& text) {
  problem_->setText(text);
}

QString KioskQuestionnaire::problem_text() const {
  return problem_->text();
}

}  // namespace egoreach::ui
