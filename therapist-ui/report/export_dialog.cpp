#include "report/export_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

#include "common/background_work.h"
#include "common/display_text.h"
#include "egoreach/db/patients.h"
#include "report/report_export.h"

namespace egoreach::ui {

namespace {

constexpr const char* kFolderKey = "export/folder";

QSettings settings_store() {
  return QSettings(QStringLiteral("EgoReach"), QStringLiteral("dashboard"));
}

// The dashboard's language when the report speaks it, else English.
QString report_language() {
  const QString code = QLocale().name().section(QLatin1Char('_'), 0, 0);
  const QStringList spoken{QStringLiteral("en"), QStringLiteral("fr"), QStringLiteral("de"),
                           QStringLiteral("it")};
  return spoken.contains(code) ? code : QStringLiteral("en");
}

}  // namespace

ExportDialog::ExportDialog(const DashboardContext& context, std::int64_t patient_id,
                           QWidget* parent)
    : QDialog(parent), context_(context), patient_id_(patient_id) {
  setObjectName(QStringLiteral("export_dialog"));
  auto patient = db::PatientRepository(*context_.database).get(context_.principal, patient_id);
  pseudonym_ = patient ? qs(patient.value().data.pseudonym) : QString::number(patient_id);
  setWindowTitle(tr("Export %1").arg(pseudonym_));

  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  format_ = new QComboBox;
  format_->setObjectName(QStringLiteral("export_format"));
  format_->addItem(tr("Progress report (PDF)"), QStringLiteral("pdf"));
  format_->addItem(tr("Tables (CSV, a new folder)"), QStringLiteral("csv"));
  format_->addItem(tr("FHIR R4 bundle (JSON)"), QStringLiteral("fhir"));
  errors_.add_row(form, QStringLiteral("format"), tr("&Format:"), format_);

  const QDate today = QDate::currentDate();
  auto start =
      report::default_period_start(*context_.database, context_.principal, patient_id, today);
  from_ = new QDateEdit(start ? start.value() : today);
  from_->setObjectName(QStringLiteral("export_from"));
  from_->setCalendarPopup(true);
  to_ = new QDateEdit(today);
  to_->setObjectName(QStringLiteral("export_to"));
  to_->setCalendarPopup(true);
  errors_.add_row(form, QStringLiteral("from"), tr("Fro&m:"), from_);
  errors_.add_row(form, QStringLiteral("to"), tr("&To:"), to_);

  identified_ = new QCheckBox(tr("Include the patient's &name (identified export)"));
  identified_->setObjectName(QStringLiteral("export_identified"));
  errors_.add_row(form, QStringLiteral("identified"), tr("Identity:"), identified_);

  assessment_ = new QPlainTextEdit;
  assessment_->setObjectName(QStringLiteral("export_assessment"));
  assessment_->setTabChangesFocus(true);
  assessment_->setPlaceholderText(tr("Empty: a box to write in on the printed report"));
  errors_.add_row(form, QStringLiteral("assessment"), tr("&Assessment:"), assessment_);
  plan_ = new QPlainTextEdit;
  plan_->setObjectName(QStringLiteral("export_plan"));
  plan_->setTabChangesFocus(true);
  plan_->setPlaceholderText(tr("Empty: a box to write in on the printed report"));
  errors_.add_row(form, QStringLiteral("plan"), tr("&Plan:"), plan_);
  signer_ = new QLineEdit;
  signer_->setObjectName(QStringLiteral("export_signer"));
  errors_.add_row(form, QStringLiteral("signer"), tr("S&igned by:"), signer_);

  auto* file_row = new QWidget;
  auto* file_layout = new QHBoxLayout(file_row);
  file_layout->setContentsMargins(0, 0, 0, 0);
  path_ = new QLineEdit;
  path_->setObjectName(QStringLiteral("export_path"));
  auto* browse = new QPushButton(tr("&Browse…"));
  browse->setObjectName(QStringLiteral("export_browse"));
  file_layout->addWidget(path_, 1);
  file_layout->addWidget(browse);
  errors_.add_row(form, QStringLiteral("path"), tr("&Save to:"), file_row);
  path_->setAccessibleName(tr("Save to"));
  layout->addLayout(form);

  result_ = new QLabel;
  result_->setObjectName(QStringLiteral("export_result"));
  result_->setWordWrap(true);
  result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(result_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  export_ = buttons->addButton(tr("&Export"), QDialogButtonBox::ActionRole);
  export_->setObjectName(QStringLiteral("export_run"));
  layout->addWidget(buttons);

  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(export_, &QPushButton::clicked, this, [this] { (void)export_now(); });
  connect(browse, &QPushButton::clicked, this, &ExportDialog::choose_file);
  connect(format_, &QComboBox::currentIndexChanged, this, &ExportDialog::format_changed);
  format_changed();
}

QString ExportDialog::default_file_name() const {
  const QString folder =
      settings_store().value(QString::fromUtf8(kFolderKey), QDir::homePath()).toString();
  const QString format = format_->currentData().toString();
  const QString day = to_->date().toString(Qt::ISODate);
  QString name;
  if (format == QLatin1String("pdf"))
    name = QStringLiteral("%1-report-%2.pdf").arg(pseudonym_, day);
  else if (format == QLatin1String("csv"))
    name = QStringLiteral("%1-csv-%2").arg(pseudonym_, day);
  else
    name = QStringLiteral("%1-fhir-%2.json").arg(pseudonym_, day);
  return QDir(folder).filePath(name);
}

void ExportDialog::format_changed() {
  const bool pdf = format_->currentData().toString() == QLatin1String("pdf");
  // The period and the clinician's text are the report's; CSV and FHIR hold the whole record.
  for (QWidget* w : std::initializer_list<QWidget*>{from_, to_, assessment_, plan_, signer_})
    w->setEnabled(pdf);
  path_->setText(default_file_name());
}

void ExportDialog::choose_file() {
  const QString chosen = QFileDialog::getSaveFileName(this, tr("Export to"), path_->text());
  if (chosen.isEmpty())
    return;
  path_->setText(chosen);
}

bool ExportDialog::export_now() {
  errors_.clear();
  result_->clear();
  const QString format = format_->currentData().toString();
  const bool pdf = format == QLatin1String("pdf");
  if (!context_.principal.is_staff()) {
    result_->setText(tr("Only staff can export patient data."));
    return false;
  }
  if (pdf && from_->date() > to_->date())
    errors_.set(QStringLiteral("from"), tr("The period starts after it ends."));
  const QString path = path_->text().trimmed();
  if (path.isEmpty())
    errors_.set(QStringLiteral("path"), tr("Choose where to save the export."));
  if (!errors_.empty())
    return false;

  report::ReportRequest request;
  request.patient_id = patient_id_;
  request.from = from_->date();
  request.to = to_->date();
  request.identified = identified_->isChecked();
  request.language = report_language();
  request.assessment = assessment_->toPlainText().trimmed();
  request.plan = plan_->toPlainText().trimmed();
  request.signer_name = signer_->text().trimmed();
  request.signer_role = role_text(std::string(db::role_name(context_.principal.role)));
  const report::ExportFormat kind = pdf                              ? report::ExportFormat::kPdf
                                    : format == QLatin1String("csv") ? report::ExportFormat::kCsv
                                                                     : report::ExportFormat::kFhir;
  // The worker reads on its own read-only connection: a connection belongs to its thread.
  const db::DatabaseLocation location = context_.database->location();
  const db::Principal who = context_.principal;
  const std::string out = path.toStdString();
  auto pages = std::make_shared<int>(0);
  const Status s = run_in_background(
      this, tr("Exporting %1…").arg(pseudonym_),
      [location, who, kind, request, out, pages](const auto& progress) -> Status {
        db::OpenOptions options;
        options.create_if_missing = false;
        options.read_only = true;
        options.migrate = false;
        auto database = db::Database::open(location, options);
        if (!database)
          return make_error(database.error());
        auto written = report::export_patient(database.value(), who, kind, request, out,
                                              [&](int done, int total) { progress(done, total); });
        if (!written)
          return make_error(written.error());
        *pages = written.value();
        return {};
      });
  if (!s) {
    result_->setText(tr("The export failed, nothing was written to %1: %2")
                         .arg(QDir::toNativeSeparators(path), qs(s.error())));
    return false;
  }
  settings_store().setValue(QString::fromUtf8(kFolderKey), QFileInfo(path).absolutePath());
  result_->setText(pdf ? tr("Exported the progress report of %1 to %2 (%3 pages).")
                             .arg(pseudonym_, QDir::toNativeSeparators(path))
                             .arg(*pages)
                       : tr("Exported %1 to %2.").arg(pseudonym_, QDir::toNativeSeparators(path)));
  return true;
}

QString ExportDialog::result_text() const {
  return result_->text();
}

}  // namespace egoreach::ui
