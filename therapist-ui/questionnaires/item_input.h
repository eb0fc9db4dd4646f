#pragma once
// One item's answer control, chosen by its response scale: a radio button per value, with
// the definition's anchor text beside its number, for a short scale (at most 11 values);
// a spin box for a count or a long range (Box and Block's blocks, an age), whose lowest
// position means "not entered". An item a credit rule fills shows the credited value,
// disabled. Reversed items look like every other item: the scale is shown as asked.

#include <optional>
#include <vector>

#include <QWidget>

#include "egoreach/core/instruments/instrument.h"

class QButtonGroup;
class QRadioButton;
class QSpinBox;

namespace egoreach::ui {

class ItemInput : public QWidget {
  Q_OBJECT

 public:
  // `language` picks the anchors' texts (English where untranslated); `accessible_item`
  // names the buttons ("<item>: <value>") for a screen reader.
  ItemInput(const instruments::Instrument& instrument, const instruments::Item& item,
            const QString& language, const QString& accessible_item, QWidget* parent = nullptr);

  const instruments::Item& item() const { return item_; }
  // The value entered, none when unanswered or credited.
  std::optional<int> value() const;
  void set_value(std::optional<int> value);
  // Shows `credit` (disabled) in place of an answer; none gives the control back.
  void set_credit(std::optional<int> credit);
  bool credited() const { return credit_.has_value(); }
  // The font of every button and of the spin box (the kiosk's large type).
  void set_text_scale(double scale);
  // The first control, for the focus.
  QWidget* first_control() const;

  static bool uses_buttons(const instruments::Item& item) { return item.max - item.min <= 10; }

 signals:
  void changed();

 private:
  instruments::Item item_;
  QButtonGroup* group_ = nullptr;
  std::vector<QRadioButton*> buttons_;  // value item.min + index
  QSpinBox* spin_ = nullptr;
  std::optional<int> credit_;
  std::optional<int> kept_;  // the answer a credit hides, back when the credit goes
};

}  // namespace egoreach::ui
