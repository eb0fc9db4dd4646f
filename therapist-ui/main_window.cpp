#include "main_window.h"

#include <QActionGroup>
#include <QInputDialog>
#include <QMenuBar>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTabWidget>

#include "admin/admin_page.h"
#include "calibration/calibration_page.h"
#include "common/display_text.h"
#include "common/game_process.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/sessions.h"
#include "kiosk/kiosk_page.h"
#include "login/idle_lock.h"
#include "login/lock_page.h"
#include "patients/patient_form.h"
#include "patients/patient_list_page.h"
#include "patients/patient_page.h"
#include "programs/program_page.h"
#include "progress/progress_page.h"
#include "questionnaires/questionnaires_page.h"
#include "sessions/session_page.h"
#include "settings/dashboard_settings.h"

namespace egoreach::ui {

MainWindow::MainWindow(DashboardContext context, db::PasswordCost cost, QWidget* parent)
    : QMainWindow(parent), context_(std::move(context)) {
  setWindowTitle(tr("EgoReach dashboard"));
  stack_ = new QStackedWidget;
  setCentralWidget(stack_);
  lock_ = new LockPage(*context_.database, cost);
  stack_->addWidget(lock_);
  if (context_.principal.is_staff()) {
    build_staff_pages(cost);
    build_menus();
    show_widget(patients_);
  } else {
    kiosk_ = new KioskPage(context_);
    stack_->addWidget(kiosk_);
    menuBar()->hide();
    show_widget(kiosk_);
  }
  statusBar()->showMessage(
      tr("Signed in as %1 (%2)")
          .arg(qs(context_.principal.username),
               role_text(std::string(db::role_name(context_.principal.role)))));
  idle_ = new IdleLock(DashboardSettings::load().idle_lock_minutes * 60 * 1000, this);
  connect(idle_, &IdleLock::idle, this, &MainWindow::lock);
  connect(lock_, &LockPage::unlocked, this, &MainWindow::unlock);
  connect(lock_, &LockPage::switch_user_requested, this, &MainWindow::sign_out_requested);
  resize(1100, 760);
}

MainWindow::~MainWindow() = default;

void MainWindow::build_staff_pages(db::PasswordCost cost) {
  patients_ = new PatientListPage(context_);
  patient_ = new PatientPage(context_);
  calibration_ = new CalibrationPage(context_);
  program_ = new ProgramPage(context_, GameProcess::list_games(context_.play_executable));
  progress_ = new ProgressPage(context_);
  session_ = new SessionPage(context_);
  questionnaires_ = new QuestionnairesPage(context_);
  for (QWidget* page : std::initializer_list<QWidget*>{patients_, patient_, calibration_, program_,
                                                       progress_, session_, questionnaires_})
    stack_->addWidget(page);
  if (context_.principal.role == db::Role::kAdministrator) {
    admin_ = new AdminPage(context_, cost);
    stack_->addWidget(admin_);
    connect(admin_, &AdminPage::restore_requested, this, &MainWindow::restore_requested);
  }
  connect(patients_, &PatientListPage::patient_opened, this, &MainWindow::open_patient);
  connect(patients_, &PatientListPage::new_patient_requested, this, &MainWindow::new_patient);
  connect(patient_, &PatientPage::edit_requested, this, &MainWindow::edit_patient);
  connect(patient_, &PatientPage::calibration_requested, this, [this](std::int64_t id) {
    calibration_->show_patient(id);
    show_widget(calibration_);
  });
  connect(calibration_, &CalibrationPage::finished, this, [this] {
    if (current_patient_ != 0)
      patient_->show_patient(current_patient_);
  });
  connect(patient_, &PatientPage::program_requested, this, [this](std::int64_t id) {
    program_->show_patient(id);
    show_widget(program_);
  });
  connect(patient_, &PatientPage::progress_requested, this, [this](std::int64_t id) {
    progress_->show_patient(id);
    show_widget(progress_);
  });
  connect(patient_, &PatientPage::questionnaires_requested, this, [this](std::int64_t id) {
    questionnaires_->show_patient(id);
    show_widget(questionnaires_);
  });
  connect(patient_, &PatientPage::session_opened, this, &MainWindow::open_session);
  connect(patient_, &PatientPage::archive_changed, this, [this] { patients_->reload(); });
  connect(progress_, &ProgressPage::session_opened, this, &MainWindow::open_session);
  connect(program_, &ProgramPage::saved, this,
          [this](std::int64_t id) { patient_->show_patient(id); });
}

void MainWindow::build_menus() {
  QMenu* file = menuBar()->addMenu(tr("&Dashboard"));
  QAction* lock_action = file->addAction(tr("&Lock the screen"), this, &MainWindow::lock);
  lock_action->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
  file->addAction(tr("&Sign out"), this, &MainWindow::sign_out_requested);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* patients = menuBar()->addMenu(tr("&Patients"));
  QAction* list = patients->addAction(tr("Patient &list"), this, [this] { show_page("patients"); });
  list->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_1));
  QAction* create = patients->addAction(tr("&New patient…"), this, &MainWindow::new_patient);
  create->setShortcut(QKeySequence::New);
  patients->addAction(tr("&Overview"), this, [this] { show_page("patient"); });
  patients->addAction(tr("&Calibration"), this, [this] { show_page("calibration"); });
  patients->addAction(tr("P&rogram"), this, [this] { show_page("program"); });
  patients->addAction(tr("Pro&gress"), this, [this] { show_page("progress"); });
  patients->addAction(tr("&Questionnaires and scales"), this,
                      [this] { show_page("questionnaires"); });

  if (admin_) {
    QMenu* admin = menuBar()->addMenu(tr("&Administration"));
    admin->addAction(tr("&Accounts, audit log and database"), this, [this] { show_page("admin"); });
  }

  QMenu* settings = menuBar()->addMenu(tr("&Settings"));
  QMenu* language = settings->addMenu(tr("&Language"));
  auto* languages = new QActionGroup(this);
  const QString chosen = DashboardSettings::load().language;
  QAction* system = language->addAction(tr("The system's language"));
  system->setCheckable(true);
  system->setChecked(chosen.isEmpty());
  system->setData(QString());
  languages->addAction(system);
  for (const auto& [code, name] : dashboard_languages()) {
    QAction* action = language->addAction(name);
    action->setCheckable(true);
    action->setChecked(chosen == code);
    action->setData(code);
    languages->addAction(action);
  }
  connect(languages, &QActionGroup::triggered, this, [this](QAction* action) {
    DashboardSettings s = DashboardSettings::load();
    s.language = action->data().toString();
    s.save();
    emit language_changed(s.language);
  });
  settings->addAction(tr("&Idle time before locking…"), this, [this] {
    DashboardSettings s = DashboardSettings::load();
    bool ok = false;
    const int minutes = QInputDialog::getInt(this, tr("Screen lock"),
                                             tr("Lock the screen after this many idle minutes "
                                                "(0: never):"),
                                             s.idle_lock_minutes, 0, 240, 1, &ok);
    if (!ok)
      return;
    s.idle_lock_minutes = minutes;
    s.save();
    idle_->set_timeout_ms(minutes * 60 * 1000);
  });
}

void MainWindow::show_widget(QWidget* page) {
  if (locked()) {
    before_lock_ = page;
    return;
  }
  stack_->setCurrentWidget(page);
}

bool MainWindow::show_page(const QString& name) {
  if (!context_.principal.is_staff())
    return false;
  if (name == QStringLiteral("patients")) {
    patients_->reload();
    show_widget(patients_);
    return true;
  }
  if (current_patient_ == 0) {
    const auto& list = db::PatientRepository(*context_.database).list(context_.principal);
    if (list && !list.value().empty())
      current_patient_ = list.value().front().id;
  }
  if (name == QStringLiteral("questionnaires")) {
    questionnaires_->show_patient(current_patient_);
    show_widget(questionnaires_);
    return true;
  }
  if (name == QStringLiteral("admin")) {
    if (!admin_)
      return false;
    admin_->reload();
    show_widget(admin_);
    return true;
  }
  if (current_patient_ == 0)
    return false;
  if (name == QStringLiteral("patient")) {
    open_patient(current_patient_);
    return true;
  }
  if (name == QStringLiteral("calibration")) {
    calibration_->show_patient(current_patient_);
    show_widget(calibration_);
    return true;
  }
  if (name == QStringLiteral("program")) {
    program_->show_patient(current_patient_);
    show_widget(program_);
    return true;
  }
  if (name == QStringLiteral("progress") || name == QStringLiteral("scores")) {
    progress_->show_patient(current_patient_);
    progress_->tabs()->setCurrentIndex(name == QStringLiteral("scores") ? 1 : 0);
    show_widget(progress_);
    return true;
  }
  if (name == QStringLiteral("session")) {
    auto sessions = db::SessionRepository(*context_.database)
                        .list_for_patient(context_.principal, current_patient_);
    if (!sessions || sessions.value().empty())
      return false;
    open_session(sessions.value().back().id);
    return true;
  }
  return false;
}

QString MainWindow::current_page() const {
  QWidget* page = locked() ? static_cast<QWidget*>(lock_) : stack_->currentWidget();
  if (page == patients_)
    return QStringLiteral("patients");
  if (page == patient_)
    return QStringLiteral("patient");
  if (page == calibration_)
    return QStringLiteral("calibration");
  if (page == program_)
    return QStringLiteral("program");
  if (page == progress_)
    return QStringLiteral("progress");
  if (page == session_)
    return QStringLiteral("session");
  if (page == questionnaires_)
    return QStringLiteral("questionnaires");
  if (page == admin_)
    return QStringLiteral("admin");
  if (page == kiosk_)
    return QStringLiteral("kiosk");
  return QStringLiteral("locked");
}

void MainWindow::open_patient(std::int64_t patient_id) {
  current_patient_ = patient_id;
  patient_->show_patient(patient_id);
  show_widget(patient_);
}

void MainWindow::open_session(std::int64_t session_id) {
  session_->show_session(session_id);
  show_widget(session_);
}

void MainWindow::new_patient() {
  PatientForm form(context_, std::nullopt, this);
  if (form.exec() == QDialog::Accepted && form.patient_id()) {
    patients_->reload();
    open_patient(*form.patient_id());
  }
}

void MainWindow::edit_patient(std::int64_t patient_id) {
  PatientForm form(context_, patient_id, this);
  if (form.exec() == QDialog::Accepted) {
    patients_->reload();
    open_patient(patient_id);
  }
}

void MainWindow::lock() {
  if (locked())
    return;
  before_lock_ = stack_->currentWidget();
  locked_ = true;
  lock_->lock_for(context_.principal);
  stack_->setCurrentWidget(lock_);
  // Nothing behind the lock may show: hide the pages, the menus and the status bar.
  for (int i = 0; i < stack_->count(); ++i) {
    if (stack_->widget(i) != lock_)
      stack_->widget(i)->setVisible(false);
  }
  menuBar()->setEnabled(false);
  menuBar()->setVisible(false);
  statusBar()->setVisible(false);
}

bool MainWindow::locked() const {
  return locked_;
}

void MainWindow::unlock() {
  if (!locked())
    return;
  locked_ = false;
  stack_->setCurrentWidget(before_lock_ ? before_lock_ : stack_->widget(1));
  menuBar()->setEnabled(true);
  menuBar()->setVisible(context_.principal.is_staff());
  statusBar()->setVisible(true);
}

}  // namespace egoreach::ui
