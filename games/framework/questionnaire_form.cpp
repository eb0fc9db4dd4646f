#include "framework/questionnaire_form.h"

#include <algorithm>
#include <cstdio>

namespace egoreach::games {
namespace {

// The text of `key` in `language`, else in English; empty when the definition has none.
std::optional<std::string> find_text(const instruments::Instrument& instrument,
                                     const std::string& language, const std::string& key) {
  for (const std::string& l : {language, std::string("en")}) {
    const auto texts = instrument.texts.find(l);
    if (texts == instrument.texts.end())
      continue;
    const auto text = texts->second.find(key);
    if (text != texts->second.end())
      return text->second;
  }
  return std::nullopt;
}

// "Item 3 of 12" in the session's language (the dashboard's four; English otherwise).
std::string progress_text(const std::string& language, int item, int count) {
  const char* format = "Item %d of %d";
  if (language == "fr")
    format = "Question %d sur %d";
  else if (language == "de")
    format = "Frage %d von %d";
  else if (language == "it")
    format = "Domanda %d di %d";
  char text[64];
  std::snprintf(text, sizeof text, format, item, count);
  return text;
}

}  // namespace

Result<QuestionnaireForm> QuestionnaireForm::create(const instruments::Instrument& instrument,
                                                    const std::string& language) {
  const std::string name = "instrument '" + instrument.id + "'";
  if (instrument.kind != instruments::InstrumentKind::questionnaire)
    return make_error(name + " is a clinical scale: the therapist records it, not the patient");
  if (instrument.items.empty())
    return make_error(name + " has no items");
  if (instrument.id == "detection")
    return make_error(name + " is the per-trial detection question, asked during the trials");
  for (const instruments::Item& item : instrument.items) {
    if (item.max - item.min + 1 > kMaxScalePoints) {
      return make_error(name + ": item '" + item.id + "' is answered on " +
                        std::to_string(item.min) + ".." + std::to_string(item.max) +
                        ", more than the " + std::to_string(kMaxScalePoints) +
                        " points a panel shows as buttons");
    }
  }
  QuestionnaireForm form(instrument, language);
  form.build_page();
  return form;
}

QuestionnaireForm::QuestionnaireForm(instruments::Instrument instrument, std::string language)
    : instrument_(std::move(instrument)), language_(std::move(language)) {}

int QuestionnaireForm::points() const {
  const instruments::Item& item = instrument_.items[static_cast<std::size_t>(current_)];
  return item.max - item.min + 1;
}

void QuestionnaireForm::build_page() {
  if (complete())
    return;
  const instruments::Item& item = instrument_.items[static_cast<std::size_t>(current_)];
  FormPage page;
  page.title = progress_text(language_, current_ + 1, item_count());
  page.text = instrument_.text(language_, item.id);
  for (int value = item.min; value <= item.max; ++value) {
    const std::string number = std::to_string(value);
    page.buttons.push_back(number);
    auto anchor = find_text(instrument_, language_, item.id + ".anchor." + number);
    if (!anchor)
      anchor = find_text(instrument_, language_, "anchor." + number);
    if (anchor)
      page.notes.push_back(number + " = " + *anchor);
  }
  page.buttons.push_back("OK");
  page.serial = page_.serial + 1;
  page_ = std::move(page);
}

bool QuestionnaireForm::apply(const FormAction& action) {
  if (complete())
    return false;
  const int n = points();
  if (action.kind == FormAction::Kind::kMove) {
    // From nothing chosen, the first move chooses the middle of the scale.
    page_.selected = page_.selected < 0
                         ? (n - 1) / 2
                         : std::clamp(page_.selected + (action.value > 0 ? 1 : -1), 0, n - 1);
    return false;
  }
  if (action.value >= 0 && action.value < n) {
    page_.selected = action.value;
    return false;
  }
  if (action.value != n || page_.selected < 0)
    return false;
  const instruments::Item& item = instrument_.items[static_cast<std::size_t>(current_)];
  answers_[item.id] = static_cast<double>(item.min + page_.selected);
  ++current_;
  build_page();
  return true;
}

}  // namespace egoreach::games
