#include "calibration/calibration_page.h"

#include <cmath>

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QLocale>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScatterSeries>
#include <QVBoxLayout>
#include <QValueAxis>

#include "common/display_text.h"
#include "common/labels.h"
#include "egoreach/db/patients.h"
#include "sessions/session_monitor.h"

namespace egoreach::ui {

namespace {

constexpr int kCurvePoints = 120;

QString jnd_line(const QString& sign, const SignFit& s) {
  if (!s.fit)
    return CalibrationPage::tr("%1: no answers").arg(sign);
  const calibration::PsychometricFit& f = *s.fit;
  const QString value = gain_text(f.function.threshold_db);
  if (f.censoring == calibration::Censoring::below)
    return CalibrationPage::tr("%1: below %2 (%3 answers; every level presented was noticed)")
        .arg(sign, value)
        .arg(f.trials);
  if (f.censoring == calibration::Censoring::above)
    return CalibrationPage::tr("%1: above %2 (%3 answers; no level presented was noticed)")
        .arg(sign, value)
        .arg(f.trials);
  return CalibrationPage::tr("%1: %2 ± %3 dB (%4 answers)")
      .arg(sign, value, QLocale().toString(f.threshold_se_db, 'f', 2))
      .arg(f.trials);
}

}  // namespace

CalibrationPage::CalibrationPage(const DashboardContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
  auto* layout = new QVBoxLayout(this);
  title_ = page_title();
  layout->addWidget(title_);
  auto* bar = new QHBoxLayout;
  mode_choice_ = new QComboBox;
  mode_choice_->setObjectName(QStringLiteral("calibration_mode"));
  mode_choice_->setAccessibleName(tr("Where the calibration is played"));
  add_mode_choices(mode_choice_);
  start_ = new QPushButton(tr("&Start the calibration"));
  start_->setObjectName(QStringLiteral("start_calibration"));
  bar->addWidget(mode_choice_);
  bar->addWidget(start_);
  bar->addStretch();
  layout->addLayout(bar);
  log_ = new QPlainTextEdit;
  log_->setObjectName(QStringLiteral("calibration_log"));
  log_->setAccessibleName(tr("Output of the calibration game"));
  log_->setReadOnly(true);
  log_->setTabChangesFocus(true);
  log_->setMaximumBlockCount(2000);
  log_->setMaximumHeight(120);
  monitor_ = new SessionMonitor(context_);
  monitor_->setMaximumHeight(220);
  layout->addWidget(monitor_);
  layout->addWidget(log_);
  result_ = new QLabel;
  result_->setObjectName(QStringLiteral("calibration_result"));
  result_->setWordWrap(true);
  layout->addWidget(result_);
  chart_ = new QChartView;
  chart_->setObjectName(QStringLiteral("psychometric_chart"));
  chart_->setAccessibleName(tr("Answers and fitted psychometric curves"));
  chart_->setFocusPolicy(Qt::StrongFocus);
  chart_->setRenderHint(QPainter::Antialiasing);
  layout->addWidget(chart_, 1);

  connect(start_, &QPushButton::clicked, this,
          [this] { start(0, mode_choice_->currentData().toString()); });
  connect(monitor_, &SessionMonitor::output_line, this,
          [this](const QString& line) { log_->appendPlainText(line); });
  connect(monitor_, &SessionMonitor::finished, this, [this](bool ok) {
    start_->setEnabled(true);
    log_->appendPlainText(monitor_->status_text());
    show_latest_run();
    emit finished(ok);
  });
}

CalibrationPage::~CalibrationPage() = default;

void CalibrationPage::show_patient(std::int64_t patient_id) {
  patient_id_ = patient_id;
  auto patient = db::PatientRepository(*context_.database).get(context_.principal, patient_id);
  title_->setText(patient ? tr("Calibration of %1").arg(qs(patient.value().data.pseudonym))
                          : qs(patient.error()));
  if (!running())
    log_->clear();
  show_latest_run();
}

bool CalibrationPage::start(int trials, const QString& mode) {
  if (running() || patient_id_ == 0)
    return false;
  log_->clear();
  if (!monitor_->start(patient_id_, QStringLiteral("calibration"), mode, trials)) {
    log_->appendPlainText(monitor_->status_text());
    return false;
  }
  start_->setEnabled(false);
  return true;
}

bool CalibrationPage::running() const {
  return monitor_->running();
}

QString CalibrationPage::log_text() const {
  return log_->toPlainText();
}

QString CalibrationPage::result_text() const {
  return result_->text();
}

void CalibrationPage::show_latest_run() {
  QChart* chart = chart_->chart();
  chart->removeAllSeries();
  for (QAbstractAxis* axis : chart->axes())
    chart->removeAxis(axis);
  auto runs = db::StaircaseRunRepository(*context_.database)
                  .list_for_patient(context_.principal, patient_id_);
  if (!runs || runs.value().empty()) {
    result_->setText(runs ? tr("No calibration yet.") : qs(runs.error()));
    chart->setTitle(QString());
    return;
  }
  const db::StaircaseRun& run = runs.value().back();
  const auto [amplify, hinder] = fit_by_sign(run.data);
  result_->setText(tr("Calibrated %1. JND fitted on every answer:\n%2\n%3")
                       .arg(date_text(run.created_at_ms), jnd_line(tr("Amplification"), amplify),
                            jnd_line(tr("Hindrance"), hinder)));
  chart->setTitle(tr("Share of answers “I noticed a distortion”"));
  auto* x = new QValueAxis;
  x->setTitleText(tr("Distortion |gain| (dB)"));
  auto* y = new QValueAxis;
  y->setTitleText(tr("P(noticed)"));
  y->setRange(-0.05, 1.05);
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  double x_max = 1.0;
  for (const SignFit* s : {&amplify, &hinder})
    for (const calibration::LevelAnswer& a : s->answers)
      x_max = std::max(x_max, a.level_db);
  x_max *= 1.1;
  x->setRange(0.0, x_max);
  const QString names[] = {tr("Amplification"), tr("Hindrance")};
  const SignFit* fits[] = {&amplify, &hinder};
  for (int i = 0; i < 2; ++i) {
    auto* dots = new QScatterSeries;
    dots->setName(tr("%1 answers").arg(names[i]));
    dots->setMarkerSize(6.0);
    // Noticed at 1, unnoticed at 0; the two signs a little apart so both stay visible.
    for (const calibration::LevelAnswer& a : fits[i]->answers)
      dots->append(a.level_db,
                   (a.answer == calibration::Answer::no ? 1.0 : 0.0) + (i == 0 ? 0.015 : -0.015));
    chart->addSeries(dots);
    dots->attachAxis(x);
    dots->attachAxis(y);
    if (!fits[i]->fit)
      continue;
    auto* curve = new QLineSeries;
    curve->setName(tr("%1 fit").arg(names[i]));
    for (int k = 0; k <= kCurvePoints; ++k) {
      const double level = x_max * k / kCurvePoints;
      curve->append(level, fits[i]->fit->function.probability_no(level));
    }
    chart->addSeries(curve);
    curve->attachAxis(x);
    curve->attachAxis(y);
  }
}

}  // namespace egoreach::ui
