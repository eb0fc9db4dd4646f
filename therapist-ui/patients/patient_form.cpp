#include "patients/patient_form.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "common/display_text.h"
#include "common/labels.h"
#include "egoreach/core/simulation/body_dimensions.h"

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

QString metres_text(double value) {
  return QLocale().toString(value, 'f', 3);
}

QLineEdit* length_field(const char* name, const QString& placeholder) {
  auto* field = new QLineEdit;
  field->setObjectName(QString::fromLatin1(name));
  field->setPlaceholderText(placeholder);
  return field;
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
  body_source_ = new QComboBox;
  body_source_->setObjectName(QStringLiteral("body_source"));
  body_source_->addItem(tr("Default body of the height"), QStringLiteral("none"));
  body_source_->addItem(tr("Measured with a tape"), QStringLiteral("tape"));
  body_source_->addItem(tr("Read from a calibration recording"), QStringLiteral("calibration"));
  shoulder_width_ = length_field("shoulder_width", tr("metres, shoulder joint to shoulder joint"));
  upper_arm_ = length_field("upper_arm", tr("metres, shoulder joint to elbow"));
  forearm_ = length_field("forearm", tr("metres, elbow to wrist"));
  auto* calibration_row = new QWidget;
  auto* calibration_layout = new QHBoxLayout(calibration_row);
  calibration_layout->setContentsMargins(0, 0, 0, 0);
  calibration_file_ = new QLabel;
  calibration_file_->setObjectName(QStringLiteral("body_calibration_file"));
  auto* read_button = new QPushButton(tr("&Read a recording…"));
  read_button->setObjectName(QStringLiteral("read_calibration"));
  calibration_layout->addWidget(calibration_file_, 1);
  calibration_layout->addWidget(read_button);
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
  errors_.add_row(form, QStringLiteral("body_source"), tr("&Body:"), body_source_);
  errors_.add_row(form, QStringLiteral("body_calibration_file"), tr("Calibration recording:"),
                  calibration_row);
  errors_.add_row(form, QStringLiteral("shoulder_width"), tr("Shoulder &width (m):"),
                  shoulder_width_);
  errors_.add_row(form, QStringLiteral("upper_arm"), tr("&Upper arm (m):"), upper_arm_);
  errors_.add_row(form, QStringLiteral("forearm"), tr("&Forearm (m):"), forearm_);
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
  connect(body_source_, &QComboBox::currentIndexChanged, this, [this] { show_body_source(); });
  connect(read_button, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Calibration recording"), QString(),
                                                      tr("BVH recordings (*.bvh)"));
    if (!path.isEmpty())
      read_calibration(path);
  });
  show_body_source();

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
  select_code(body_source_, d.body_source);
  calibration_name_ = d.body_calibration_file ? qs(*d.body_calibration_file) : QString();
  shoulder_width_->setText(d.shoulder_width_m ? metres_text(*d.shoulder_width_m) : QString());
  upper_arm_->setText(d.upper_arm_m ? metres_text(*d.upper_arm_m) : QString());
  forearm_->setText(d.forearm_m ? metres_text(*d.forearm_m) : QString());
  notes_->setPlainText(qs(d.notes));
  show_body_source();
}

void PatientForm::show_body_source() {
  const std::string source = code_of(body_source_);
  for (QLineEdit* field : {shoulder_width_, upper_arm_, forearm_}) {
    field->setEnabled(source != "none");
    // A recording's values are read, not typed.
    field->setReadOnly(source == "calibration");
  }
  calibration_file_->setText(source != "calibration"       ? QString()
                             : calibration_name_.isEmpty() ? tr("No recording read yet.")
                                                           : calibration_name_);
}

bool PatientForm::read_calibration(const QString& path) {
  errors_.set(QStringLiteral("body_calibration_file"), QString());
  auto body = simulation::read_body_dimensions_bvh(path.toStdString());
  if (!body) {
    errors_.set(QStringLiteral("body_calibration_file"),
                tr("This recording cannot give the body: %1").arg(qs(body.error())));
    return false;
  }
  select_code(body_source_, "calibration");
  calibration_name_ = QFileInfo(path).fileName();
  height_->setText(QLocale().toString(body.value().stature_m, 'f', 2));
  shoulder_width_->setText(metres_text(body.value().shoulder_width_m));
  upper_arm_->setText(metres_text(body.value().upper_arm_m));
  forearm_->setText(metres_text(body.value().forearm_m));
  show_body_source();
  return true;
}

void PatientForm::collect_body(db::PatientData& d) {
  d.body_source = code_of(body_source_);
  if (d.body_source == "none")
    return;
  if (d.body_source == "calibration") {
    if (calibration_name_.isEmpty()) {
      errors_.set(QStringLiteral("body_calibration_file"),
                  tr("Read the patient's calibration recording, or choose another body."));
      return;
    }
    d.body_calibration_file = calibration_name_.toStdString();
  }
  if (!d.height_m && errors_.message(QStringLiteral("height")).isEmpty())
    errors_.set(QStringLiteral("height"), tr("A measured body needs the standing height."));
  struct Length {
    QLineEdit* field;
    const char* key;
    double low_m, high_m;
    std::optional<double>* value;
  };
  for (const Length& l : {Length{shoulder_width_, "shoulder_width", simulation::kMinShoulderWidthM,
                                 simulation::kMaxShoulderWidthM, &d.shoulder_width_m},
                          Length{upper_arm_, "upper_arm", simulation::kMinUpperArmM,
                                 simulation::kMaxUpperArmM, &d.upper_arm_m},
                          Length{forearm_, "forearm", simulation::kMinForearmM,
                                 simulation::kMaxForearmM, &d.forearm_m}}) {
    const std::optional<double> value = parse_number(l.field->text());
    if (!value || !(*value > l.low_m && *value < l.high_m))
      errors_.set(QString::fromLatin1(l.key),
                  tr("Enter the length in metres, more than %1 and less than %2.")
                      .arg(QLocale().toString(l.low_m, 'f', 2))
                      .arg(QLocale().toString(l.high_m, 'f', 2)));
    else
      *l.value = *value;
  }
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
  collect_body(d);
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
