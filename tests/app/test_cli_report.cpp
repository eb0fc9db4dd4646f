// egoreach-cli export --format pdf (SPEC section 8): the progress report of a demo patient,
// read back with poppler's pdftotext and pdfinfo and compared with the database read here
// with plain SQL: the pseudonym, the period, every session of the period (date, game,
// gain), the JNDs, the prescription's gain limits, the scores, "page N of M" on every
// page, A4 pages; the name only with --identified; French headings with --language fr;
// bad input refused with nothing written and an existing file untouched.
#include <QtTest>

#include <QDateTime>
#include <QFile>
#include <QLocale>
#include <QProcess>
#include <QRegularExpression>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>

#include "cli_process.h"
#include "egoreach/db/database.h"
#include "egoreach/db/patients.h"

using egoreach::testing::CliRun;
using egoreach::testing::run_cli;

namespace {

QString tool_output(const QString& tool, const QStringList& args) {
  const QString program = QStandardPaths::findExecutable(tool);
  if (program.isEmpty())
    qFatal("%s is missing (Debian package poppler-utils, scripts/install-dependencies.sh)",
           qPrintable(tool));
  QProcess p;
  p.start(program, args);
  if (!p.waitForFinished(60000) || p.exitCode() != 0)
    return {};
  return QString::fromUtf8(p.readAllStandardOutput());
}

// The text of `pdf` (pages `first`..`last`; 0: all), laid out as printed.
QString pdf_text(const QString& pdf, int first = 0, int last = 0) {
  QStringList args{QStringLiteral("-layout")};
  if (first > 0)
    args << QStringLiteral("-f") << QString::number(first) << QStringLiteral("-l")
         << QString::number(last);
  return tool_output(QStringLiteral("pdftotext"), args << pdf << QStringLiteral("-"));
}

int pdf_pages(const QString& info) {
  const QRegularExpressionMatch m =
      QRegularExpression(QStringLiteral("Pages:\\s+(\\d+)")).match(info);
  return m.hasMatch() ? m.captured(1).toInt() : -1;
}

QByteArray file_bytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

class TestCliReport : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void report_holds_the_period_sessions_jnds_and_scores();
  void every_page_is_a4_and_numbered();
  void name_only_when_identified();
  void empty_period_still_reports();
  void french_report();
  void bad_input_writes_nothing();

 private:
  QString path(const char* name) const { return dir_.filePath(QString::fromUtf8(name)); }
  CliRun export_pdf(const QString& out, const QStringList& more = {}) const;
  QSqlQuery query(const QString& sql) const;

  QTemporaryDir dir_;
  QString demo_db_;
  QString report_;  // the English report of P001 over the whole period
  QDate from_, to_;
  qint64 patient_ = 0;
};

CliRun TestCliReport::export_pdf(const QString& out, const QStringList& more) const {
  return run_cli(QStringList{QStringLiteral("export"), QStringLiteral("--db"), demo_db_,
                             QStringLiteral("--patient"), QStringLiteral("P001"),
                             QStringLiteral("--format"), QStringLiteral("pdf"),
                             QStringLiteral("--out"), out} +
                 more);
}

QSqlQuery TestCliReport::query(const QString& sql) const {
  QSqlQuery q(QSqlDatabase::database(QStringLiteral("report-test")));
  q.prepare(sql);
  q.addBindValue(patient_);
  if (!q.exec())
    qFatal("%s", qPrintable(sql));
  return q;
}

void TestCliReport::initTestCase() {
  QVERIFY(dir_.isValid());
  demo_db_ = path("demo.sqlite");
  const CliRun demo = run_cli({QStringLiteral("demo"), QStringLiteral("--db"), demo_db_});
  QVERIFY2(demo.code == 0, qPrintable(demo.err));
  {
    // The demo's patients are pseudonyms only: P001 gets a name, which the report must hide.
    namespace db = egoreach::db;
    auto database = db::Database::open(db::DatabaseLocation::sqlite(demo_db_.toStdString()));
    QVERIFY(database);
    const db::Principal who = db::Principal::local_operator();
    db::PatientRepository patients(database.value());
    auto list = patients.list(who, db::PatientListScope::kAll);
    QVERIFY(list);
    const auto p001 =
        std::find_if(list.value().begin(), list.value().end(),
                     [](const db::PatientSummary& p) { return p.pseudonym == "P001"; });
    QVERIFY(p001 != list.value().end());
    auto patient = patients.get(who, p001->id);
    QVERIFY(patient);
    db::PatientData data = patient.value().data;
    data.full_name = "Jeanne Exemple-Martin";
    QVERIFY(patients.update(who, p001->id, data));
  }
  QSqlDatabase db =
      QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("report-test"));
  db.setDatabaseName(demo_db_);
  db.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY"));
  QVERIFY(db.open());
  QSqlQuery q(db);
  QVERIFY(q.exec(QStringLiteral("SELECT id FROM patients WHERE pseudonym = 'P001'")));
  QVERIFY(q.next());
  patient_ = q.value(0).toLongLong();

  // The whole record: from four weeks back (the demo's questionnaires) to tomorrow.
  from_ = QDate::currentDate().addDays(-40);
  to_ = QDate::currentDate().addDays(1);
  const QString out = path("p001.pdf");
  const CliRun r = export_pdf(
      out, {QStringLiteral("--from"), from_.toString(Qt::ISODate), QStringLiteral("--to"),
            to_.toString(Qt::ISODate), QStringLiteral("--language"), QStringLiteral("en")});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  QVERIFY2(r.out.contains(QStringLiteral("(pseudonymised)")), qPrintable(r.out));
  report_ = pdf_text(out);
  QVERIFY(!report_.isEmpty());
}

void TestCliReport::report_holds_the_period_sessions_jnds_and_scores() {
  const QLocale en(QStringLiteral("en"));
  const auto day = [&](qint64 ms) {
    return en.toString(QDateTime::fromMSecsSinceEpoch(ms).date(), QLocale::ShortFormat);
  };
  QVERIFY(report_.contains(QStringLiteral("Patient P001")));
  QVERIFY(report_.contains(
      QStringLiteral("Period %1 to %2")
          .arg(en.toString(from_, QLocale::ShortFormat), en.toString(to_, QLocale::ShortFormat))));
  const QStringList lines = report_.split(QLatin1Char('\n'));

  // Every session, in order: its number, date, game and gain on its row.
  QSqlQuery s = query(QStringLiteral(
      "SELECT s.started_at_ms, s.game, COALESCE(s.gain_db, (SELECT AVG(t.gain_db) FROM trials t "
      "WHERE t.session_id = s.id)) FROM sessions s WHERE s.patient_id = ? ORDER BY "
      "s.started_at_ms"));
  int n = 0;
  while (s.next()) {
    ++n;
    const double gain = s.value(2).toDouble();
    const QString gain_text = (gain > 0 ? QStringLiteral("+") : QString()) +
                              en.toString(gain, 'f', 1) + QStringLiteral(" dB");
    const QRegularExpression row(QStringLiteral("^\\s*%1\\s+%2\\b.*\\s%3\\s.*%4")
                                     .arg(n)
                                     .arg(QRegularExpression::escape(day(s.value(0).toLongLong())),
                                          QRegularExpression::escape(s.value(1).toString()),
                                          QRegularExpression::escape(gain_text)));
    QVERIFY2(!lines.filter(row).isEmpty(), qPrintable(row.pattern()));
  }
  QVERIFY(n >= 3);
  QVERIFY(lines.filter(QRegularExpression(QStringLiteral("^\\s*%1\\s+\\d").arg(n + 1))).isEmpty() ||
          !report_.contains(QStringLiteral("Sessions in the period: %1").arg(n + 1)));
  QVERIFY(report_.contains(QStringLiteral("Sessions in the period: %1").arg(n)));

  // Each staircase run: its stored JND with its standard error, and both signs' fits.
  QSqlQuery j = query(QStringLiteral(
      "SELECT created_at_ms, jnd_db, se_db FROM staircase_runs WHERE patient_id = ?"));
  int runs = 0;
  const QString jnd_cell = QStringLiteral("(\\d+\\.\\d\\d ± \\d+\\.\\d\\d dB|below|above|–)");
  while (j.next()) {
    ++runs;
    const QString stored = QStringLiteral("%1 ± %2 dB")
                               .arg(en.toString(j.value(1).toDouble(), 'f', 2),
                                    en.toString(j.value(2).toDouble(), 'f', 2));
    const QRegularExpression row(QStringLiteral("^%1\\s.*%2\\s+%3.*%3")
                                     .arg(QRegularExpression::escape(day(j.value(0).toLongLong())),
                                          QRegularExpression::escape(stored), jnd_cell));
    QVERIFY2(!lines.filter(row).isEmpty(), qPrintable(row.pattern()));
  }
  QVERIFY(runs >= 1);

  // The prescription's gain limits.
  QSqlQuery p = query(QStringLiteral(
      "SELECT min_gain_db, max_gain_db FROM programs WHERE patient_id = ? AND active = 1"));
  QVERIFY(p.next());
  const auto gain = [&](double v) {
    return (v > 0 ? QStringLiteral("+") : QString()) + en.toString(v, 'f', 1) +
           QStringLiteral(" dB");
  };
  QVERIFY2(report_.contains(QStringLiteral("limits %1").arg(gain(p.value(0).toDouble()))),
           qPrintable(report_));
  QVERIFY(report_.contains(QStringLiteral("to %1").arg(gain(p.value(1).toDouble()))));

  // Every questionnaire and clinical score, under its instrument.
  QSqlQuery q = query(QStringLiteral(
      "SELECT r.instrument, r.instrument_version, s.score FROM questionnaire_responses r JOIN "
      "questionnaire_scores s ON s.response_id = r.id WHERE r.patient_id = ?"));
  int scores = 0;
  while (q.next()) {
    ++scores;
    QVERIFY2(
        report_.contains(
            QStringLiteral("(%1, version %2)").arg(q.value(0).toString(), q.value(1).toString())),
        qPrintable(q.value(0).toString()));
    QVERIFY2(report_.contains(en.toString(q.value(2).toDouble(), 'f', 2)),
             qPrintable(q.value(0).toString()));
  }
  QSqlQuery a = query(
      QStringLiteral("SELECT instrument, score FROM clinical_assessments WHERE patient_id = ?"));
  while (a.next()) {
    ++scores;
    QVERIFY(report_.contains(QStringLiteral("(%1, version").arg(a.value(0).toString())));
    QVERIFY(report_.contains(en.toString(a.value(1).toDouble(), 'f', 2)));
  }
  QVERIFY(scores > 10);
  // No clinician's text given: the boxes and the signature line to fill in.
  QVERIFY(report_.contains(QStringLiteral("Assessment and plan")));
  QVERIFY(report_.contains(QStringLiteral("Signature:")));
}

void TestCliReport::every_page_is_a4_and_numbered() {
  const QString out = path("p001.pdf");
  const QString info = tool_output(QStringLiteral("pdfinfo"), {out});
  const int pages = pdf_pages(info);
  QVERIFY2(pages >= 2, qPrintable(info));
  QVERIFY2(info.contains(QStringLiteral("(A4)")), qPrintable(info));
  for (int page = 1; page <= pages; ++page) {
    const QString text = pdf_text(out, page, page);
    QVERIFY2(text.contains(QStringLiteral("Page %1 of %2").arg(page).arg(pages)),
             qPrintable(QString::number(page)));
    QVERIFY(text.contains(QStringLiteral("Patient P001")));  // the header on every page
  }
}

void TestCliReport::name_only_when_identified() {
  QSqlQuery q = query(QStringLiteral("SELECT full_name FROM patients WHERE id = ?"));
  QVERIFY(q.next());
  const QString name = q.value(0).toString();
  QVERIFY(!name.isEmpty());
  QVERIFY(!report_.contains(name));
  QVERIFY(!file_bytes(path("p001.pdf")).contains(name.toUtf8()));
  const QString out = path("identified.pdf");
  const CliRun r = export_pdf(
      out, {QStringLiteral("--identified"), QStringLiteral("--language"), QStringLiteral("en")});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  QVERIFY(r.out.contains(QStringLiteral("(identified)")));
  const QString text = pdf_text(out);
  QVERIFY2(text.contains(QStringLiteral("Patient P001 – ") + name), qPrintable(text));
}

void TestCliReport::empty_period_still_reports() {
  const QString out = path("empty.pdf");
  const CliRun r = export_pdf(
      out, {QStringLiteral("--from"), QStringLiteral("2001-03-01"), QStringLiteral("--to"),
            QStringLiteral("2001-03-31"), QStringLiteral("--language"), QStringLiteral("en")});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  const QString text = pdf_text(out);
  const QLocale en(QStringLiteral("en"));
  QVERIFY(text.contains(QStringLiteral("Period %1 to %2")
                            .arg(en.toString(QDate(2001, 3, 1), QLocale::ShortFormat),
                                 en.toString(QDate(2001, 3, 31), QLocale::ShortFormat))));
  QVERIFY(text.contains(QStringLiteral("Sessions in the period: 0")));
  QVERIFY(text.contains(QStringLiteral("No session in the period.")));
  QVERIFY(text.contains(QStringLiteral("No calibration in the period.")));
  QVERIFY(text.contains(QStringLiteral("Page 1 of 1")));
}

void TestCliReport::french_report() {
  const QString out = path("fr.pdf");
  const CliRun r = export_pdf(out, {QStringLiteral("--language"), QStringLiteral("fr")});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  const QString text = pdf_text(out);
  for (const char* heading : {"Rapport d’évolution", "Séances", "Prescription et politique de gain",
                              "Questionnaires et scores cliniques", "Bilan et plan"}) {
    QVERIFY2(text.contains(QString::fromUtf8(heading)), heading);
  }
  QVERIFY(text.contains(QStringLiteral("Page 1 sur ")));
  QVERIFY(!text.contains(QStringLiteral("Sessions in the period")));
}

void TestCliReport::bad_input_writes_nothing() {
  const QString out = path("refused.pdf");
  const QString taken = path("taken.pdf");
  {
    QFile f(taken);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("an earlier report");
  }
  struct Case {
    QStringList args;
    const char* error;
  };
  const QString pdf = QStringLiteral("pdf");
  const auto base = [&](const QString& patient, const QString& file) {
    return QStringList{QStringLiteral("export"),
                       QStringLiteral("--db"),
                       demo_db_,
                       QStringLiteral("--patient"),
                       patient,
                       QStringLiteral("--format"),
                       pdf,
                       QStringLiteral("--out"),
                       file};
  };
  const QList<Case> cases = {
      {base(QStringLiteral("P999"), out), "no patient 'P999'"},
      {base(QStringLiteral("P999"), taken), "no patient 'P999'"},
      {base(QStringLiteral("P001"), out) << QStringLiteral("--from") << QStringLiteral("2026-05-02")
                                         << QStringLiteral("--to") << QStringLiteral("2026-05-01"),
       "is after --to"},
      {base(QStringLiteral("P001"), taken)
           << QStringLiteral("--from") << QStringLiteral("2026-05-02") << QStringLiteral("--to")
           << QStringLiteral("2026-05-01"),
       "is after --to"},
      {base(QStringLiteral("P001"), out) << QStringLiteral("--from") << QStringLiteral("May 1st"),
       "is not a date"},
      {base(QStringLiteral("P001"), out) << QStringLiteral("--language") << QStringLiteral("xx"),
       "unknown --language 'xx'"},
      {base(QStringLiteral("P001"), path("no-such-folder/report.pdf")), "no-such-folder"},
      {base(QStringLiteral("P001"), path("taken.pdf/report.pdf")), "taken.pdf"},
      {QStringList{QStringLiteral("export"), QStringLiteral("--db"), demo_db_,
                   QStringLiteral("--patient"), QStringLiteral("P001"), QStringLiteral("--format"),
                   QStringLiteral("fhir"), QStringLiteral("--out"), out, QStringLiteral("--from"),
                   QStringLiteral("2026-01-01")},
       "--from is an option of --format pdf"},
  };
  for (const Case& c : cases) {
    const CliRun r = run_cli(c.args);
    QVERIFY2(r.code != 0, qPrintable(c.args.join(QLatin1Char(' '))));
    QVERIFY2(r.err.contains(QString::fromUtf8(c.error)), qPrintable(r.err));
    QVERIFY(!QFile::exists(out));
    QCOMPARE(file_bytes(taken), QByteArray("an earlier report"));
  }
  // A complete report replaces an existing file; no temporary file is left beside it.
  const CliRun r = export_pdf(taken);
  QVERIFY2(r.code == 0, qPrintable(r.err));
  QVERIFY(file_bytes(taken).startsWith("%PDF-"));
  QVERIFY(file_bytes(taken).trimmed().endsWith("%%EOF"));
  QVERIFY(QDir(dir_.path())
              .entryList({QStringLiteral(".*.tmp")}, QDir::AllEntries | QDir::Hidden)
              .isEmpty());
}

QTEST_GUILESS_MAIN(TestCliReport)
#include "test_cli_report.moc"
