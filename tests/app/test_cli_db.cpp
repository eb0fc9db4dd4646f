// egoreach-cli db / patients / export / demo (SPEC section 8), run as a real process:
// outputs, exit statuses, clear errors, and files that are either complete or absent. Read
// commands refuse a database at an older schema version (named, with both versions) and
// leave it untouched until `db init` migrated it; --db takes a PostgreSQL server's address.
#include <QtTest>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include "db_test_support.h"
#include "egoreach/db/schema.h"

class TestCliDb : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void init_creates_an_owner_only_database_and_check_passes();
  void demo_then_patients_list();
  void backup_and_restore_round_trip();
  void corrupt_database_is_reported_untouched();
  void export_csv_and_fhir();
  void export_errors_write_nothing();
  void usage_errors();
  void read_commands_refuse_an_older_schema_until_migrated();
  void the_commands_take_a_postgresql_server();

 private:
  struct Run {
    int code = -1;
    QString out, err;
  };
  Run cli(const QStringList& args);
  QString path(const char* name) const { return dir_.filePath(QString::fromUtf8(name)); }
  QTemporaryDir dir_;
  QString demo_db_;
};

TestCliDb::Run TestCliDb::cli(const QStringList& args) {
  QProcess p;
  p.start(QStringLiteral(EGOREACH_BIN_DIR "/egoreach-cli"), args);
  Run r;
  if (!p.waitForFinished(120000))
    return r;
  r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = QString::fromUtf8(p.readAllStandardOutput());
  r.err = QString::fromUtf8(p.readAllStandardError());
  return r;
}

void TestCliDb::initTestCase() {
  QVERIFY(dir_.isValid());
  demo_db_ = path("demo.sqlite");
  const Run r = cli({QStringLiteral("demo"), QStringLiteral("--db"), demo_db_});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  QVERIFY2(r.out.contains(QStringLiteral("open it with: egoreach --db ") + demo_db_),
           qPrintable(r.out));
}

void TestCliDb::init_creates_an_owner_only_database_and_check_passes() {
  const QString db = path("init.sqlite");
  Run r = cli({QStringLiteral("db"), QStringLiteral("init"), QStringLiteral("--db"), db});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  QCOMPARE(r.out.trimmed(), QStringLiteral("initialised %1 (schema version %2)")
                                .arg(db)
                                .arg(egoreach::db::latest_schema_version()));
  QCOMPARE(QFileInfo(db).permissions() & 0x7777, QFileDevice::ReadOwner | QFileDevice::WriteOwner |
                                                     QFileDevice::ReadUser |
                                                     QFileDevice::WriteUser);
  r = cli({QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("--db"), db});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  QVERIFY(r.out.startsWith(QStringLiteral("ok ") + db));
  // Initialising again is harmless (already at the latest version).
  r = cli({QStringLiteral("db"), QStringLiteral("init"), QStringLiteral("--db"), db});
  QCOMPARE(r.code, 0);
}

void TestCliDb::demo_then_patients_list() {
  const Run r =
      cli({QStringLiteral("patients"), QStringLiteral("list"), QStringLiteral("--db"), demo_db_});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  const QStringList lines = r.out.trimmed().split(QLatin1Char('\n'));
  QCOMPARE(lines.size(), 6);
  for (int i = 0; i < lines.size(); ++i) {
    const QStringList f = lines[i].split(QLatin1Char('\t'));
    QCOMPARE(f.size(), 5);
    bool numeric = false;
    f[0].toLongLong(&numeric);
    QVERIFY(numeric);
    QCOMPARE(f[1], QStringLiteral("P%1").arg(i + 1, 3, 10, QLatin1Char('0')));
    QCOMPARE(f[3], QStringLiteral("3"));  // three sessions each
    QVERIFY(f[4].contains(QRegularExpression(QStringLiteral("^\\d{4}-\\d{2}-\\d{2}$"))));
  }
  // A second demo into the same database is refused: demos never mix with data.
  const Run again = cli({QStringLiteral("demo"), QStringLiteral("--db"), demo_db_});
  QVERIFY(again.code != 0);
  QVERIFY2(again.err.contains(QStringLiteral("already has 6 patients")), qPrintable(again.err));
  const Run missing = cli({QStringLiteral("patients"), QStringLiteral("list"),
                           QStringLiteral("--db"), path("nothing-here.sqlite")});
  QVERIFY(missing.code != 0);
  QVERIFY(missing.err.contains(QStringLiteral("no database at")));
  QVERIFY(!QFile::exists(path("nothing-here.sqlite")));
}

void TestCliDb::backup_and_restore_round_trip() {
  const QString backup = path("demo-backup.sqlite");
  Run r = cli({QStringLiteral("db"), QStringLiteral("backup"), QStringLiteral("--to"), backup,
               QStringLiteral("--db"), demo_db_});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  QVERIFY(r.err.contains(QStringLiteral("backup: 100%")));  // progress on stderr
  const QString listed =
      cli({QStringLiteral("patients"), QStringLiteral("list"), QStringLiteral("--db"), backup}).out;
  QCOMPARE(listed, cli({QStringLiteral("patients"), QStringLiteral("list"), QStringLiteral("--db"),
                        demo_db_})
                       .out);
  const QString target = path("restored.sqlite");
  r = cli({QStringLiteral("db"), QStringLiteral("restore"), QStringLiteral("--from"), backup,
           QStringLiteral("--db"), target});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  QCOMPARE(
      cli({QStringLiteral("patients"), QStringLiteral("list"), QStringLiteral("--db"), target}).out,
      listed);
  // Into a folder that does not exist: an error naming it, nothing written.
  r = cli({QStringLiteral("db"), QStringLiteral("backup"), QStringLiteral("--to"),
           path("no-such-folder/b.sqlite"), QStringLiteral("--db"), demo_db_});
  QVERIFY(r.code != 0);
  QVERIFY2(r.err.contains(QStringLiteral("no-such-folder/b.sqlite")), qPrintable(r.err));
}

void TestCliDb::corrupt_database_is_reported_untouched() {
  const QString bad = path("bad.sqlite");
  {
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QByteArray(10000, 'Q'));
  }
  for (const QStringList& args :
       {QStringList{QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("--db"), bad},
        QStringList{QStringLiteral("db"), QStringLiteral("init"), QStringLiteral("--db"), bad},
        QStringList{QStringLiteral("patients"), QStringLiteral("list"), QStringLiteral("--db"),
                    bad}}) {
    const Run r = cli(args);
    QVERIFY(r.code != 0);
    QVERIFY2(r.err.contains(bad) && r.err.contains(QStringLiteral("not a database")),
             qPrintable(r.err));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), QByteArray(10000, 'Q'));
  }
  QVERIFY(!QFile::exists(bad + QStringLiteral("-wal")));
}

void TestCliDb::export_csv_and_fhir() {
  const QString csv = path("p001-csv");
  Run r = cli({QStringLiteral("export"), QStringLiteral("--db"), demo_db_,
               QStringLiteral("--patient"), QStringLiteral("P001"), QStringLiteral("--format"),
               QStringLiteral("csv"), QStringLiteral("--out"), csv});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  QVERIFY(r.out.contains(QStringLiteral("(pseudonymised)")));
  QCOMPARE(QDir(csv).entryList(QDir::Files, QDir::Name),
           (QStringList{QStringLiteral("scores.csv"), QStringLiteral("sessions.csv"),
                        QStringLiteral("trials.csv")}));
  QFile trials(csv + QStringLiteral("/trials.csv"));
  QVERIFY(trials.open(QIODevice::ReadOnly));
  const QList<QByteArray> lines = trials.readAll().split('\n');
  QVERIFY(lines[0].startsWith("pseudonym,session_id,trial_index"));
  QCOMPARE(lines.size(), 3 * 20 + 2);  // header, 60 trials, the empty piece after the last CRLF

  const QString fhir = path("p001.json");
  r = cli({QStringLiteral("export"), QStringLiteral("--db"), demo_db_, QStringLiteral("--patient"),
           QStringLiteral("1"), QStringLiteral("--format"), QStringLiteral("fhir"),
           QStringLiteral("--out"), fhir});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  QFile f(fhir);
  QVERIFY(f.open(QIODevice::ReadOnly));
  const QJsonObject bundle = QJsonDocument::fromJson(f.readAll()).object();
  QCOMPARE(bundle[QStringLiteral("resourceType")].toString(), QStringLiteral("Bundle"));
  QVERIFY(bundle[QStringLiteral("entry")].toArray().size() > 10);
}

void TestCliDb::export_errors_write_nothing() {
  const QString out = path("report.xls");
  Run r = cli({QStringLiteral("export"), QStringLiteral("--db"), demo_db_,
               QStringLiteral("--patient"), QStringLiteral("1"), QStringLiteral("--format"),
               QStringLiteral("xls"), QStringLiteral("--out"), out});
  QCOMPARE(r.code, 2);
  QVERIFY2(r.err.contains(QStringLiteral("unknown --format 'xls' (expected csv, fhir or pdf)")),
           qPrintable(r.err));
  QVERIFY(!QFile::exists(out));
  r = cli({QStringLiteral("export"), QStringLiteral("--db"), demo_db_, QStringLiteral("--patient"),
           QStringLiteral("P999"), QStringLiteral("--format"), QStringLiteral("fhir"),
           QStringLiteral("--out"), path("p999.json")});
  QVERIFY(r.code != 0);
  QVERIFY2(r.err.contains(QStringLiteral("no patient 'P999'")), qPrintable(r.err));
  QVERIFY(!QFile::exists(path("p999.json")));
  // An existing CSV folder is not overwritten.
  QVERIFY(QDir(dir_.path()).mkdir(QStringLiteral("taken")));
  r = cli({QStringLiteral("export"), QStringLiteral("--db"), demo_db_, QStringLiteral("--patient"),
           QStringLiteral("1"), QStringLiteral("--format"), QStringLiteral("csv"),
           QStringLiteral("--out"), path("taken")});
  QVERIFY(r.code != 0);
  QVERIFY(r.err.contains(QStringLiteral("already exists")));
  QVERIFY(QDir(path("taken")).isEmpty());
  // No temporary files are left in the folder.
  QVERIFY(QDir(dir_.path())
              .entryList({QStringLiteral(".*.tmp")}, QDir::AllEntries | QDir::Hidden)
              .isEmpty());
}

void TestCliDb::usage_errors() {
  Run r = cli({QStringLiteral("db"), QStringLiteral("backup"), QStringLiteral("--db"), demo_db_});
  QCOMPARE(r.code, 2);
  QVERIFY(r.err.contains(QStringLiteral("--to")));
  r = cli({QStringLiteral("db"), QStringLiteral("vacuum")});
  QCOMPARE(r.code, 2);
  QVERIFY(r.err.contains(QStringLiteral("unknown action 'vacuum'")));
  r = cli({QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("--database"), demo_db_});
  QCOMPARE(r.code, 2);
  QVERIFY(r.err.contains(QStringLiteral("unknown option --database")));
  r = cli({QStringLiteral("export"), QStringLiteral("--db"), demo_db_});
  QCOMPARE(r.code, 2);
  QVERIFY(r.err.contains(QStringLiteral("missing option --patient")));
}

void TestCliDb::read_commands_refuse_an_older_schema_until_migrated() {
  using namespace egoreach::db;
  for (int version : {3, 7, 9}) {
    const QString db = path(("v" + std::to_string(version) + ".sqlite").c_str());
    {
      OpenOptions old;
      old.target_version = version;
      auto opened = Database::open(DatabaseLocation::sqlite(db.toStdString()), old);
      QVERIFY2(opened.ok(), opened.ok() ? "" : opened.error().c_str());
      testing::insert_old_patient(opened.value(), "OLD" + std::to_string(version));
    }
    const auto before = testing::database_digests(db.toStdString());
    const QString out = path("old-export.csv");
    const QList<QStringList> reads = {
        {QStringLiteral("patients"), QStringLiteral("list"), QStringLiteral("--db"), db},
        {QStringLiteral("export"), QStringLiteral("--db"), db, QStringLiteral("--patient"),
         QStringLiteral("1"), QStringLiteral("--format"), QStringLiteral("csv"),
         QStringLiteral("--out"), out},
    };
    for (const QStringList& args : reads) {
      const Run r = cli(args);
      QVERIFY2(r.code == 1, qPrintable(args.front() + r.err));
      QVERIFY2(r.err.contains(db + QStringLiteral(": schema version %1, older than this build's %2")
                                       .arg(version)
                                       .arg(latest_schema_version())),
               qPrintable(r.err));
      QVERIFY2(r.err.contains(QStringLiteral("egoreach-cli db init --db ") + db),
               qPrintable(r.err));
      QVERIFY(r.out.isEmpty());
    }
    QVERIFY(!QFile::exists(out));
    QCOMPARE(testing::database_digests(db.toStdString()), before);
    // Migrated once, read as any other.
    QCOMPARE(cli({QStringLiteral("db"), QStringLiteral("init"), QStringLiteral("--db"), db}).code,
             0);
    const Run listed =
        cli({QStringLiteral("patients"), QStringLiteral("list"), QStringLiteral("--db"), db});
    QVERIFY2(listed.code == 0, qPrintable(listed.err));
    QVERIFY2(listed.out.startsWith(QStringLiteral("1\tOLD%1").arg(version)),
             qPrintable(listed.out));
  }
}

void TestCliDb::the_commands_take_a_postgresql_server() {
  using namespace egoreach::db;
  // A password in the address is refused, and not repeated.
  const Run secret =
      cli({QStringLiteral("patients"), QStringLiteral("list"), QStringLiteral("--db"),
           QStringLiteral("postgresql://u:Cli-Secret-3@127.0.0.1:1/d")});
  QCOMPARE(secret.code, 1);
  QVERIFY2(secret.err.contains(QStringLiteral("PGPASSWORD")), qPrintable(secret.err));
  QVERIFY(!secret.err.contains(QStringLiteral("Cli-Secret-3")));
  testing::ScratchDatabase server(Backend::kPostgres);
  EGOREACH_REQUIRE_BACKEND(server);
  const QString address = QString::fromStdString(server.location().argument());
  QVERIFY(address.startsWith(QStringLiteral("postgresql://")));
  Run r = cli({QStringLiteral("db"), QStringLiteral("init"), QStringLiteral("--db"), address});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  QVERIFY2(r.out.contains(QStringLiteral("schema version %1").arg(latest_schema_version())),
           qPrintable(r.out));
  r = cli({QStringLiteral("demo"), QStringLiteral("--db"), address});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  r = cli({QStringLiteral("patients"), QStringLiteral("list"), QStringLiteral("--db"), address});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  const Run on_file =
      cli({QStringLiteral("patients"), QStringLiteral("list"), QStringLiteral("--db"), demo_db_});
  // The same demonstration clinic as on a file: the same patients.
  QCOMPARE(r.out.split(QLatin1Char('\n')).size(), on_file.out.split(QLatin1Char('\n')).size());
  QVERIFY(r.out.split(QLatin1Char('\n')).size() > 2);
}

QTEST_GUILESS_MAIN(TestCliDb)
#include "test_cli_db.moc"
