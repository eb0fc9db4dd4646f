#pragma once
// The dashboard's window. Staff see the patient list, a patient's overview, program,
// progress, session and questionnaires pages and, for administrators, the
// administration; a patient kiosk sees only its prescribed session and its questionnaires. The
// screen locks after the idle time of the settings, hiding every page behind the lock page.

#include <cstdint>

#include <QMainWindow>

#include "common/dashboard_context.h"
#include "egoreach/db/password_hasher.h"

class QStackedWidget;
class QActionGroup;

namespace egoreach::ui {

class AdminPage;
class CalibrationPage;
class IdleLock;
class KioskPage;
class LockPage;
class PatientListPage;
class PatientPage;
class ProgramPage;
class ProgressPage;
class QuestionnairesPage;
class SessionPage;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  MainWindow(DashboardContext context, db::PasswordCost cost, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Pages by name (SPEC section 8): patients, patient, calibration, program, progress,
  // scores (the progress page's score history), session, questionnaires, admin. A patient page
  // shows the current patient (the first one when none was opened); false when the page does not
  // exist for this user.
  bool show_page(const QString& name);
  QString current_page() const;
  void open_patient(std::int64_t patient_id);
  void open_session(std::int64_t session_id);

  void lock();
  bool locked() const;
  IdleLock* idle_lock() const { return idle_; }

  const DashboardContext& context() const { return context_; }
  PatientListPage* patient_list() const { return patients_; }
  PatientPage* patient_page() const { return patient_; }
  CalibrationPage* calibration_page() const { return calibration_; }
  ProgramPage* program_page() const { return program_; }
  ProgressPage* progress_page() const { return progress_; }
  SessionPage* session_page() const { return session_; }
  AdminPage* admin_page() const { return admin_; }
  KioskPage* kiosk_page() const { return kiosk_; }
  QuestionnairesPage* questionnaires_page() const { return questionnaires_; }
  LockPage* lock_page() const { return lock_; }

 signals:
  void sign_out_requested();
  // An administrator confirmed restoring the backup at `path` over the open database.
  void restore_requested(const QString& path);
  void language_changed(const QString& code);

 private:
  void build_staff_pages(db::PasswordCost cost);
  void build_menus();
  void show_widget(QWidget* page);
  void new_patient();
  void edit_patient(std::int64_t patient_id);
  void unlock();

  DashboardContext context_;
  QStackedWidget* stack_ = nullptr;
  QWidget* before_lock_ = nullptr;
  PatientListPage* patients_ = nullptr;
  PatientPage* patient_ = nullptr;
  CalibrationPage* calibration_ = nullptr;
  ProgramPage* program_ = nullptr;
  ProgressPage* progress_ = nullptr;
  SessionPage* session_ = nullptr;
  QuestionnairesPage* questionnaires_ = nullptr;
  AdminPage* admin_ = nullptr;
  KioskPage* kiosk_ = nullptr;
  LockPage* lock_ = nullptr;
  IdleLock* idle_ = nullptr;
  std::int64_t current_patient_ = 0;
  bool locked_ = false;
};

}  // namespace egoreach::ui
