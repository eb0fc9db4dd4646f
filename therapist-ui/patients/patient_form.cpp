#include "patients/patient_form.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "common/display_text.h"
#include "common/labels.h"

namespace egoreach::ui {

namespace {

constexpr int kMaxPseudonymLength = 64;
constexpr int kMinBirthYear = 1900;
constexpr int kMaxBirthYear = 2100;
// Exclusive bounds, as the database's.
constexpr double kMinHeight_m = 0.5;
constexpr double kMaxHeight_m = 2.5;

QComboBox* code_box(const std::vector<std::string>& codes, QString (*text)(const std::string&)) {
  auto* box = new QComboBox;
  for (const std::string& code : codes)
    box->addItem(text(code), qs(code));
  return box;
}

std::string code_of(const QComboBox* box) {
  return box->currentData().toString().toStdString();
}

void select_code(QComboBox* box, const std::string& code) {
  box->setCurrentIndex(std::max(0, box->findData(qs(code))));
}

// A number typed in the user's locale or with a dot.
std::optional<double> parse_number(const QString& text) {
  bool ok = false;
  double value = QLocale().toDouble(text.trimmed(), &ok);
  if (!ok)
    value = text.trimmed().toDouble(&ok);
  return ok ? std::optional<double>(value) : std::nullopt;
}

}  // namespace

PatientForm::PatientForm(const DashboardContext& context, std::optional<std::int64_t> patient_id,
                         QWidget* parent)
    : QDialog(parent), context_(context), patient_id_(patient_id) {
  setWindowTitle(patient_id ? tr("Edit patient") : tr("New patient"));
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  pseudonym_ = new QLineEdit;
  pseudonym_->setObjectName(QStringLiteral("pseudonym"));
  full_name_ = new QLineEdit;
  full_name_->setObjectName(QStringLiteral("full_name"));
  full_name_->setPlaceholderText(tr("optional; identifying, shown only when asked for"));
  birth_year_ = new QLineEdit;
  birth_year_->setObjectName(QStringLiteral("birth_year"));
  birth_year_->setPlaceholderText(tr("optional, e.g. 1956"));
  sex_ = code_box({"unknown", "female", "male", "other"}, sex_text);
  handedness_ = code_box({"unknown", "right", "left", "ambidextrous"}, handedness_text);
  affected_side_ = code_box({"none", "left", "right", "both"}, side_text);
  height_ = new QLineEdit;
  height_->setObjectName(QStringLiteral("height"));
  height_->setPlaceholderText(tr("optional, metres, e.g. 1.72"));
  notes_ = new QPlainTextEdit;
  notes_->setTabChangesFocus(true);
  notes_->setMaximumHeight(80);
  errors_.add_row(form, QStringLiteral("pseudonym"), tr("&Pseudonym:"), pseudonym_);
  errors_.add_row(form, QStringLiteral("full_name"), tr("Full &name:"), full_name_);
  errors_.add_row(form, QStringLiteral("birth_year"), tr("&Year of birth:"), birth_year_);
  errors_.add_row(form, QStringLiteral("sex"), tr("Se&x:"), sex_);
  errors_.add_row(form, QStringLiteral("handedness"), tr("&Handedness:"), handedness_);
  errors_.add_row(form, QStringLiteral("affected_side"), tr("&Affected side:"), affected_side_);
  errors_.add_row(form, QStringLiteral("height"), tr("H&eight (m):"), height_);
  errors_.add_row(form, QStringLiteral("notes"), tr("N&otes:"), notes_);
  layout->addLayout(form);
  problem_ = error_label();
  layout->addWidget(problem_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel);
  buttons->button(QDialogButtonBox::Save)->setText(tr("&Save"));
  buttons->button(QDialogButtonBox::Cancel)->setText(tr("Cancel"));
  layout->addWidget(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, [this] {
    if (save())
      accept();
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

  if (patient_id_) {
    auto patient = db::PatientRepository(*context_.database).get(context_.principal, *patient_id_);
    if (patient)
      load(patient.value().data);
    else
      problem_->setText(qs(patient.error()));
  }
}

void PatientForm::load(const db::PatientData& d) {
  pseudonym_->setText(qs(d.pseudonym));
  full_name_->setText(d.full_name ? qs(*d.full_name) : QString());
  birth_year_->setText(d.birth_year ? QString::number(*d.birth_year) : QString());
  select_code(sex_, d.sex);
  select_code(handedness_, d.handedness);
  select_code(affected_side_, d.affected_side);
  height_->setText(d.height_m ? QLocale().toString(*d.height_m, 'f', 2) : QString());
  notes_->setPlainText(qs(d.notes));
}

std::optional<db::PatientData> PatientForm::collect() {
  errors_.clear();
  problem_->clear();
  db::PatientData d;
  const QString pseudonym = pseudonym_->text().trimmed();
  if (pseudonym.isEmpty())
    errors_.set(QStringLiteral("pseudonym"), tr("Enter a pseudonym."));
  else if (pseudonym.toUtf8().size() > kMaxPseudonymLength)  // the database counts bytes
    errors_.set(QStringLiteral("pseudonym"),
                tr("A pseudonym has at most %1 characters (an accented letter counts as two).")
                    .arg(kMaxPseudonymLength));
  d.pseudonym = pseudonym.toStdString();
  if (!full_name_->text().trimmed().isEmpty())
    d.full_name = full_name_->text().trimmed().toStdString();
  if (const QString year = birth_year_->text().trimmed(); !year.isEmpty()) {
    bool ok = false;
    const int value = year.toInt(&ok);
    if (!ok || value < kMinBirthYear || value > kMaxBirthYear)
      errors_.set(QStringLiteral("birth_year"),
                  tr("Enter a year between %1 and %2.").arg(kMinBirthYear).arg(kMaxBirthYear));
    else
      d.birth_year = value;
  }
  d.sex = code_of(sex_);
  d.handedness = code_of(handedness_);
  d.affected_side = code_of(affected_side_);
  if (const QString height = height_->text().trimmed(); !height.isEmpty()) {
    const std::optional<double> value = parse_number(height);
    if (!value || !(*value > kMinHeight_m && *value < kMaxHeight_m))
      errors_.set(QStringLiteral("height"),
                  tr("Enter the standing height in metres, more than %1 and less than %2.")
                      .arg(QLocale().toString(kMinHeight_m, 'f', 1))
                      .arg(QLocale().toString(kMaxHeight_m, 'f', 1)));
    else
      d.height_m = *value;
  }
  d.notes = notes_->toPlainText().toStdString();
  if (!errors_.empty())
    return std::nullopt;
  return d;
}

bool PatientForm::save() {
  const std::optional<db::PatientData> patient = collect();
  if (!patient)
    return false;
  db::PatientRepository patients(*context_.database);
  if (patient_id_) {
    if (Status s = patients.update(context_.principal, *patient_id_, *patient); !s) {
      problem_->setText(qs(s.error()));
      return false;
    }
    return true;
  }
  auto created = patients.create(context_.principal, *patient);
  if (!created) {
    if (created.error().find("already used") != std::string::npos)
      errors_.set(QStringLiteral("pseudonym"), tr("Another patient already has this pseudonym."));
    else
      problem_->setText(qs(created.error()));
    return false;
  }
  patient_id_ = created.value();
  return true;
}

}  // namespace egoreach::ui
