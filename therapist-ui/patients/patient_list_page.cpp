#include "patients/patient_list_page.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

#include "common/display_text.h"
#include "patients/patient_filter_model.h"
#include "patients/patient_list_model.h"

namespace egoreach::ui {

PatientListPage::PatientListPage(const DashboardContext& context, QWidget* parent)
    : QWidget(parent), context_(context) {
  auto* layout = new QVBoxLayout(this);
  auto* bar = new QHBoxLayout;
  auto* search_label = new QLabel(tr("&Search:"));
  search_ = new QLineEdit;
  search_->setObjectName(QStringLiteral("patient_search"));
  search_->setPlaceholderText(tr("Pseudonym"));
  search_->setAccessibleName(tr("Search patients by pseudonym"));
  search_->setClearButtonEnabled(true);
  search_label->setBuddy(search_);
  scope_ = new QComboBox;
  scope_->setObjectName(QStringLiteral("patient_scope"));
  scope_->setAccessibleName(tr("Which patients to list"));
  scope_->addItem(tr("Patients in care"), static_cast<int>(db::PatientListScope::kActive));
  scope_->addItem(tr("Archived patients"), static_cast<int>(db::PatientListScope::kArchived));
  scope_->addItem(tr("All patients"), static_cast<int>(db::PatientListScope::kAll));
  auto* new_button = new QPushButton(tr("&New patient…"));
  new_button->setObjectName(QStringLiteral("new_patient"));
  auto* open_button = new QPushButton(tr("&Open"));
  bar->addWidget(search_label);
  bar->addWidget(search_, 1);
  bar->addWidget(scope_);
  bar->addWidget(open_button);
  bar->addWidget(new_button);
  layout->addLayout(bar);

  model_ = new PatientListModel(this);
  filter_ = new PatientFilterModel(this);
  filter_->setSourceModel(model_);
  table_ = new QTableView;
  table_->setObjectName(QStringLiteral("patient_table"));
  table_->setAccessibleName(tr("Patients"));
  table_->setModel(filter_);
  table_->setTabKeyNavigation(false);  // Tab leaves the table; arrows move inside
  table_->setSortingEnabled(true);
  table_->sortByColumn(PatientListModel::kPseudonym, Qt::AscendingOrder);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  // Fixed row heights and section sizes: no per-row measurement with 10,000 patients.
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setColumnWidth(PatientListModel::kPseudonym, 220);
  table_->setColumnWidth(PatientListModel::kAffectedSide, 140);
  table_->setColumnWidth(PatientListModel::kSessions, 100);
  layout->addWidget(table_, 1);
  problem_ = new QLabel;
  problem_->setWordWrap(true);
  layout->addWidget(problem_);

  connect(search_, &QLineEdit::textChanged, filter_, &PatientFilterModel::set_search);
  connect(scope_, &QComboBox::currentIndexChanged, this, &PatientListPage::reload);
  connect(table_, &QTableView::activated, this, &PatientListPage::open_current);
  connect(open_button, &QPushButton::clicked, this, &PatientListPage::open_current);
  connect(new_button, &QPushButton::clicked, this, &PatientListPage::new_patient_requested);
  reload();
}

void PatientListPage::reload() {
  const auto scope = static_cast<db::PatientListScope>(scope_->currentData().toInt());
  auto patients = db::PatientRepository(*context_.database).list(context_.principal, scope);
  if (!patients) {
    problem_->setText(qs(patients.error()));
    model_->set_patients({});
    return;
  }
  problem_->clear();
  model_->set_patients(std::move(patients.value()));
}

void PatientListPage::set_search(const QString& text) {
  search_->setText(text);
}

void PatientListPage::set_scope(db::PatientListScope scope) {
  scope_->setCurrentIndex(std::max(0, scope_->findData(static_cast<int>(scope))));
}

void PatientListPage::open_current() {
  const QModelIndex current = table_->currentIndex();
  if (!current.isValid())
    return;
  emit patient_opened(current.data(PatientListModel::kIdRole).toLongLong());
}

}  // namespace egoreach::ui
