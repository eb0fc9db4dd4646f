#pragma once
// A questionnaire answered by the patient on a panel, one item at a time, from the
// instrument's definition (core/instruments): the item's text in the session's language
// (English where untranslated, the clinic's imported wording when the catalogue carries
// it), its response scale as one button per point with the scale's anchors written under
// the text, and a confirm button. A point chosen can be changed until it is confirmed;
// confirming moves to the next item. What the definition leaves unconfirmed is a
// clinician's matter and is not shown. Only instruments a patient answers alone on a
// panel are accepted: questionnaires whose every item has a scale of at most
// kMaxScalePoints points (not the per-trial detection question, not a clinical scale, not
// an age to type).

#include <optional>
#include <string>
#include <vector>

#include "egoreach/core/instruments/instrument.h"
#include "egoreach/core/instruments/scoring.h"
#include "egoreach/core/result.h"
#include "framework/form_page.h"

namespace egoreach::games {

class QuestionnaireForm {
 public:
  static constexpr int kMaxScalePoints = 7;

  // Errors name the instrument and why a patient cannot answer it on a panel.
  static Result<QuestionnaireForm> create(const instruments::Instrument& instrument,
                                          const std::string& language);

  const instruments::Instrument& instrument() const { return instrument_; }
  int item_count() const { return static_cast<int>(instrument_.items.size()); }
  int current_item() const { return current_; }  // 0-based; item_count() once complete
  bool complete() const { return current_ >= item_count(); }
  // The page of the current item. Precondition: !complete().
  const FormPage& page() const { return page_; }
  // Applies one action; pressing confirm with no point chosen, or anything once complete,
  // does nothing. Returns true when the action confirmed an item.
  bool apply(const FormAction& action);
  // The confirmed answers, by item id (on each item's range).
  const instruments::Answers& answers() const { return answers_; }

 private:
  QuestionnaireForm(instruments::Instrument instrument, std::string language);
  void build_page();
  int points() const;  // of the current item

  instruments::Instrument instrument_;
  std::string language_;
  int current_ = 0;
  FormPage page_;
  instruments::Answers answers_;
};

}  // namespace egoreach::games
