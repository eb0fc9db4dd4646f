#pragma once
// A questionnaire as the patient answers it at the kiosk: one item per screen in large
// type, Back and Next, and a last screen that sends the answers once confirmed. Next
// refuses an unanswered item, saying so under it; nothing is stored before the
// confirmation (the kiosk page stores it).

#include <vector>

#include <QWidget>

#include "egoreach/core/instruments/instrument.h"
#include "egoreach/core/instruments/scoring.h"

class QLabel;
class QPushButton;
class QStackedWidget;

namespace egoreach::ui {

class ItemInput;

class KioskQuestionnaire : public QWidget {
  Q_OBJECT

 public:
  KioskQuestionnaire(const instruments::Instrument& instrument, const QString& language,
                     QWidget* parent = nullptr);

  const instruments::Instrument& instrument() const { return instrument_; }
  // The screen shown: 0 .. items - 1, then items (the confirmation).
  int screen() const;
  ItemInput* input(int screen) const { return inputs_.at(static_cast<std::size_t>(screen)); }
  bool next();  // false, with the message under the item, when it is unanswered
  void back();
  // On the confirmation screen: emits confirmed with every answer.
  bool confirm();
  QString problem_text() const;
  void show_problem(const QString& text);
  instruments::Answers answers() const;

 signals:
  void confirmed(const instruments::Answers& answers);

 private:
  void show_screen(int screen);

  instruments::Instrument instrument_;
  QStackedWidget* screens_ = nullptr;
  std::vector<ItemInput*> inputs_;
  QLabel* counter_ = nullptr;
  QLabel* problem_ = nullptr;
  QPushButton* back_ = nullptr;
  QPushButton* next_ = nullptr;
  QPushButton* confirm_ = nullptr;
};

}  // namespace egoreach::ui
