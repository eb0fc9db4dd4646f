#include "programs/program_page.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QVBoxLayout>

#include "common/display_text.h"
#include "common/labels.h"
#include "egoreach/core/distortion/distortion.h"
#include "egoreach/db/calibrations.h"
#include "egoreach/db/patients.h"

namespace egoreach::ui {

namespace {

QDoubleSpinBox* gain_box() {
  auto* box = new QDoubleSpinBox;
  // Wider than the product's range so that a value outside it is refused with a message.
  box->setRange(-2 * kMaxProgramGain_db, 2 * kMaxProgramGain_db);
  box->setDecimals(1);
  box->setSingleStep(0.5);
  box->setSuffix(QStringLiteral(" dB"));
  return box;
}

}  // namespace

ProgramPage::ProgramPage(const DashboardContext& context, QStringList games, QWidget* parent)
    : QWidget(parent), context_(context) {
  auto* layout = new QVBoxLayout(this);
  title_ = page_title();
  layout->addWidget(title_);
  auto* form = new QFormLayout;
  name_ = new QLineEdit;
  name_->setObjectName(QStringLiteral("program_name"));
  games_ = new QStandardItemModel(this);
  for (const QString& game : games) {
    auto* item = new QStandardItem(game);
    item->setCheckable(true);
    item->setEditable(false);
    games_->appendRow(item);
  }
  games_view_ = new QListView;
  games_view_->setObjectName(QStringLiteral("program_games"));
  games_view_->setModel(games_);
  games_view_->setTabKeyNavigation(false);
  games_view_->setMaximumHeight(90);
  sessions_ = new QSpinBox;
  sessions_->setRange(0, 50);
  trials_ = new QSpinBox;
  trials_->setRange(0, 5000);
  policy_ = new QComboBox;
  policy_->setObjectName(QStringLiteral("program_policy"));
  for (const char* code : {"fixed", "below_jnd", "progressive"})
    policy_->addItem(policy_text(code), QString::fromLatin1(code));
  distortion_ = new QComboBox;
  distortion_->setObjectName(QStringLiteral("program_distortion"));
  for (const char* code : {"uniform", "exponential", "cosine"})
    distortion_->addItem(distortion_text(code), QString::fromLatin1(code));
  // Wider than the product's ranges so that a value outside them is refused with a message.
  strength_ = new QDoubleSpinBox;
  strength_->setObjectName(QStringLiteral("program_strength"));
  strength_->setRange(-2 * kMaxAbsExponentialStrength, 2 * kMaxAbsExponentialStrength);
  strength_->setDecimals(3);
  strength_->setSingleStep(0.01);
  action_range_ = new QDoubleSpinBox;
  action_range_->setObjectName(QStringLiteral("program_action_range"));
  action_range_->setRange(0.0, 2 * kMaxActionRangeM);
  action_range_->setDecimals(2);
  action_range_->setSingleStep(0.05);
  action_range_->setSuffix(QStringLiteral(" m"));
  gain_ = gain_box();
  gain_->setObjectName(QStringLiteral("program_gain"));
  min_gain_ = gain_box();
  min_gain_->setObjectName(QStringLiteral("program_min_gain"));
  max_gain_ = gain_box();
  max_gain_->setObjectName(QStringLiteral("program_max_gain"));
  errors_.add_row(form, QStringLiteral("name"), tr("&Name:"), name_);
  errors_.add_row(form, QStringLiteral("games"), tr("&Games:"), games_view_);
  errors_.add_row(form, QStringLiteral("sessions_per_week"), tr("Sessions a &week:"), sessions_);
  errors_.add_row(form, QStringLiteral("trials_per_session"), tr("&Trials a session:"), trials_);
  errors_.add_row(form, QStringLiteral("distortion"), tr("&Distortion:"), distortion_);
  errors_.add_row(form, QStringLiteral("strength"),
                  tr("&Strength (exponential: no unit; cosine: m):"), strength_);
  errors_.add_row(form, QStringLiteral("action_range_m"), tr("&Action range:"), action_range_);
  errors_.add_row(form, QStringLiteral("gain_policy"), tr("Gain &policy:"), policy_);
  errors_.add_row(form, QStringLiteral("gain_db"), tr("Ga&in (fixed, or the first session):"),
                  gain_);
  errors_.add_row(form, QStringLiteral("min_gain_db"), tr("&Lowest gain (hindrance limit):"),
                  min_gain_);
  errors_.add_row(form, QStringLiteral("max_gain_db"), tr("&Highest gain (amplification limit):"),
                  max_gain_);
  layout->addLayout(form);
  warnings_ = new QLabel;
  warnings_->setObjectName(QStringLiteral("program_warnings"));
  warnings_->setWordWrap(true);
  warnings_->setStyleSheet(QStringLiteral("color: #b26a00;"));
  layout->addWidget(warnings_);
  problem_ = new QLabel;
  problem_->setWordWrap(true);
  layout->addWidget(problem_);
  auto* buttons = new QHBoxLayout;
  auto* save_button = new QPushButton(tr("&Save the program"));
  save_button->setObjectName(QStringLiteral("save_program"));
  buttons->addStretch();
  buttons->addWidget(save_button);
  layout->addLayout(buttons);
  layout->addStretch();

  connect(save_button, &QPushButton::clicked, this, &ProgramPage::save);
  const auto recheck = [this] { run_checks(); };
  connect(name_, &QLineEdit::textChanged, this, recheck);
  connect(games_, &QStandardItemModel::itemChanged, this, recheck);
  connect(sessions_, &QSpinBox::valueChanged, this, recheck);
  connect(trials_, &QSpinBox::valueChanged, this, recheck);
  connect(policy_, &QComboBox::currentIndexChanged, this, recheck);
  connect(distortion_, &QComboBox::currentIndexChanged, this, recheck);
  for (QDoubleSpinBox* box : {strength_, action_range_})
    connect(box, &QDoubleSpinBox::valueChanged, this, recheck);
  for (QDoubleSpinBox* box : {gain_, min_gain_, max_gain_})
    connect(box, &QDoubleSpinBox::valueChanged, this, recheck);
}

void ProgramPage::show_patient(std::int64_t patient_id) {
  patient_id_ = patient_id;
  problem_->clear();
  const db::Database& database = *context_.database;
  auto patient = db::PatientRepository(database).get(context_.principal, patient_id);
  title_->setText(patient ? tr("Program of %1").arg(qs(patient.value().data.pseudonym))
                          : qs(patient.error()));
  threshold_ = {};
  auto calibration = db::CalibrationRepository(database).latest(context_.principal, patient_id);
  if (calibration && calibration.value()) {
    threshold_.amplification_jnd_db = calibration.value()->data.jnd_db;
    threshold_.censoring = calibration.value()->data.jnd_censoring;
  }
  db::ProgramData d;
  d.name = tr("Reaching program").toStdString();
  d.max_gain_db = 6.0;
  d.min_gain_db = -3.0;
  auto active = db::ProgramRepository(database).active_for_patient(context_.principal, patient_id);
  if (active && active.value())
    d = active.value()->data;
  name_->setText(qs(d.name));
  for (int row = 0; row < games_->rowCount(); ++row) {
    QStandardItem* item = games_->item(row);
    const bool chosen =
        std::find(d.games.begin(), d.games.end(), item->text().toStdString()) != d.games.end();
    item->setCheckState(chosen ? Qt::Checked : Qt::Unchecked);
  }
  sessions_->setValue(d.sessions_per_week);
  trials_->setValue(d.trials_per_session);
  policy_->setCurrentIndex(std::max(0, policy_->findData(qs(d.gain_policy))));
  distortion_->setCurrentIndex(std::max(0, distortion_->findData(qs(d.distortion))));
  strength_->setValue(d.strength);
  action_range_->setValue(d.action_range_m);
  gain_->setValue(d.gain_db);
  min_gain_->setValue(d.min_gain_db);
  max_gain_->setValue(d.max_gain_db);
  run_checks();
}

db::ProgramData ProgramPage::current() const {
  db::ProgramData d;
  d.patient_id = patient_id_;
  d.name = name_->text().trimmed().toStdString();
  for (int row = 0; row < games_->rowCount(); ++row) {
    if (games_->item(row)->checkState() == Qt::Checked)
      d.games.push_back(games_->item(row)->text().toStdString());
  }
  d.sessions_per_week = sessions_->value();
  d.trials_per_session = trials_->value();
  d.gain_policy = policy_->currentData().toString().toStdString();
  d.gain_db = gain_->value();
  d.min_gain_db = min_gain_->value();
  d.max_gain_db = max_gain_->value();
  d.distortion = distortion_->currentData().toString().toStdString();
  // A uniform gain stores no shape: the fields keep what was typed, in case it is chosen again.
  if (d.distortion != "uniform") {
    d.strength = strength_->value();
    d.action_range_m = action_range_->value();
  }
  d.active = true;
  return d;
}

QStringList ProgramPage::warnings() const {
  return warnings_->text().isEmpty() ? QStringList() : warnings_->text().split(QLatin1Char('\n'));
}

ProgramCheck ProgramPage::run_checks() {
  const bool shaped = distortion_->currentData().toString() != QLatin1String("uniform");
  strength_->setEnabled(shaped);
  action_range_->setEnabled(shaped);
  ProgramCheck check = check_program(current(), threshold_);
  errors_.clear();
  for (const auto& [key, message] : check.errors)
    errors_.set(key, message);
  warnings_->setText(check.warnings.join(QLatin1Char('\n')));
  return check;
}

bool ProgramPage::save() {
  problem_->clear();
  if (!run_checks().ok())
    return false;
  auto id = db::ProgramRepository(*context_.database).create(context_.principal, current());
  if (!id) {
    problem_->setText(qs(id.error()));
    return false;
  }
  problem_->setText(tr("Saved: this is now the patient's active program."));
  emit saved(patient_id_);
  return true;
}

}  // namespace egoreach::ui
