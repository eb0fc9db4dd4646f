// egoreach-cli instruments list|import and score (SPEC section 8) as real processes: the
// listing's columns and unconfirmed flags, scores as JSON keyed as in the definitions,
// every refused answer naming its item with nothing on standard output, and imports
// that change the listed texts or, when refused, nothing.
#include <QtTest>

#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include "cli_process.h"

using egoreach::testing::CliRun;
using egoreach::testing::run_cli;

namespace {

QJsonObject json_of(const CliRun& r) {
  return QJsonDocument::fromJson(r.out.toUtf8()).object();
}

QString instruments_folder() {
  return QStringLiteral(EGOREACH_BIN_DIR "/../share/egoreach/instruments");
}

QString shipped(const QString& id) {
  QFile f(instruments_folder() + "/" + id + ".instrument");
  if (!f.open(QIODevice::ReadOnly))
    qFatal("no shipped definition %s", qPrintable(id));
  return QString::fromUtf8(f.readAll());
}

void write(const QString& path, const QString& text) {
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly))
    qFatal("cannot write %s", qPrintable(path));
  f.write(text.toUtf8());
}

// The SUS definition in an official wording with a French translation.
QString official_sus() {
  QString out;
  for (const QString& line : shipped("sus").split('\n')) {
    if (line == "wording own") {
      out += "wording official\n";
    } else if (line.startsWith("text en ")) {
      const QString key = line.section(' ', 2, 2);
      out += "text en " + key + " Official " + key + "\n";
      out += "text fr " + key + " Officiel " + key + "\n";
    } else {
      out += line + "\n";
    }
  }
  return out;
}

}  // namespace

class TestCliInstruments : public QObject {
  Q_OBJECT
 private slots:
  void list_prints_every_instrument_with_its_flags();
  void score_prints_every_score_keyed_as_defined();
  void score_refuses_naming_the_item();
  void import_changes_the_texts_or_nothing();
  void definitions_folder_override();
};

void TestCliInstruments::list_prints_every_instrument_with_its_flags() {
  const CliRun r = run_cli({"instruments", "list"});
  QCOMPARE(r.code, 0);
  const QStringList lines = r.out.trimmed().split('\n');
  QCOMPARE(lines.size(), 9);
  QStringList ids;
  for (const QString& line : lines) {
    const QStringList cells = line.split('\t');
    QCOMPARE(cells.size(), 7);
    ids << cells[0];
    QCOMPARE(cells[5], QStringLiteral("own"));
    const bool flagged = cells[0] == "aeq" || cells[0] == "imi";
    QCOMPARE(cells[6].startsWith("unconfirmed: "), flagged);
    if (!flagged)
      QCOMPARE(cells[6], QStringLiteral("-"));
  }
  QCOMPARE(ids, (QStringList{"aeq", "arat", "box_and_block", "characterisation", "detection",
                             "fugl_meyer_ue", "imi", "sus", "veq"}));
  QVERIFY(lines.contains("sus\t1.0\t10\t1..5\tSystem Usability Scale\town\t-"));
  QVERIFY(
      lines.contains("fugl_meyer_ue\t1.0\t33\t0..2\tFugl-Meyer Assessment, upper extremity "
                     "motor\town\t-"));
  QVERIFY(
      r.out.contains("aeq\t1.0\t16\t-3..3\tAvatar Embodiment Questionnaire\town\tunconfirmed: "
                     "response scale"));
  QCOMPARE(run_cli({"instruments"}).code, 2);
  QCOMPARE(run_cli({"instruments", "list", "--color"}).code, 2);
}

void TestCliInstruments::score_prints_every_score_keyed_as_defined() {
  CliRun r = run_cli({"score", "--instrument", "sus", "--answers", "5,2,4,1,3,3,4,2,5,1"});
  QCOMPARE(r.code, 0);
  QCOMPARE(r.out,
           QStringLiteral("{\"instrument\": \"sus\", \"version\": \"1.0\", \"total\": 80}\n"));
  r = run_cli({"score", "--instrument", "veq", "--answers", "7,6,5,4,1,2,3,4,7,7,7,6"});
  QCOMPARE(r.code, 0);
  QJsonObject o = json_of(r);
  QCOMPARE(o.keys(), (QStringList{"agency", "change", "instrument", "ownership", "version"}));
  QCOMPARE(o["ownership"].toDouble(), 5.5);
  QCOMPARE(o["agency"].toDouble(), 2.5);
  QCOMPARE(o["change"].toDouble(), 6.75);
  // ARAT: 3 on a subtest's first item credits the subtest; grip 2 then 0 credits 0.
  r = run_cli({"score", "--instrument", "arat", "--answers", "3,,,,,,2,0,,,1,2,3,1,2,3,3,,"});
  QCOMPARE(r.code, 0);
  o = json_of(r);
  QCOMPARE(o["grasp"].toDouble(), 18.0);
  QCOMPARE(o["grip"].toDouble(), 2.0);
  QCOMPARE(o["pinch"].toDouble(), 12.0);
  QCOMPARE(o["gross_movement"].toDouble(), 9.0);
  QCOMPARE(o["total"].toDouble(), 41.0);
  // The AEQ scores, and on standard error what of it is unconfirmed.
  r = run_cli({"score", "--instrument", "aeq", "--answers", "3,3,3,3,3,3,3,3,3,3,3,3,3,3,3,3"});
  QCOMPARE(r.code, 0);
  QCOMPARE(json_of(r)["embodiment"].toDouble(), 3.0);
  QVERIFY(r.err.contains("unconfirmed: response scale"));
  r = run_cli({"score", "--instrument", "characterisation", "--answers", "70,1,1,0,0"});
  QCOMPARE(r.code, 0);
  QCOMPARE(json_of(r).keys(), (QStringList{"instrument", "version"}));
  r = run_cli({"score", "--instrument", "box_and_block", "--answers", "14,58"});
  QCOMPARE(json_of(r)["left"].toDouble(), 14.0);
  QCOMPARE(json_of(r)["right"].toDouble(), 58.0);
}

void TestCliInstruments::score_refuses_naming_the_item() {
  const std::vector<std::pair<QStringList, QString>> cases = {
      {{"sus", "5,1,5,1,5,1,5,1,5,6"}, "item 'q10': answer 6 is not an integer from 1 to 5"},
      {{"sus", "0,1,5,1,5,1,5,1,5,1"}, "item 'q1': answer 0"},
      {{"sus", "5,1,5,1,5,1,5,1,2.5,1"}, "item 'q9': answer 2.5"},
      {{"sus", "5,1,5,,5,1,5,1,5,1"}, "item 'q4': no answer"},
      {{"sus", "5,1,5,x,5,1,5,1,5,1"}, "item 'q4' (answer 4): 'x' is not a number"},
      {{"sus", "5,1,5"}, "3 answers given, 10 expected"},
      {{"arat", "3,,,2,,,2,0,,,1,2,3,1,2,3,3,,"}, "item 'grasp4': answer 2 contradicts"},
      {{"arat", "2,1,,,,,2,0,,,1,2,3,1,2,3,3,,"}, "item 'grasp3': no answer"},
      {{"box_and_block", "151,3"}, "item 'blocks_left': answer 151"},
      {{"characterisation", "12,1,1,0,0"}, "item 'age': answer 12"},
      {{"nonesuch", "1"}, "unknown instrument 'nonesuch' (known: aeq,"},
  };
  for (const auto& [args, expected] : cases) {
    const CliRun r = run_cli({"score", "--instrument", args[0], "--answers", args[1]});
    QVERIFY2(r.code == 1, qPrintable(args.join(' ')));
    QVERIFY2(r.err.contains(expected), qPrintable(r.err));
    QVERIFY(r.out.isEmpty());
  }
  QCOMPARE(run_cli({"score", "--instrument", "sus"}).code, 2);
  QCOMPARE(run_cli({"score", "--answers", "1"}).code, 2);
}

void TestCliInstruments::import_changes_the_texts_or_nothing() {
  QTemporaryDir dir;
  const QString db = dir.filePath("clinic.sqlite");
  QCOMPARE(run_cli({"db", "init", "--db", db}).code, 0);
  const QString good = dir.filePath("sus-official.instrument");
  write(good, official_sus());
  CliRun r = run_cli({"instruments", "import", good, "--db", db});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  QVERIFY(r.out.contains("imported the texts of instrument 'sus' 1.0 (2 languages)"));
  r = run_cli({"instruments", "list", "--db", db});
  QCOMPARE(r.code, 0);
  QVERIFY(r.out.contains("sus\t1.0\t10\t1..5\tOfficial title\tofficial\t-\n"));
  QVERIFY(r.out.contains("veq\t1.0\t12\t1..7\tVirtual Embodiment Questionnaire\town\t-\n"));
  // Refused: another scoring, an unknown instrument, a malformed or missing file. The
  // listing is the one of the accepted import afterwards.
  const QString official = official_sus();
  const std::vector<std::pair<QString, QString>> refused = {
      {QString(official).replace("plus -25", "plus -20"), "score 'total': formula differs"},
      {QString(official).replace("id sus", "id sus_local"), "'sus_local' is not built in"},
      {QString(official).replace("item q3\n", "item q3 range 1\n"),
       "bad.instrument:14: item 'q3': range needs MIN MAX"},
  };
  const QString bad = dir.filePath("bad.instrument");
  for (const auto& [text, expected] : refused) {
    write(bad, text);
    r = run_cli({"instruments", "import", bad, "--db", db});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(expected), qPrintable(r.err));
    QVERIFY(r.out.isEmpty());
    QVERIFY(run_cli({"instruments", "list", "--db", db}).out.contains("\tOfficial title\t"));
  }
  r = run_cli({"instruments", "import", dir.filePath("absent.instrument"), "--db", db});
  QCOMPARE(r.code, 1);
  QVERIFY(r.err.contains("absent.instrument: cannot open"));
  // Never creates a database.
  r = run_cli({"instruments", "import", good, "--db", dir.filePath("new.sqlite")});
  QCOMPARE(r.code, 1);
  QVERIFY(!QFile::exists(dir.filePath("new.sqlite")));
  QCOMPARE(run_cli({"instruments", "import", "--db", db}).code, 2);
}

void TestCliInstruments::definitions_folder_override() {
  QTemporaryDir empty;
  QProcess p;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("EGOREACH_INSTRUMENTS_DIR", empty.path());
  p.setProcessEnvironment(env);
  p.start(QStringLiteral(EGOREACH_BIN_DIR "/egoreach-cli"), {"instruments", "list"});
  QVERIFY(p.waitForFinished(60000));
  QCOMPARE(p.exitCode(), 1);
  const QString err = QString::fromUtf8(p.readAllStandardError());
  QVERIFY2(err.contains(empty.path() + ": no instrument definitions"), qPrintable(err));
  write(empty.path() + "/veq.instrument", shipped("veq"));
  p.start(QStringLiteral(EGOREACH_BIN_DIR "/egoreach-cli"), {"instruments", "list"});
  QVERIFY(p.waitForFinished(60000));
  QCOMPARE(p.exitCode(), 0);
  QCOMPARE(QString::fromUtf8(p.readAllStandardOutput()).count('\n'), 1);
}

QTEST_GUILESS_MAIN(TestCliInstruments)
#include "test_cli_instruments.moc"
