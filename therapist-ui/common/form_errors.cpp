#include "common/form_errors.h"

#include <cassert>

#include <QFormLayout>
#include <QVBoxLayout>

#include "common/labels.h"

namespace egoreach::ui {

void FormErrors::add_row(QFormLayout* form, const QString& key, const QString& label,
                         QWidget* field) {
  auto* cell = new QWidget;
  auto* column = new QVBoxLayout(cell);
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(2);
  column->addWidget(field);
  QLabel* line = error_label();
  line->setObjectName(key + QStringLiteral("_error"));
  line->setVisible(false);
  column->addWidget(line);
  auto* caption = new QLabel(label);
  caption->setBuddy(field);
  form->addRow(caption, cell);
  field->setAccessibleName(QString(label).remove(QLatin1Char('&')));
  lines_[key] = line;
}

void FormErrors::set(const QString& key, const QString& message) {
  auto it = lines_.find(key);
  assert(it != lines_.end());
  it->second->setText(message);
  it->second->setAccessibleName(message);
  it->second->setVisible(!message.isEmpty());
}

void FormErrors::clear() {
  for (auto& [key, line] : lines_) {
    line->clear();
    line->setVisible(false);
  }
}

bool FormErrors::empty() const {
  for (const auto& [key, line] : lines_) {
    if (!line->text().isEmpty())
      return false;
  }
  return true;
}

QString FormErrors::message(const QString& key) const {
  auto it = lines_.find(key);
  return it == lines_.end() ? QString() : it->second->text();
}

}  // namespace egoreach::ui
