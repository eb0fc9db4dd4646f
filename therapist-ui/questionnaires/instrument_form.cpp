#include "questionnaires/instrument_form.h"

#include <algorithm>

#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLocale>
#include <QScrollArea>
#include <QVBoxLayout>

#include "common/display_text.h"
#include "common/labels.h"
#include "questionnaires/item_input.h"
#include "questionnaires/score_names.h"

namespace egoreach::ui {

namespace {

QString number_text(double value) {
  return QLocale().toString(value, 'g', 4);
}

}  // namespace

InstrumentForm::InstrumentForm(const instruments::Instrument& instrument, const QString& language,
                               QWidget* parent)
    : QWidget(parent), instrument_(instrument), ranges_(instruments::score_ranges(instrument)) {
  const std::string lang = language.toStdString();
  auto* layout = new QVBoxLayout(this);
  auto* title = page_title(1.15);
  title->setText(qs(instrument_.text(lang, "title")));
  title->setWordWrap(true);
  layout->addWidget(title);
  auto* wording = new QLabel(instrument_.official_wording
                                 ? tr("Official wording of the instrument.")
                                 : tr("Item texts in our own words, not the authors' wording."));
  wording->setWordWrap(true);
  layout->addWidget(wording);
  if (!instrument_.unconfirmed.empty()) {
    QString text = tr("Unconfirmed in the published sources, the scores depend on it:");
    for (const std::string& fact : instrument_.unconfirmed)
      text += QStringLiteral("\n• ") + qs(fact);
    auto* note = new QLabel(text);
    note->setObjectName(QStringLiteral("unconfirmed_note"));
    note->setWordWrap(true);
    note->setStyleSheet(QStringLiteral("color: #b26a00;"));  // the warning amber
    layout->addWidget(note);
  }

  auto* body = new QWidget;
  auto* form = new QFormLayout(body);
  form->setRowWrapPolicy(QFormLayout::WrapLongRows);
  for (const instruments::Item& item : instrument_.items) {
    const QString text = qs(instrument_.text(lang, item.id));
    auto* input = new ItemInput(instrument_, item, language, text);
    errors_.add_row(form, qs(item.id), text, input);
    inputs_.push_back(input);
    connect(input, &ItemInput::changed, this, [this] {
      update();
      emit changed();
    });
  }
  auto* scroll = new QScrollArea;
  scroll->setWidget(body);
  scroll->setWidgetResizable(true);
  scroll->setFocusPolicy(Qt::NoFocus);
  layout->addWidget(scroll, 1);

  if (!instrument_.scores.empty()) {
    auto* box = new QGroupBox(tr("Scores"));
    auto* column = new QVBoxLayout(box);
    for (const instruments::ScoreRule& rule : instrument_.scores) {
      auto* label = new QLabel;
      label->setObjectName(QStringLiteral("score_") + qs(rule.id));
      column->addWidget(label);
      score_labels_[rule.id] = label;
    }
    layout->addWidget(box);
  }
  problem_ = error_label();
  layout->addWidget(problem_);
  update();
}

ItemInput* InstrumentForm::input(const std::string& item) const {
  for (ItemInput* i : inputs_) {
    if (i->item().id == item)
      return i;
  }
  return nullptr;
}

bool InstrumentForm::set_answer(const std::string& item, std::optional<int> value) {
  ItemInput* i = input(item);
  if (i == nullptr || i->credited())
    return false;
  i->set_value(value);
  return true;
}

bool InstrumentForm::credited(const std::string& item) const {
  return std::find(credited_.begin(), credited_.end(), item) != credited_.end();
}

std::map<std::string, double> InstrumentForm::shown_scores() const {
  return scores_;
}

QString InstrumentForm::score_text(const std::string& score) const {
  const auto label = score_labels_.find(score);
  return label == score_labels_.end() ? QString() : label->second->text();
}

QString InstrumentForm::error_of(const std::string& item) const {
  return errors_.message(qs(item));
}

void InstrumentForm::update() {
  // Items in the order asked, each answer added only when no earlier answer credits its
  // item: the scorer says which items its rules fill, and those show the credit.
  answers_.clear();
  instruments::ScoredAnswers scored;
  for (ItemInput* i : inputs_) {
    auto now = instruments::score_available(instrument_, answers_);
    if (now)
      scored = std::move(now).value();
    const auto credit = std::find(scored.credited.begin(), scored.credited.end(), i->item().id);
    i->set_credit(credit != scored.credited.end()
                      ? std::optional<int>(scored.answers.at(i->item().id))
                      : std::nullopt);
    if (const std::optional<int> v = i->value())
      answers_[i->item().id] = *v;
  }
  auto final_scored = instruments::score_available(instrument_, answers_);
  problem_->setText(final_scored ? QString() : qs(final_scored.error()));
  credited_ = final_scored ? final_scored.value().credited : std::vector<std::string>{};
  scores_.clear();
  if (final_scored) {
    for (const instruments::NamedScore& s : final_scored.value().scores)
      scores_[s.id] = s.value;
  }
  for (const auto& [id, label] : score_labels_) {
    const auto value = scores_.find(id);
    QString text = score_name(id) + QStringLiteral(": ") +
                   (value == scores_.end() ? QStringLiteral("–") : number_text(value->second));
    const auto range = ranges_.find(id);
    if (range != ranges_.end()) {
      text += QStringLiteral(" (%1–%2)")
                  .arg(number_text(range->second.first), number_text(range->second.second));
    }
    if (!instrument_.unconfirmed.empty())
      text += QStringLiteral(" — ") + tr("unconfirmed, see the note above");
    label->setText(text);
    label->setAccessibleName(text);
  }
}

Result<instruments::ScoredAnswers> InstrumentForm::check() {
  errors_.clear();
  bool missing = false;
  for (ItemInput* i : inputs_) {
    if (!i->credited() && !i->value()) {
      errors_.set(qs(i->item().id), tr("No answer: every item needs one."));
      missing = true;
    }
  }
  if (missing)
    return make_error(tr("Some items have no answer.").toStdString());
  auto scored = instruments::score_answers(instrument_, answers_);
  if (!scored) {
    // The scorer names the item it refuses: its message goes under that item.
    for (ItemInput* i : inputs_) {
      if (scored.error().find("item '" + i->item().id + "'") != std::string::npos) {
        errors_.set(qs(i->item().id), qs(scored.error()));
        break;
      }
    }
  }
  return scored;
}

}  // namespace egoreach::ui
