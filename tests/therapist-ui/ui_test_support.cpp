#include "ui_test_support.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QFile>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QSettings>
#include <QTabWidget>
#include <QtTest>

#include "egoreach/db/accounts.h"
#include "egoreach/db/demo_clinic.h"
#include "egoreach/db/patients.h"
#include "report/report_layout.h"

namespace egoreach::ui::testing {

namespace {

db::Principal sign_in(db::AccountRepository& accounts, const char* user, const char* password) {
  auto who = accounts.authenticate(user, password);
  if (!who)
    qFatal("sign in %s: %s", user, who.error().c_str());
  return who.value();
}

}  // namespace

TestClinic::TestClinic() {
  auto opened = db::Database::open(
      db::DatabaseLocation::sqlite((dir_.path() + QStringLiteral("/clinic.sqlite")).toStdString()));
  if (!opened)
    qFatal("open: %s", opened.error().c_str());
  database_.emplace(std::move(opened.value()));
  const db::Principal op = db::Principal::local_operator();
  db::AccountRepository accounts(*database_, cost());
  db::PatientData p;
  p.pseudonym = "PT-0001";
  p.handedness = "right";
  p.affected_side = "left";
  p.height_m = 1.70;
  auto patient = db::PatientRepository(*database_).create(op, p);
  if (!patient)
    qFatal("patient: %s", patient.error().c_str());
  patient_id = patient.value();
  for (const auto& account :
       {db::NewAccount{"admin", "Ada Admin", db::Role::kAdministrator, kAdminPassword, {}},
        db::NewAccount{"thera", "Theo Therapist", db::Role::kTherapist, kTherapistPassword, {}},
        db::NewAccount{"kiosk1", "Kiosk of PT-0001", db::Role::kPatientKiosk, kKioskPassword,
                       patient_id}}) {
    if (auto id = accounts.create(op, account); !id)
      qFatal("account: %s", id.error().c_str());
  }
  admin = sign_in(accounts, "admin", kAdminPassword);
  therapist = sign_in(accounts, "thera", kTherapistPassword);
  kiosk = sign_in(accounts, "kiosk1", kKioskPassword);
}

QString TestClinic::path() const {
  return dir_.path() + QStringLiteral("/clinic.sqlite");
}

DashboardContext TestClinic::context(const db::Principal& who) const {
  return {&*database_, who, play_executable()};
}

void use_private_settings(const QString& folder) {
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, folder);
  qputenv("PGPASSFILE", (folder + QStringLiteral("/pgpass")).toLocal8Bit());
}

QString settings_file_text() {
  QSettings store(QStringLiteral("EgoReach"), QStringLiteral("dashboard"));
  store.sync();
  QFile file(store.fileName());
  return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

QString play_executable() {
  return QStringLiteral(EGOREACH_BIN_DIR "/egoreach-play");
}

QStringList visible_texts(QWidget* root) {
  QStringList texts;
  if (!root->isVisible())
    return texts;
  texts << root->windowTitle();
  for (QWidget* w : root->findChildren<QWidget*>()) {
    if (!w->isVisibleTo(root) || !w->isVisible())
      continue;
    if (auto* label = qobject_cast<QLabel*>(w))
      texts << label->text();
    else if (auto* button = qobject_cast<QAbstractButton*>(w))
      texts << button->text();
    else if (auto* edit = qobject_cast<QLineEdit*>(w))
      texts << edit->text() << edit->placeholderText();
    else if (auto* group = qobject_cast<QGroupBox*>(w))
      texts << group->title();
    else if (auto* tabs = qobject_cast<QTabWidget*>(w)) {
      for (int i = 0; i < tabs->count(); ++i)
        texts << tabs->tabText(i);
    } else if (auto* view = qobject_cast<QAbstractItemView*>(w)) {
      const QAbstractItemModel* model = view->model();
      if (!model)
        continue;
      for (int c = 0; c < model->columnCount(); ++c)
        texts << model->headerData(c, Qt::Horizontal, Qt::DisplayRole).toString();
      for (int r = 0; r < std::min(model->rowCount(), 50); ++r) {
        for (int c = 0; c < model->columnCount(); ++c)
          texts << model->index(r, c).data().toString();
      }
    }
  }
  texts.removeAll(QString());
  return texts;
}

std::optional<DemoDatabase> demo_database(const QString& path, int patients,
                                          int sessions_per_patient, int trials_per_session) {
  auto database = db::Database::open(db::DatabaseLocation::sqlite(path.toStdString()));
  if (!database) {
    qWarning("%s", database.error().c_str());
    return std::nullopt;
  }
  db::DemoOptions options;
  options.patient_count = patients;
  options.sessions_per_patient = sessions_per_patient;
  options.trials_per_session = trials_per_session;
  options.password_cost = TestClinic::cost();
  auto demo = db::create_demo_clinic(database.value(), options);
  if (!demo) {
    qWarning("%s", demo.error().c_str());
    return std::nullopt;
  }
  return DemoDatabase{std::move(database).value(), demo.value().patient_ids};
}

std::optional<ReportRead> read_report(const db::Database& db, const db::Principal& who,
                                      std::int64_t patient_id) {
  report::ReportRequest request;
  request.patient_id = patient_id;
  request.to = QDate::currentDate();
  request.from = request.to.addDays(-30);
  auto model = report::gather_report(db, who, request);
  if (!model) {
    qWarning("%s", model.error().c_str());
    return std::nullopt;
  }
  auto rendered = report::render_report_pdf(model.value());
  if (!rendered) {
    qWarning("%s", rendered.error().c_str());
    return std::nullopt;
  }
  QTemporaryDir dir;
  QFile pdf(dir.filePath(QStringLiteral("report.pdf")));
  if (!pdf.open(QIODevice::WriteOnly) || pdf.write(rendered.value().pdf) < 0)
    return std::nullopt;
  pdf.close();
  QProcess p;
  p.start(QStandardPaths::findExecutable(QStringLiteral("pdftotext")),
          {pdf.fileName(), QStringLiteral("-")});
  if (!p.waitForFinished(60000) || p.exitCode() != 0) {
    qWarning("pdftotext failed on the report (poppler-utils, scripts/install-dependencies.sh)");
    return std::nullopt;
  }
  return ReportRead{std::move(model).value(), QString::fromUtf8(p.readAllStandardOutput())};
}

}  // namespace egoreach::ui::testing
