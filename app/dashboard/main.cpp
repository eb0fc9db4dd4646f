// egoreach: the therapist dashboard (SPEC section 8).
//   egoreach [--db PATH|postgresql://user@host:port/database] [--screenshot FILE.png
//            [--page NAME]]
// Without --db it opens the database of the settings, by default the file in the user's
// data folder; when that file does not exist, or the server's database is empty, the
// first-run dialog sets up the clinic in it.

#include <cstdio>
#include <filesystem>
#include <memory>

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QLibraryInfo>
#include <QLocale>
#include <QMessageBox>
#include <QPixmap>
#include <QTabWidget>
#include <QTranslator>

#include "admin/admin_page.h"
#include "admin/restore_backup.h"
#include "common/display_text.h"
#include "egoreach/db/accounts.h"
#include "egoreach/db/database.h"
#include "login/first_run_dialog.h"
#include "login/login_dialog.h"
#include "main_window.h"
#include "settings/dashboard_settings.h"

namespace {

using namespace egoreach;

int fail(const QString& message, int status = 1) {
  std::fprintf(stderr, "egoreach: %s\n", message.toLocal8Bit().constData());
  return status;
}

// The dashboard's and Qt's own translations for `code` ("" follows the system).
class Translations {
 public:
  void install(const QString& code) {
    QCoreApplication::removeTranslator(&ours_);
    QCoreApplication::removeTranslator(&qt_);
    const QLocale locale = code.isEmpty() ? QLocale::system() : QLocale(code);
    QLocale::setDefault(locale);
    if (ours_.load(locale, QStringLiteral("egoreach"), QStringLiteral("_"),
                   QStringLiteral(":/i18n")))
      QCoreApplication::installTranslator(&ours_);
    if (qt_.load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
      QCoreApplication::installTranslator(&qt_);
  }

 private:
  QTranslator ours_;
  QTranslator qt_;
};

// The documentation's signed-in user: the first account of `role`, without a password.
std::optional<db::Principal> first_account(const db::Database& database, db::Role role) {
  auto accounts = db::AccountRepository(database).list(db::Principal::local_operator());
  if (!accounts)
    return std::nullopt;
  for (const db::Account& a : accounts.value()) {
    if (a.role == role && a.active)
      return db::Principal{a.id, a.username, a.role, a.patient_id};
  }
  return std::nullopt;
}

// The administration's tabs: accounts, audit log, database.
constexpr int kAdminDatabaseTab = 2;

int screenshot(const db::DatabaseLocation& location, const QString& file, const QString& page,
               const QString& play) {
  db::OpenOptions options;
  options.create_if_missing = false;
  auto database = db::Database::open(location, options);
  if (!database)
    return fail(ui::qs(database.error()));
  // Administration is an administrator's page; every other one is shown as a therapist.
  // admin-database: its Database tab (backup, restore, check, the database location).
  const bool database_tab = page == QStringLiteral("admin-database");
  const db::Role role = page == QStringLiteral("admin") || database_tab ? db::Role::kAdministrator
                                                                        : db::Role::kTherapist;
  auto who = first_account(database.value(), role);
  if (!who)
    return fail(QStringLiteral("%1 has no %2 account")
                    .arg(ui::qs(location.describe()), ui::qs(std::string(db::role_name(role)))));
  ui::MainWindow window({&database.value(), *who, play}, db::PasswordCost::interactive());
  if (database_tab && window.show_page(QStringLiteral("admin"))) {
    window.admin_page()->findChild<QTabWidget*>()->setCurrentIndex(kAdminDatabaseTab);
  } else if (!window.show_page(page))
    return fail(
        QStringLiteral("--page %1: no such page here (patients, patient, calibration, program, "
                       "progress, scores, session, questionnaires, admin, admin-database; "
                       "patient pages need a patient, session a session)")
            .arg(page),
        2);
  window.show();
  for (int i = 0; i < 5; ++i)
    QApplication::processEvents();
  if (!window.grab().save(file, "PNG", 0))  // 0: the smallest file
    return fail(QStringLiteral("cannot write %1").arg(file));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  // The same data folder as egoreach-cli and egoreach-play (db::default_database_path).
  QApplication::setApplicationName(QStringLiteral("EgoReach"));
  QApplication::setApplicationDisplayName(QStringLiteral("EgoReach"));
  ui::DashboardSettings settings = ui::DashboardSettings::load();
  Translations translations;
  translations.install(settings.language);

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("The EgoReach therapist dashboard"));
  parser.addHelpOption();
  const QCommandLineOption db_option(QStringLiteral("db"),
                                     QStringLiteral("SQLite database file, or "
                                                    "postgresql://user@host:port/database"),
                                     QStringLiteral("PATH"));
  const QCommandLineOption shot_option(QStringLiteral("screenshot"),
                                       QStringLiteral("render a page to FILE.png and exit"),
                                       QStringLiteral("FILE.png"));
  const QCommandLineOption page_option(QStringLiteral("page"),
                                       QStringLiteral("the page of --screenshot"),
                                       QStringLiteral("NAME"), QStringLiteral("patients"));
  parser.addOptions({db_option, shot_option, page_option});
  parser.process(app);
  if (parser.isSet(page_option) && !parser.isSet(shot_option))
    return fail(QStringLiteral("--page goes with --screenshot"), 2);

  db::DatabaseLocation location = settings.database_location();
  if (parser.isSet(db_option)) {
    auto given = db::DatabaseLocation::from_argument(parser.value(db_option).toStdString());
    if (!given)
      return fail(ui::qs(given.error()), 2);
    location = given.value();
    if (location.backend == db::Backend::kSqlite)
      location.sqlite_path =
          QDir::current().absoluteFilePath(parser.value(db_option)).toStdString();
  }
  const QString play = QDir(QCoreApplication::applicationDirPath())
                           .absoluteFilePath(QStringLiteral("egoreach-play"));
  if (parser.isSet(shot_option))
    return screenshot(location, parser.value(shot_option), parser.value(page_option), play);

  const db::PasswordCost cost = db::PasswordCost::interactive();
  if (ui::needs_first_run(location)) {
    if (location.backend == db::Backend::kSqlite)
      std::filesystem::create_directories(
          std::filesystem::path(location.sqlite_path).parent_path());
    ui::FirstRunDialog first(location, cost);
    if (first.exec() != QDialog::Accepted)
      return 0;
  }
  std::optional<db::Database> database;
  const auto open = [&]() -> bool {
    auto opened = db::Database::open(location);
    if (!opened) {
      QMessageBox::critical(nullptr, QStringLiteral("EgoReach"), ui::qs(opened.error()));
      fail(ui::qs(opened.error()));
      return false;
    }
    database.emplace(std::move(opened.value()));
    return true;
  };
  if (!open())
    return 1;

  std::unique_ptr<ui::MainWindow> window;
  std::optional<db::Principal> who;
  bool relogin = true;
  while (true) {
    if (relogin) {
      ui::LoginDialog login(*database, cost);
      if (login.exec() != QDialog::Accepted || !login.principal())
        return 0;
      who = login.principal();
    }
    window = std::make_unique<ui::MainWindow>(ui::DashboardContext{&*database, *who, play}, cost);
    enum class Next { kQuit, kSignIn, kLanguage, kRestore } next = Next::kQuit;
    QString backup;
    QObject::connect(window.get(), &ui::MainWindow::restore_requested, [&](const QString& path) {
      backup = path;
      next = Next::kRestore;
      QApplication::exit(0);
    });
    QObject::connect(window.get(), &ui::MainWindow::sign_out_requested, [&] {
      next = Next::kSignIn;
      QApplication::exit(0);
    });
    QObject::connect(window.get(), &ui::MainWindow::language_changed, [&](const QString& code) {
      translations.install(code);
      next = Next::kLanguage;
      QApplication::exit(0);
    });
    window->show();
    const int status = QApplication::exec();
    window.reset();
    if (next == Next::kQuit)
      return status;
    if (next == Next::kRestore) {
      // A database in use is never replaced: close ours, restore, open it again.
      database.reset();
      auto kept = ui::restore_backup(nullptr, backup, ui::qs(location.sqlite_path));
      if (kept)
        QMessageBox::information(
            nullptr, QStringLiteral("EgoReach"),
            ui::MainWindow::tr("Restored from %1. The replaced database is kept as %2.")
                .arg(backup, kept.value().isEmpty() ? ui::MainWindow::tr("(nothing to keep)")
                                                    : kept.value()));
      else
        QMessageBox::critical(nullptr, QStringLiteral("EgoReach"), ui::qs(kept.error()));
      if (!open())
        return 1;
    }
    relogin = next != Next::kLanguage;
  }
}
