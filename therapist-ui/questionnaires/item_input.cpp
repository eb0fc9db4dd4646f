#include "questionnaires/item_input.h"

#include <QBoxLayout>
#include <QButtonGroup>
#include <QRadioButton>
#include <QSpinBox>

#include "common/display_text.h"

namespace egoreach::ui {

ItemInput::ItemInput(const instruments::Instrument& instrument, const instruments::Item& item,
                     const QString& language, const QString& accessible_item, QWidget* parent)
    : QWidget(parent), item_(item) {
  const std::string lang = language.toStdString();
  if (uses_buttons(item)) {
    const bool long_anchors = [&] {
      for (int v = item.min; v <= item.max; ++v) {
        const std::string own = item.id + ".anchor." + std::to_string(v);
        const std::string shared = "anchor." + std::to_string(v);
        if (instrument.text(lang, own) != own || instrument.text(lang, shared) != shared)
          return true;
      }
      return false;
    }();
    // Anchored values read one under the other; bare numbers fit on a line.
    auto* layout = long_anchors ? static_cast<QBoxLayout*>(new QVBoxLayout(this))
                                : static_cast<QBoxLayout*>(new QHBoxLayout(this));
    layout->setContentsMargins(0, 0, 0, 0);
    // Exclusive: one Tab stop per item, the arrow keys move between its values.
    group_ = new QButtonGroup(this);
    for (int v = item.min; v <= item.max; ++v) {
      const std::string own = item.id + ".anchor." + std::to_string(v);
      const std::string shared = "anchor." + std::to_string(v);
      std::string anchor = instrument.text(lang, own);
      if (anchor == own)
        anchor = instrument.text(lang, shared);
      if (anchor == shared)
        anchor.clear();
      const QString number = QString::number(v);
      auto* button =
          new QRadioButton(anchor.empty() ? number : number + QStringLiteral(" – ") + qs(anchor));
      button->setAccessibleName(accessible_item + QStringLiteral(": ") + button->text());
      button->setObjectName(qs(item.id) + QStringLiteral("_") + number);
      group_->addButton(button, v);
      layout->addWidget(button);
      buttons_.push_back(button);
    }
    layout->addStretch();
    connect(group_, &QButtonGroup::idToggled, this, [this](int, bool on) {
      if (on)
        emit changed();
    });
  } else {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    spin_ = new QSpinBox;
    spin_->setObjectName(qs(item.id));
    // One below the range is "not entered": no count is taken for granted.
    spin_->setRange(item.min - 1, item.max);
    spin_->setSpecialValueText(tr("not entered"));
    spin_->setValue(item.min - 1);
    spin_->setAccessibleName(accessible_item);
    spin_->setMinimumWidth(140);
    layout->addWidget(spin_);
    layout->addStretch();
    connect(spin_, &QSpinBox::valueChanged, this, [this] { emit changed(); });
  }
}

std::optional<int> ItemInput::value() const {
  if (credit_)
    return std::nullopt;
  if (spin_) {
    return spin_->value() < item_.min ? std::nullopt : std::optional<int>(spin_->value());
  }
  for (QAbstractButton* b : group_->buttons()) {
    if (b->isChecked())
      return group_->id(b);
  }
  return std::nullopt;
}

void ItemInput::set_value(std::optional<int> value) {
  if (spin_) {
    spin_->setValue(value ? *value : item_.min - 1);
    return;
  }
  if (value) {
    if (QAbstractButton* b = group_->button(*value))
      b->setChecked(true);
    return;
  }
  // An exclusive group keeps one button checked: released for the time of clearing it.
  group_->setExclusive(false);
  for (QAbstractButton* b : group_->buttons())
    b->setChecked(false);
  group_->setExclusive(true);
  emit changed();
}

void ItemInput::set_credit(std::optional<int> credit) {
  if (credit == credit_)
    return;
  const QSignalBlocker block(this);
  if (credit && !credit_)
    kept_ = value();
  const std::optional<int> restore = credit ? credit : kept_;
  credit_.reset();
  set_value(restore);
  credit_ = credit;
  if (spin_)
    spin_->setEnabled(!credit);
  for (QRadioButton* b : buttons_)
    b->setEnabled(!credit);
}

void ItemInput::set_text_scale(double scale) {
  QFont f = font();
  f.setPointSizeF(f.pointSizeF() * scale);
  for (QRadioButton* b : buttons_) {
    b->setFont(f);
    b->setMinimumHeight(static_cast<int>(32 * scale));
  }
  if (spin_) {
    spin_->setFont(f);
    spin_->setMinimumHeight(static_cast<int>(32 * scale));
  }
}

QWidget* ItemInput::first_control() const {
  return spin_ ? static_cast<QWidget*>(spin_) : buttons_.front();
}

}  // namespace egoreach::ui
