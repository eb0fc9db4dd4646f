#pragma once
// The patient list's search: a row matches when its pseudonym contains the search text,
// ignoring case. Sorting uses the source model's Qt::UserRole keys.

#include <QSortFilterProxyModel>

namespace egoreach::ui {

class PatientFilterModel : public QSortFilterProxyModel {
  Q_OBJECT

 public:
  explicit PatientFilterModel(QObject* parent = nullptr);

  void set_search(const QString& text);

 protected:
  bool filterAcceptsRow(int source_row, const QModelIndex& source_parent) const override;

 private:
  QString search_;
};

}  // namespace egoreach::ui
