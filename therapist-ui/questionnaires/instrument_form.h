#pragma once
// A form generated from any instrument's definition (built in, or with the clinic's
// imported wording), in the dashboard's language with the definition's English fallback:
// every item with its response scale (item_input.h), the credit rules filled in as core's
// scorer fills them (ARAT: 3 on a subtest's first item shows the rest credited 3), and the
// scores live as items are entered, each one as soon as its items are all entered
// (instruments::score_available: the sub-totals are the scorer's, not the form's). What
// the definition leaves unconfirmed is stated on the form and beside every score.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <QWidget>

#include "common/form_errors.h"
#include "egoreach/core/instruments/instrument.h"
#include "egoreach/core/instruments/scoring.h"
#include "egoreach/core/result.h"

class QLabel;

namespace egoreach::ui {

class ItemInput;

class InstrumentForm : public QWidget {
  Q_OBJECT

 public:
  InstrumentForm(const instruments::Instrument& instrument, const QString& language,
                 QWidget* parent = nullptr);

  const instruments::Instrument& instrument() const { return instrument_; }
  // The answers entered, without the items a credit rule fills (they were not tested).
  const instruments::Answers& answers() const { return answers_; }
  // As a click would: an answer, or none to clear it. False for an unknown or credited item.
  bool set_answer(const std::string& item, std::optional<int> value);
  bool credited(const std::string& item) const;
  // The scores shown now, by id (those whose items are all entered or credited).
  std::map<std::string, double> shown_scores() const;
  // The label of a score as shown ("Total: 31 (0–66)").
  QString score_text(const std::string& score) const;
  // Every answer checked: each missing or refused one explained under its item (nothing is
  // to be stored then); the scored answers when all are valid.
  Result<instruments::ScoredAnswers> check();
  QString error_of(const std::string& item) const;
  ItemInput* input(const std::string& item) const;

 signals:
  void changed();

 private:
  void update();

  instruments::Instrument instrument_;
  std::vector<ItemInput*> inputs_;
  std::map<std::string, QLabel*> score_labels_;
  std::map<std::string, std::pair<double, double>> ranges_;
  std::map<std::string, double> scores_;
  instruments::Answers answers_;
  std::vector<std::string> credited_;
  QLabel* problem_ = nullptr;
  FormErrors errors_;
};

}  // namespace egoreach::ui
