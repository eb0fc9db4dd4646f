// Imported instrument definitions (db/instrument_definitions.h), on SQLite and
// PostgreSQL: an official wording with translations is stored, audited and replaces the
// texts and not a single score; a malformed file, another structure or scoring, another
// version, an instrument that is not built in, or a user who is not an administrator
// writes nothing, and a stored definition is never replaced by a refused one.
#include <QtTest>

#include <QSqlQuery>
#include <sstream>

#include "db_test_support.h"
#include "egoreach/core/instruments/catalogue.h"
#include "egoreach/core/instruments/scoring.h"
#include "egoreach/db/audit_log.h"
#include "egoreach/db/instrument_definitions.h"

using namespace egoreach;
using namespace egoreach::db;
using namespace egoreach::db::testing;

Q_DECLARE_METATYPE(egoreach::db::Backend)

namespace {

void backends() {
  QTest::addColumn<Backend>("backend");
  QTest::newRow("sqlite") << Backend::kSqlite;
  QTest::newRow("postgresql") << Backend::kPostgres;
}

const instruments::Catalogue& built_in() {
  static const instruments::Catalogue c = [] {
    auto loaded = instruments::load_default_catalogue();
    if (!loaded)
      qFatal("%s", loaded.error().c_str());
    return std::move(loaded).value();
  }();
  return c;
}

// The shipped VEQ definition with its English texts tagged `tag` and an Italian copy of
// each, under the official wording.
std::string official_veq(const std::string& tag) {
  const std::string folder = instruments::default_instrument_folder();
  std::istringstream in(read_file(folder + "/veq.instrument"));
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (line == "wording own") {
      out += "wording official\n";
    } else if (line.rfind("text en ", 0) == 0) {
      const std::string key = line.substr(8, line.find(' ', 8) - 8);
      out += "text en " + key + " " + tag + " " + key + "\n";
      out += "text it " + key + " " + tag + "-it " + key + "\n";
    } else {
      out += line + "\n";
    }
  }
  return out;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos)
    qFatal("no '%s'", from.c_str());
  return text.replace(at, from.size(), to);
}

int stored_rows(const Database& db) {
  QSqlQuery q(db.connection());
  if (!q.exec(QStringLiteral("SELECT count(*) FROM instrument_definitions")) || !q.next())
    qFatal("cannot count the stored definitions");
  return q.value(0).toInt();
}

std::string veq_title(const Database& db) {
  auto applied = InstrumentDefinitionRepository(db).apply(therapist(), built_in());
  if (!applied)
    qFatal("%s", applied.error().c_str());
  return applied.value().find("veq")->text("it", "title");
}

}  // namespace

class TestInstrumentDefinitions : public QObject {
  Q_OBJECT
 private slots:
  void official_wording_is_stored_and_changes_only_texts_data() { backends(); }
  void official_wording_is_stored_and_changes_only_texts();
  void refused_imports_write_nothing_data() { backends(); }
  void refused_imports_write_nothing();
};

void TestInstrumentDefinitions::official_wording_is_stored_and_changes_only_texts() {
  QFETCH(Backend, backend);
  ScratchDatabase scratch(backend);
  EGOREACH_REQUIRE_BACKEND(scratch);
  auto db = Database::open(scratch.location());
  QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
  InstrumentDefinitionRepository repo(db.value());
  const Principal admin = Principal::local_operator();
  auto first = repo.import(admin, built_in(), official_veq("FIRST"), "veq-official.instrument");
  QVERIFY2(first.ok(), first.ok() ? "" : first.error().c_str());
  QCOMPARE(veq_title(db.value()), std::string("FIRST-it title"));
  auto applied = repo.apply(therapist(), built_in());
  QVERIFY(applied.ok());
  const instruments::Instrument& veq = *applied.value().find("veq");
  QVERIFY(veq.official_wording);
  QCOMPARE(veq.text("en", "ow1"), std::string("FIRST ow1"));
  QCOMPARE(instruments::structure_difference(veq, *built_in().find("veq")), std::string());
  // Every answer set of a 1-7 scale over the first factor, the rest fixed: same scores.
  for (int a = 1; a <= 7; ++a) {
    for (int b = 1; b <= 7; ++b) {
      instruments::Answers answers;
      for (const instruments::Item& item : veq.items)
        answers[item.id] = (item.id == "ow1" ? a : item.id == "ag3" ? b : 4);
      auto imported = instruments::score_answers(veq, answers);
      auto original = instruments::score_answers(*built_in().find("veq"), answers);
      QVERIFY(imported.ok() && original.ok());
      for (std::size_t k = 0; k < original.value().scores.size(); ++k)
        QCOMPARE(imported.value().scores[k].value, original.value().scores[k].value);
    }
  }
  // Other instruments keep their built-in texts.
  QCOMPARE(applied.value().find("sus")->texts, built_in().find("sus")->texts);
  // A second import is used from then on; the first is kept.
  QVERIFY(repo.import(admin, built_in(), official_veq("SECOND"), "veq-2.instrument").ok());
  QCOMPARE(veq_title(db.value()), std::string("SECOND-it title"));
  QCOMPARE(stored_rows(db.value()), 2);
  auto listed = repo.list(therapist());
  QVERIFY(listed.ok());
  QCOMPARE(listed.value().size(), std::size_t{1});
  QCOMPARE(listed.value().front().source, std::string("veq-2.instrument"));
  QCOMPARE(listed.value().front().instrument_version, std::string("1.0"));
  // Audited, naming the instrument and the file.
  auto log = AuditLog(db.value()).list(admin);
  QVERIFY(log.ok());
  int imports = 0;
  for (const AuditEntry& e : log.value()) {
    if (e.table_name == "instrument_definitions") {
      ++imports;
      QVERIFY(e.details.find("instrument 'veq' 1.0") != std::string::npos);
      QVERIFY(e.details.find("official wording") != std::string::npos);
    }
  }
  QCOMPARE(imports, 2);
}

void TestInstrumentDefinitions::refused_imports_write_nothing() {
  QFETCH(Backend, backend);
  ScratchDatabase scratch(backend);
  EGOREACH_REQUIRE_BACKEND(scratch);
  auto db = Database::open(scratch.location());
  QVERIFY2(db.ok(), db.ok() ? "" : db.error().c_str());
  InstrumentDefinitionRepository repo(db.value());
  const Principal admin = Principal::local_operator();
  QVERIFY(repo.import(admin, built_in(), official_veq("GOOD"), "good.instrument").ok());
  const std::string good = official_veq("BAD");
  struct Case {
    std::string text;
    Principal who;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {replaced(good, "item ow3", "item ow3 range 1 5"), admin, "item 'ow3': range differs"},
      {replaced(good, "score change mean ch1 ch2 ch3 ch4", "score change sum ch1 ch2 ch3 ch4"),
       admin, "score 'change': formula differs"},
      {replaced(good, "item ch4", "item ch4 reversed"), admin, "item 'ch4': reversed differs"},
      {replaced(good, "version 1.0", "version 2.0"), admin, "version 2.0 is not the built-in"},
      {replaced(good, "id veq", "id veq_clinic"), admin, "'veq_clinic' is not built in"},
      {replaced(good, "item ag2", "item ag2 weighted"), admin,
       "bad.instrument:15: item 'ag2': unknown word 'weighted'"},
      {good.substr(0, good.size() / 2), admin, "bad.instrument:"},
      {good, therapist(), "permission denied"},
      {good, kiosk(1), "permission denied"},
  };
  for (const Case& c : cases) {
    auto refused = repo.import(c.who, built_in(), c.text, "bad.instrument");
    QVERIFY2(!refused.ok(), c.expected.c_str());
    QVERIFY2(refused.error().find(c.expected) != std::string::npos, refused.error().c_str());
    QCOMPARE(stored_rows(db.value()), 1);
    QCOMPARE(veq_title(db.value()), std::string("GOOD-it title"));
  }
}

QTEST_GUILESS_MAIN(TestInstrumentDefinitions)
#include "test_instrument_definitions.moc"
