// Translations: every .ts file complete (no unfinished or empty message, the same
// messages in every language), and no user-visible string that bypasses tr(): with a
// translator that marks everything it translates, every text on every page is marked
// or is data (pseudonyms, user names, numbers, dates).

#include <QAction>
#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTranslator>
#include <QXmlStreamReader>
#include <QtTest>

#include "egoreach/db/programs.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"
#include "main_window.h"
#include "patients/patient_form.h"
#include "settings/dashboard_settings.h"
#include "ui_test_support.h"

using namespace egoreach;
using namespace egoreach::ui;
using egoreach::ui::testing::TestClinic;

namespace {

struct Message {
  QString context, source, translation;
  bool finished = true;
};

QList<Message> read_ts(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    qFatal("cannot read %s", qPrintable(path));
  QList<Message> out;
  QXmlStreamReader xml(&file);
  QString context;
  Message m;
  while (!xml.atEnd()) {
    xml.readNext();
    if (!xml.isStartElement())
      continue;
    if (xml.name() == QStringLiteral("name")) {
      context = xml.readElementText();
    } else if (xml.name() == QStringLiteral("message")) {
      m = {context, {}, {}, true};
    } else if (xml.name() == QStringLiteral("source")) {
      m.source = xml.readElementText();
    } else if (xml.name() == QStringLiteral("translation")) {
      const QString type = xml.attributes().value(QStringLiteral("type")).toString();
      m.finished = type.isEmpty();
      m.translation = xml.readElementText(QXmlStreamReader::IncludeChildElements);
      out << m;
    }
  }
  if (xml.hasError())
    qFatal("%s: %s", qPrintable(path), qPrintable(xml.errorString()));
  return out;
}

// Marks the translation of every message of the .ts files, so that a string shown without
// tr(), or looked up under a context the .ts files do not have, stands out.
class MarkingTranslator : public QTranslator {
 public:
  explicit MarkingTranslator(const QList<Message>& messages) {
    for (const Message& m : messages)
      known_.insert(m.context + QLatin1Char('|') + m.source);
  }
  QString translate(const char* context, const char* source, const char*, int) const override {
    const QString text = QString::fromUtf8(source);
    if (!known_.contains(QString::fromUtf8(context) + QLatin1Char('|') + text))
      return {};
    return QStringLiteral("⟦%1⟧").arg(text);
  }
  bool isEmpty() const override { return false; }

 private:
  QSet<QString> known_;
};

}  // namespace

class TestUiTranslations : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void every_ts_file_is_complete_and_has_the_same_messages() {
    const QString dir = QStringLiteral(EGOREACH_TRANSLATIONS_DIR);
    const QList<Message> english = read_ts(dir + QStringLiteral("/egoreach_en.ts"));
    QVERIFY(english.size() > 100);
    QSet<QString> sources;
    for (const Message& m : english)
      sources.insert(m.context + QLatin1Char('|') + m.source);
    for (const auto& [code, name] : dashboard_languages()) {
      const QList<Message> messages = read_ts(dir + QStringLiteral("/egoreach_%1.ts").arg(code));
      QSet<QString> here;
      for (const Message& m : messages) {
        QVERIFY2(m.finished, qPrintable(code + ": unfinished: " + m.source));
        QVERIFY2(!m.translation.trimmed().isEmpty(), qPrintable(code + ": empty: " + m.source));
        // Every placeholder of the source is kept.
        static const QRegularExpression arg(QStringLiteral("%\\d"));
        QStringList in, out;
        for (const auto& match : arg.globalMatch(m.source))
          in << match.captured();
        for (const auto& match : arg.globalMatch(m.translation))
          out << match.captured();
        in.sort();
        out.sort();
        QVERIFY2(in == out, qPrintable(code + ": placeholders differ: " + m.source));
        here.insert(m.context + QLatin1Char('|') + m.source);
      }
      QCOMPARE(here, sources);
    }
  }

  void every_visible_string_goes_through_tr() {
    TestClinic clinic;
    db::ProgramData program;
    program.patient_id = clinic.patient_id;
    program.name = "p";
    program.games = {"reaching"};
    QVERIFY(db::ProgramRepository(clinic.database()).create(clinic.therapist, program));
    auto session = db::SessionRepository(clinic.database())
                       .start(clinic.therapist, clinic.patient_id, std::nullopt, "reaching");
    QVERIFY(session);
    db::TrialRecord t;
    t.session_id = session.value().id;
    t.ended_at_ms = 1000;
    QVERIFY(db::TrialRepository(clinic.database()).commit(clinic.therapist, t));
    MarkingTranslator marker(read_ts(QStringLiteral(EGOREACH_TRANSLATIONS_DIR "/egoreach_en.ts")));
    QCoreApplication::installTranslator(&marker);
    // Data: pseudonyms, user names, game names, numbers, dates, the database path.
    const QRegularExpression data(QStringLiteral(
        "^(PT-0001|p|admin|thera|kiosk1|Ada Admin|Theo Therapist|Kiosk of PT-0001|reaching|"
        "calibration|self-touch|[-+–0-9.,:%/ ×APMapm]*|[-+0-9.,]+ dB|.*clinic\\.sqlite.*|"
        "\\d{1,2} \\S+ \\d{4} \\d{1,2}:\\d{2}(:\\d{2})?|"
        "English|Français|Deutsch|Italiano|host=H;port=5432;user=U;dbname=D)$"));
    auto check = [&](QWidget* root, const QString& where) {
      for (const QString& text : testing::visible_texts(root)) {
        QVERIFY2(text.contains(QStringLiteral("⟦")) || data.match(text).hasMatch(),
                 qPrintable(where + ": not translatable: '" + text + "'"));
      }
      for (QAction* action : root->findChildren<QAction*>()) {
        const QString text = action->text();
        QVERIFY2(
            text.isEmpty() || text.contains(QStringLiteral("⟦")) || data.match(text).hasMatch(),
            qPrintable(where + ": action not translatable: '" + text + "'"));
      }
    };
    {
      MainWindow window(clinic.context(clinic.admin), TestClinic::cost());
      window.show();
      for (const char* page : {"patients", "patient", "calibration", "program", "progress",
                               "session", "questionnaires", "admin"}) {
        QVERIFY2(window.show_page(QString::fromLatin1(page)), page);
        check(&window, QString::fromLatin1(page));
      }
      window.lock();
      check(&window, QStringLiteral("lock"));
      PatientForm form(clinic.context(clinic.therapist), clinic.patient_id);
      form.show();
      check(&form, QStringLiteral("patient form"));
    }
    {
      MainWindow kiosk(clinic.context(clinic.kiosk), TestClinic::cost());
      kiosk.show();
      check(&kiosk, QStringLiteral("kiosk"));
    }
    QCoreApplication::removeTranslator(&marker);
  }
};

QTEST_MAIN(TestUiTranslations)
#include "test_ui_translations.moc"
