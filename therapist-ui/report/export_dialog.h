#pragma once
// Exporting a patient from the dashboard (staff only): the PDF progress report of a period
// (by default the active program's start, or the first session when earlier, to today)
// with the clinician's assessment and plan, or the whole record as CSV tables (a new
// folder) or a FHIR R4 bundle; pseudonymised unless the staff member asks for the name.
// The file is chosen with a file dialog that starts in the folder last used (QSettings);
// the export runs off the window's thread behind a progress dialog, on its own read-only
// connection, in the dashboard's language, and ends with a message naming the file.

#include <cstdint>

#include <QDialog>

#include "common/dashboard_context.h"
#include "common/form_errors.h"

class QCheckBox;
class QComboBox;
class QDateEdit;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;

namespace egoreach::ui {

class ExportDialog : public QDialog {
  Q_OBJECT

 public:
  ExportDialog(const DashboardContext& context, std::int64_t patient_id, QWidget* parent = nullptr);

  // Checks the form and exports; false, with the reason next to the field or in the
  // result line, when nothing was written.
  bool export_now();
  QString result_text() const;
  QString field_error(const QString& key) const { return errors_.message(key); }

 private:
  void format_changed();
  void choose_file();
  QString default_file_name() const;

  const DashboardContext& context_;
  std::int64_t patient_id_ = 0;
  QString pseudonym_;
  FormErrors errors_;
  QComboBox* format_ = nullptr;
  QDateEdit* from_ = nullptr;
  QDateEdit* to_ = nullptr;
  QCheckBox* identified_ = nullptr;
  QPlainTextEdit* assessment_ = nullptr;
  QPlainTextEdit* plan_ = nullptr;
  QLineEdit* signer_ = nullptr;
  QLineEdit* path_ = nullptr;
  QPushButton* export_ = nullptr;
  QLabel* result_ = nullptr;
};

}  // namespace egoreach::ui
