#include "patients/patient_page.h"

#include <algorithm>

#include <QComboBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QStandardItemModel>
#include <QTableView>
#include <QVBoxLayout>

#include "common/display_text.h"
#include "common/labels.h"
#include "egoreach/db/calibrations.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/program_gain.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"
#include "report/export_dialog.h"
#include "sessions/session_monitor.h"

namespace egoreach::ui {

namespace {

constexpr int kLastSessions = 10;
constexpr int kSessionIdRole = Qt::UserRole + 1;

QLabel* wrapping_label() {
  auto* label = new QLabel;
  label->setWordWrap(true);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse | Qt::TextSelectableByKeyboard);
  return label;
}

// Why the policy chose the gain, in the therapist's language.
QString explain(const db::ProgramData& program, const calibration::GainInputs& inputs,
                const calibration::GainDecision& decision) {
  QString why;
  if (program.gain_policy == "below_jnd") {
    why = PatientPage::tr("80 % of the amplification JND (%1) gives %2.")
              .arg(gain_text(inputs.amplification_jnd_db.value_or(0.0)),
                   gain_text(decision.proposed_gain_db));
  } else if (program.gain_policy == "progressive") {
    if (inputs.history.empty()) {
      why = PatientPage::tr("Performance-based: the first session starts at %1.")
                .arg(gain_text(decision.proposed_gain_db));
    } else {
      const calibration::SessionOutcome& last = inputs.history.back();
      why = PatientPage::tr(
                "Performance-based: after %1 successes in %2 trials at %3, the "
                "policy proposes %4.")
                .arg(last.successes)
                .arg(last.trials)
                .arg(gain_text(last.gain_db), gain_text(decision.proposed_gain_db));
    }
  } else {
    why =
        PatientPage::tr("The program's fixed gain: %1.").arg(gain_text(decision.proposed_gain_db));
  }
  if (decision.limited) {
    const calibration::SafetyLimits limits = db::program_safety_limits(program);
    why += QLatin1Char(' ') +
           PatientPage::tr(
               "The safety limits (%1 to %2, at most %3 of change from the last "
               "session) bring it to %4.")
               .arg(gain_text(-limits.max_hindrance_db), gain_text(limits.max_amplification_db),
                    QLocale().toString(limits.max_change_db, 'f', 1) + QStringLiteral(" dB"),
                    gain_text(decision.gain_db));
  }
  return why;
}

QGroupBox* group(const QString& title, QLabel* content) {
  auto* box = new QGroupBox(title);
  auto* layout = new QVBoxLayout(box);
  layout->addWidget(content);
  return box;
}

}  // namespace

PatientPage::PatientPage(const DashboardContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
  auto* layout = new QVBoxLayout(this);
  auto* head = new QHBoxLayout;
  title_ = page_title(1.5);
  head->addWidget(title_, 1);
  auto* edit = new QPushButton(tr("&Edit…"));
  auto* calibration = new QPushButton(tr("&Calibration…"));
  calibration->setObjectName(QStringLiteral("open_calibration"));
  auto* program = new QPushButton(tr("P&rogram…"));
  program->setObjectName(QStringLiteral("open_program"));
  auto* progress = new QPushButton(tr("Pro&gress"));
  progress->setObjectName(QStringLiteral("open_progress"));
  head->addWidget(edit);
  head->addWidget(calibration);
  head->addWidget(program);
  head->addWidget(progress);
  auto* scales = new QPushButton(tr("&Questionnaires and scales…"));
  scales->setObjectName(QStringLiteral("open_questionnaires"));
  head->addWidget(scales);
  // Exports are staff only (the data layer refuses the kiosk too).
  auto* export_button = new QPushButton(tr("E&xport…"));
  export_button->setObjectName(QStringLiteral("open_export"));
  export_button->setVisible(context_.principal.is_staff());
  head->addWidget(export_button);
  archive_ = new QPushButton;
  archive_->setObjectName(QStringLiteral("archive_patient"));
  head->addWidget(archive_);
  layout->addLayout(head);
  details_ = wrapping_label();
  layout->addWidget(details_);
  body_ = wrapping_label();
  body_->setObjectName(QStringLiteral("patient_body"));
  layout->addWidget(body_);

  auto* columns = new QHBoxLayout;
  program_ = wrapping_label();
  jnd_ = wrapping_label();
  jnd_->setObjectName(QStringLiteral("jnd"));
  columns->addWidget(group(tr("Active program"), program_), 1);
  columns->addWidget(group(tr("Detection threshold (JND)"), jnd_), 1);
  layout->addLayout(columns);

  auto* gain_box = new QGroupBox(tr("Next session's gain"));
  auto* gain_layout = new QVBoxLayout(gain_box);
  gain_ = wrapping_label();
  gain_->setObjectName(QStringLiteral("next_gain"));
  QFont bold = gain_->font();
  bold.setBold(true);
  gain_->setFont(bold);
  gain_reason_ = wrapping_label();
  gain_layout->addWidget(gain_);
  gain_layout->addWidget(gain_reason_);
  layout->addWidget(gain_box);

  layout->addWidget(new QLabel(tr("Last sessions")));
  sessions_ = new QStandardItemModel(this);
  sessions_view_ = new QTableView;
  sessions_view_->setObjectName(QStringLiteral("last_sessions"));
  sessions_view_->setAccessibleName(tr("Last sessions"));
  sessions_view_->setModel(sessions_);
  sessions_view_->setTabKeyNavigation(false);
  sessions_view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  sessions_view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  sessions_view_->verticalHeader()->hide();
  sessions_view_->horizontalHeader()->setStretchLastSection(true);
  layout->addWidget(sessions_view_, 1);
  problem_ = wrapping_label();
  layout->addWidget(problem_);

  auto* session_box = new QGroupBox(tr("Session"));
  auto* session_layout = new QVBoxLayout(session_box);
  auto* launch = new QHBoxLayout;
  game_choice_ = new QComboBox;
  game_choice_->setObjectName(QStringLiteral("session_game"));
  game_choice_->setAccessibleName(tr("Game of the session"));
  mode_choice_ = new QComboBox;
  mode_choice_->setObjectName(QStringLiteral("session_mode"));
  mode_choice_->setAccessibleName(tr("Where the session is played"));
  add_mode_choices(mode_choice_);
  start_ = new QPushButton(tr("&Start the session"));
  start_->setObjectName(QStringLiteral("start_session"));
  launch->addWidget(game_choice_, 1);
  launch->addWidget(mode_choice_, 1);
  launch->addWidget(start_);
  session_layout->addLayout(launch);
  monitor_ = new SessionMonitor(context_);
  session_layout->addWidget(monitor_, 1);
  layout->addWidget(session_box, 1);
  connect(start_, &QPushButton::clicked, this, [this] {
    (void)start_session(game_choice_->currentText(), mode_choice_->currentData().toString());
  });
  connect(monitor_, &SessionMonitor::finished, this, [this] {
    start_->setEnabled(game_choice_->count() > 0);
    show_patient(patient_id_);  // the session in the list, the next session's gain
  });

  connect(edit, &QPushButton::clicked, this, [this] { emit edit_requested(patient_id_); });
  connect(calibration, &QPushButton::clicked, this,
          [this] { emit calibration_requested(patient_id_); });
  connect(program, &QPushButton::clicked, this, [this] { emit program_requested(patient_id_); });
  connect(progress, &QPushButton::clicked, this, [this] { emit progress_requested(patient_id_); });
  connect(scales, &QPushButton::clicked, this,
          [this] { emit questionnaires_requested(patient_id_); });
  connect(export_button, &QPushButton::clicked, this, [this] {
    ExportDialog dialog(context_, patient_id_, this);
    dialog.exec();
  });
  connect(archive_, &QPushButton::clicked, this, [this] { toggle_archived(); });
  connect(sessions_view_, &QTableView::activated, this, [this](const QModelIndex& index) {
    emit session_opened(sessions_->index(index.row(), 0).data(kSessionIdRole).toLongLong());
  });
}

bool PatientPage::start_session(const QString& game, const QString& mode) {
  if (patient_id_ == 0 || game.isEmpty() || !monitor_->start(patient_id_, game, mode))
    return false;
  start_->setEnabled(false);
  return true;
}

QString PatientPage::next_gain_text() const {
  return gain_->text();
}

QString PatientPage::jnd_text() const {
  return jnd_->text();
}

QString PatientPage::body_text() const {
  return body_->text();
}

bool PatientPage::toggle_archived(bool confirm) {
  const bool archive = !archived_;
  if (confirm) {
    const QString question =
        archive ? tr("Archive %1? The record is kept and exported, but the patient leaves the "
                     "list and gets no new program or session until restored.")
                      .arg(title_->text())
                : tr("Restore %1 to the patients in care?").arg(title_->text());
    if (QMessageBox::question(this, archive ? tr("Archive the patient") : tr("Restore the patient"),
                              question) != QMessageBox::Yes)
      return false;
  }
  if (Status s = db::PatientRepository(*context_.database)
                     .set_archived(context_.principal, patient_id_, archive);
      !s) {
    problem_->setText(qs(s.error()));
    return false;
  }
  show_patient(patient_id_);
  emit archive_changed(patient_id_);
  return true;
}

void PatientPage::show_patient(std::int64_t patient_id) {
  patient_id_ = patient_id;
  const db::Database& database = *context_.database;
  const db::Principal& who = context_.principal;
  problem_->clear();
  auto patient = db::PatientRepository(database).get(who, patient_id);
  if (!patient) {
    title_->clear();
    problem_->setText(qs(patient.error()));
    return;
  }
  const db::PatientData& p = patient.value().data;
  title_->setText(qs(p.pseudonym));
  archived_ = patient.value().archived_at_ms.has_value();
  archive_->setText(archived_ ? tr("Res&tore") : tr("&Archive…"));
  if (archived_)
    problem_->setText(tr("Archived on %1: no new program or session until restored.")
                          .arg(date_text(*patient.value().archived_at_ms)));
  QStringList facts;
  if (p.birth_year)
    facts << tr("born %1").arg(*p.birth_year);
  facts << sex_text(p.sex) << handedness_text(p.handedness)
        << tr("affected side: %1").arg(side_text(p.affected_side));
  if (p.height_m)
    facts << tr("height %1 m").arg(QLocale().toString(*p.height_m, 'f', 2));
  details_->setText(facts.join(QStringLiteral(" · ")));
  if (const auto body = db::measured_body(p)) {
    const QString how = p.body_source == "tape"
                            ? tr("measured with a tape")
                            : tr("read from the calibration recording %1")
                                  .arg(qs(p.body_calibration_file.value_or("")));
    body_->setText(tr("Body in the games: %1 (height %2 m, shoulder width %3 m, upper arm %4 m, "
                      "forearm %5 m).")
                       .arg(how, QLocale().toString(body->stature_m, 'f', 2),
                            QLocale().toString(body->shoulder_width_m, 'f', 3),
                            QLocale().toString(body->upper_arm_m, 'f', 3),
                            QLocale().toString(body->forearm_m, 'f', 3)));
  } else if (p.height_m) {
    body_->setText(tr("Body in the games: the default body of a %1 m height (not measured).")
                       .arg(QLocale().toString(*p.height_m, 'f', 2)));
  } else {
    body_->setText(tr("Body in the games: the default body of a %1 m height (neither height nor "
                      "body measured).")
                       .arg(QLocale().toString(1.70, 'f', 2)));
  }

  auto program = db::ProgramRepository(database).active_for_patient(who, patient_id);
  std::optional<db::ProgramData> active;
  game_choice_->clear();
  if (program && program.value()) {
    active = program.value()->data;
    QStringList games;
    for (const std::string& g : active->games)
      games << qs(g);
    game_choice_->addItems(games);
    program_->setText(tr("%1\nGames: %2\n%3 sessions a week, %4 trials each\nPolicy: %5\n"
                         "Safety limits: %6 to %7")
                          .arg(qs(active->name), games.join(QStringLiteral(", ")))
                          .arg(active->sessions_per_week)
                          .arg(active->trials_per_session)
                          .arg(policy_text(active->gain_policy), gain_text(active->min_gain_db),
                               gain_text(active->max_gain_db)) +
                      QLatin1Char('\n') +
                      (active->distortion == "uniform"
                           ? tr("Distortion: %1").arg(distortion_text(active->distortion))
                           : tr("Distortion: %1, strength %2, action range %3 m")
                                 .arg(distortion_text(active->distortion),
                                      QLocale().toString(active->strength, 'f', 3),
                                      QLocale().toString(active->action_range_m, 'f', 2))));
  } else {
    program_->setText(tr("No program prescribed."));
  }
  start_->setEnabled(game_choice_->count() > 0 && !monitor_->running());

  auto calibration = db::CalibrationRepository(database).latest(who, patient_id);
  if (calibration && calibration.value() && calibration.value()->data.jnd_db) {
    const db::CalibrationData& c = calibration.value()->data;
    QString amplification = gain_text(*c.jnd_db);
    if (c.jnd_censoring == calibration::Censoring::below)
      amplification = tr("below %1 (noticed at every level presented)").arg(amplification);
    else if (c.jnd_censoring == calibration::Censoring::above)
      amplification = tr("above %1 (unnoticed at every level presented)").arg(amplification);
    jnd_->setText(tr("Amplification: %1\nHindrance: not measured\nCalibrated %2")
                      .arg(amplification, date_text(calibration.value()->created_at_ms)));
  } else {
    jnd_->setText(tr("Not calibrated yet."));
  }

  const db::ProgramData plan = active.value_or(db::ProgramData{});
  auto inputs = db::load_gain_inputs(database, who, patient_id);
  if (!inputs) {
    gain_->setText(tr("Unknown"));
    gain_reason_->setText(qs(inputs.error()));
  } else {
    auto decision = calibration::decide_session_gain(
        db::program_gain_policy(plan), db::program_safety_limits(plan), inputs.value());
    if (decision) {
      gain_->setText(gain_text(decision.value().gain_db));
      gain_reason_->setText(explain(plan, inputs.value(), decision.value()));
    } else {
      gain_->setText(tr("No gain can be chosen yet"));
      gain_reason_->setText(qs(decision.error()));
    }
  }

  sessions_->clear();
  sessions_->setHorizontalHeaderLabels(
      {tr("Started"), tr("Game"), tr("Status"), tr("Trials"), tr("Success"), tr("Mean gain")});
  auto sessions = db::SessionRepository(database).list_for_patient(who, patient_id);
  auto progress = db::TrialRepository(database).progress(who, patient_id);
  if (!sessions || !progress) {
    problem_->setText(qs(!sessions ? sessions.error() : progress.error()));
    return;
  }
  std::vector<db::Session> last = sessions.value();
  std::sort(last.begin(), last.end(), [](const db::Session& a, const db::Session& b) {
    return a.started_at_ms > b.started_at_ms;
  });
  if (last.size() > kLastSessions)
    last.resize(kLastSessions);
  for (const db::Session& s : last) {
    const auto found =
        std::find_if(progress.value().begin(), progress.value().end(),
                     [&](const db::SessionProgress& sp) { return sp.session_id == s.id; });
    QList<QStandardItem*> row{
        new QStandardItem(date_text(s.started_at_ms)), new QStandardItem(qs(s.game)),
        new QStandardItem(status_text(std::string(db::session_status_name(s.status))))};
    if (found != progress.value().end()) {
      row << new QStandardItem(QString::number(found->trial_count))
          << new QStandardItem(QLocale().toString(100.0 * found->success_rate, 'f', 0) +
                               QStringLiteral(" %"))
          << new QStandardItem(found->mean_gain_db ? gain_text(*found->mean_gain_db)
                                                   : QStringLiteral("–"));
    } else {
      row << new QStandardItem(QStringLiteral("0")) << new QStandardItem(QStringLiteral("–"))
          << new QStandardItem(QStringLiteral("–"));
    }
    row.front()->setData(QVariant::fromValue<qlonglong>(s.id), kSessionIdRole);
    sessions_->appendRow(row);
  }
}

}  // namespace egoreach::ui
