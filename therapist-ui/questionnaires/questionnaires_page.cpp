#include "questionnaires/questionnaires_page.h"

#include <algorithm>

#include <QComboBox>
#include <QDateTime>
#include <QDateTimeEdit>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QStackedWidget>
#include <QStandardItemModel>
#include <QTableView>
#include <QVBoxLayout>

#include "common/display_text.h"
#include "common/labels.h"
#include "egoreach/db/assessments.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/questionnaires.h"
#include "questionnaires/clinic_catalogue.h"
#include "questionnaires/instrument_form.h"
#include "questionnaires/score_names.h"

namespace egoreach::ui {

namespace {

// "a=1;b=2": the answers entered, credited items left out (they were not tested).
std::string item_list(const instruments::Answers& answers) {
  std::string out;
  for (const auto& [item, value] : answers)
    out += (out.empty() ? "" : ";") + item + "=" + std::to_string(static_cast<int>(value));
  return out;
}

QString scores_text(const std::map<std::string, double>& scores) {
  QStringList parts;
  for (const auto& [id, value] : scores)
    parts << score_name(id) + QStringLiteral(" ") + QLocale().toString(value, 'g', 4);
  return parts.join(QStringLiteral(", "));
}

}  // namespace

QuestionnairesPage::QuestionnairesPage(const DashboardContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
  auto* layout = new QVBoxLayout(this);
  title_ = page_title();
  layout->addWidget(title_);
  stack_ = new QStackedWidget;
  layout->addWidget(stack_, 1);
  problem_ = error_label();
  problem_->setObjectName(QStringLiteral("questionnaires_problem"));
  layout->addWidget(problem_);

  auto* list = new QWidget;
  auto* list_layout = new QVBoxLayout(list);
  list_layout->setContentsMargins(0, 0, 0, 0);
  auto* choose = new QHBoxLayout;
  instrument_ = new QComboBox;
  instrument_->setAccessibleName(tr("Instrument"));
  instrument_->setObjectName(QStringLiteral("instrument_choice"));
  enter_ = new QPushButton(tr("&Enter…"));
  enter_->setObjectName(QStringLiteral("enter_instrument"));
  auto* caption = new QLabel(tr("&Instrument:"));
  caption->setBuddy(instrument_);
  choose->addWidget(caption);
  choose->addWidget(instrument_, 1);
  choose->addWidget(enter_);
  list_layout->addLayout(choose);
  model_ = new QStandardItemModel(0, 4, this);
  model_->setHorizontalHeaderLabels({tr("Date"), tr("Instrument"), tr("Side"), tr("Scores")});
  view_ = new QTableView;
  view_->setModel(model_);
  view_->setAccessibleName(tr("Recorded questionnaires and scales"));
  view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  view_->horizontalHeader()->setStretchLastSection(true);
  view_->verticalHeader()->hide();
  list_layout->addWidget(view_, 1);
  stack_->addWidget(list);

  entry_ = new QWidget;
  auto* entry_layout = new QVBoxLayout(entry_);
  entry_layout->setContentsMargins(0, 0, 0, 0);
  auto* facts = new QFormLayout;
  date_ = new QDateTimeEdit;
  date_->setCalendarPopup(true);
  date_->setAccessibleName(tr("Date"));
  facts->addRow(tr("&Date:"), date_);
  side_ = new QComboBox;
  side_->addItem(side_text("left"), QStringLiteral("left"));
  side_->addItem(side_text("right"), QStringLiteral("right"));
  side_->setAccessibleName(tr("Side tested"));
  side_caption_ = new QLabel(tr("Side &tested:"));
  side_caption_->setBuddy(side_);
  facts->addRow(side_caption_, side_);
  assessor_ = new QLabel;
  facts->addRow(tr("Assessor:"), assessor_);
  entry_layout->addLayout(facts);
  form_slot_ = new QWidget;
  auto* slot_layout = new QVBoxLayout(form_slot_);
  slot_layout->setContentsMargins(0, 0, 0, 0);
  entry_layout->addWidget(form_slot_, 1);
  auto* buttons = new QHBoxLayout;
  buttons->addStretch();
  auto* cancel_button = new QPushButton(tr("&Cancel"));
  auto* save_button = new QPushButton(tr("&Save"));
  save_button->setObjectName(QStringLiteral("save_instrument"));
  buttons->addWidget(cancel_button);
  buttons->addWidget(save_button);
  entry_layout->addLayout(buttons);
  stack_->addWidget(entry_);

  if (auto loaded = clinic_catalogue(context_)) {
    catalogue_ = std::move(loaded).value();
  } else {
    problem_->setText(qs(loaded.error()));
  }
  const std::string language = instrument_language().toStdString();
  for (const instruments::Instrument& in : catalogue_.all()) {
    if (in.id == "detection")  // answered in the game, trial by trial
      continue;
    instrument_->addItem(qs(in.text(language, "title")), qs(in.id));
  }
  connect(enter_, &QPushButton::clicked, this,
          [this] { begin_entry(instrument_->currentData().toString().toStdString()); });
  connect(save_button, &QPushButton::clicked, this, [this] { save(); });
  connect(cancel_button, &QPushButton::clicked, this, [this] { cancel(); });
}

QuestionnairesPage::~QuestionnairesPage() = default;

void QuestionnairesPage::show_patient(std::int64_t patient_id) {
  patient_id_ = patient_id;
  cancel();
  auto patient = db::PatientRepository(*context_.database).get(context_.principal, patient_id);
  affected_side_ = patient ? patient.value().data.affected_side : std::string();
  title_->setText(
      patient ? tr("Questionnaires and scales of %1").arg(qs(patient.value().data.pseudonym))
              : QString());
  enter_->setEnabled(patient.ok());
  reload();
}

void QuestionnairesPage::reload() {
  model_->removeRows(0, model_->rowCount());
  if (patient_id_ == 0)
    return;
  const std::string language = instrument_language().toStdString();
  const auto title = [&](const std::string& id) {
    const instruments::Instrument* in = catalogue_.find(id);
    return in ? qs(in->text(language, "title")) : qs(id);
  };
  struct Row {
    std::int64_t at_ms;
    QList<QStandardItem*> cells;
  };
  std::vector<Row> rows;
  auto responses = db::QuestionnaireRepository(*context_.database)
                       .list_for_patient(context_.principal, patient_id_);
  auto assessments = db::AssessmentRepository(*context_.database)
                         .list_for_patient(context_.principal, patient_id_);
  if (!responses || !assessments) {
    problem_->setText(qs(!responses ? responses.error() : assessments.error()));
    return;
  }
  for (const db::QuestionnaireResponse& r : responses.value()) {
    rows.push_back({r.answered_at_ms,
                    {new QStandardItem(date_text(r.answered_at_ms)),
                     new QStandardItem(title(r.data.instrument)), new QStandardItem(QString()),
                     new QStandardItem(scores_text(r.data.scores))}});
  }
  for (const db::Assessment& a : assessments.value()) {
    rows.push_back(
        {a.assessed_at_ms,
         {new QStandardItem(date_text(a.assessed_at_ms)),
          new QStandardItem(title(a.data.instrument)), new QStandardItem(side_text(a.data.side)),
          new QStandardItem(QLocale().toString(a.data.score, 'g', 4))}});
  }
  // Newest first: the entry just made is on top.
  std::stable_sort(rows.begin(), rows.end(),
                   [](const Row& x, const Row& y) { return x.at_ms > y.at_ms; });
  for (Row& row : rows)
    model_->appendRow(row.cells);
  view_->resizeColumnsToContents();
}

int QuestionnairesPage::recorded_count() const {
  return model_->rowCount();
}

bool QuestionnairesPage::begin_entry(const std::string& instrument) {
  const instruments::Instrument* in = catalogue_.find(instrument);
  if (in == nullptr || patient_id_ == 0)
    return false;
  delete form_;
  form_ = new InstrumentForm(*in, instrument_language());
  form_slot_->layout()->addWidget(form_);
  const bool scale = in->kind == instruments::InstrumentKind::clinical_scale;
  // Box and Block tests both hands, each its own row; the other scales one side.
  const bool one_side = scale && db::assessment_score_id(*in, "left") == "total";
  side_->setVisible(one_side);
  side_caption_->setVisible(one_side);
  const int affected = side_->findData(qs(affected_side_));
  side_->setCurrentIndex(affected >= 0 ? affected : 0);
  date_->setDateTime(QDateTime::currentDateTime());
  assessor_->setText(qs(context_.principal.username));
  problem_->clear();
  stack_->setCurrentWidget(entry_);
  form_->setFocus();
  return true;
}

void QuestionnairesPage::cancel() {
  delete form_;
  form_ = nullptr;
  problem_->clear();
  stack_->setCurrentIndex(0);
}

QString QuestionnairesPage::problem_text() const {
  return problem_->text();
}

bool QuestionnairesPage::save() {
  if (form_ == nullptr)
    return false;
  auto scored = form_->check();
  if (!scored) {
    problem_->setText(qs(scored.error()));
    return false;
  }
  const instruments::Instrument& in = form_->instrument();
  const std::int64_t at_ms = date_->dateTime().toMSecsSinceEpoch();
  const db::Database& database = *context_.database;
  Result<std::int64_t> stored = make_error("nothing stored");
  if (in.kind == instruments::InstrumentKind::clinical_scale) {
    // One row per side the scale scores: Box and Block both hands (both scored by the
    // form's check above before either is written), the others the side chosen.
    std::vector<db::AssessmentData> rows;
    const bool per_hand = db::assessment_score_id(in, "left") == "left";
    for (const std::string& side :
         per_hand ? std::vector<std::string>{"left", "right"}
                  : std::vector<std::string>{side_->currentData().toString().toStdString()}) {
      db::AssessmentData a;
      a.patient_id = patient_id_;
      a.instrument = in.id;
      a.instrument_version = in.version;
      a.side = side;
      const std::string score_id = db::assessment_score_id(in, side);
      instruments::Answers counted;
      for (const auto& [item, value] : form_->answers()) {
        if (!per_hand || item == "blocks_" + side)
          counted[item] = value;
      }
      a.items = item_list(counted);
      for (const instruments::NamedScore& s : scored.value().scores) {
        if (s.id == score_id)
          a.score = s.value;
      }
      rows.push_back(a);
    }
    for (const db::AssessmentData& a : rows) {
      stored = db::AssessmentRepository(database).create(context_.principal, a, at_ms);
      if (!stored)
        break;
    }
  } else {
    db::QuestionnaireResponseData r;
    r.patient_id = patient_id_;
    r.instrument = in.id;
    r.instrument_version = in.version;
    r.answers = form_->answers();
    stored = db::QuestionnaireRepository(database).create(context_.principal, r, at_ms);
  }
  if (!stored) {
    problem_->setText(qs(stored.error()));
    return false;
  }
  cancel();
  reload();
  emit recorded(patient_id_);
  return true;
}

}  // namespace egoreach::ui
