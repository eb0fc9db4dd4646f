#pragma once
// The error line under each field of a form: a refused value is explained right where it
// was typed, and a form stores nothing while any of its lines shows an error.

#include <map>

#include <QLabel>
#include <QString>

class QFormLayout;

namespace egoreach::ui {

class FormErrors {
 public:
  // Adds the row "label: field" with its (hidden) error line under the field, and names
  // the field for accessibility after its label.
  void add_row(QFormLayout* form, const QString& key, const QString& label, QWidget* field);
  void set(const QString& key, const QString& message);
  void clear();
  bool empty() const;
  // The message shown under the field, empty when none.
  QString message(const QString& key) const;

 private:
  std::map<QString, QLabel*> lines_;
};

}  // namespace egoreach::ui
