// The catalogue (core/instruments/catalogue.h): every shipped definition loads, where the
// build finds them, and an imported definition with the official wording and
// translations changes the texts and not a single score, while any change of structure
// or scoring is refused naming what differs.
#include <QtTest>

#include <cstdlib>
#include <fstream>
#include <random>

#include "../support/file_fixtures.h"
#include "built_in_instruments.h"
#include "egoreach/core/instruments/instrument_reader.h"
#include "egoreach/core/instruments/scoring.h"

using namespace egoreach;
using namespace egoreach::instruments;
using namespace egoreach::test;

namespace {

std::string shipped_text(const std::string& id) {
  return file_content(std::string(EGOREACH_INSTRUMENTS_SOURCE_DIR) + "/" + id + ".instrument");
}

// The shipped definition with every text replaced (an "official" wording, tagged so the
// test can see it) and French and German translations, as a clinic would import it.
std::string official_wording_of(const std::string& id) {
  std::string out;
  std::istringstream in(shipped_text(id));
  for (std::string line; std::getline(in, line);) {
    if (line == "wording own") {
      out += "wording official\n";
    } else if (line.rfind("text en ", 0) == 0) {
      const std::size_t key_end = line.find(' ', 8);
      const std::string key = line.substr(8, key_end - 8);
      out += "text en " + key + " OFFICIAL " + key + "\n";
      out += "text fr " + key + " OFFICIEL " + key + "\n";
      out += "text de " + key + " AMTLICH " + key + "\n";
    } else {
      out += line + "\n";
    }
  }
  return out;
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos)
    qFatal("no '%s'", from.c_str());
  return text.replace(at, from.size(), to);
}

}  // namespace

class TestCatalogue : public QObject {
  Q_OBJECT
 private slots:
  void shipped_definitions_load_and_are_found();
  void official_wording_changes_texts_not_a_single_score();
  void changed_structure_or_scoring_is_refused();
  void folder_errors();
};

void TestCatalogue::shipped_definitions_load_and_are_found() {
  const Catalogue& c = built_in_catalogue();
  QVERIFY(c.find("sus") != nullptr);
  QVERIFY(c.find("nope") == nullptr);
  auto missing = c.lookup("nope");
  QVERIFY(!missing.ok());
  QVERIFY(missing.error().find("known: aeq, arat, box_and_block") != std::string::npos);
  // The build copies the same files where the executables look (CTest sets the override
  // to that folder, <build>/share/egoreach/instruments).
  const char* env = std::getenv("EGOREACH_INSTRUMENTS_DIR");
  if (env == nullptr)
    QSKIP("EGOREACH_INSTRUMENTS_DIR is not set (run through ctest)");
  QCOMPARE(default_instrument_folder(), std::string(env));
  auto copied = load_default_catalogue();
  QVERIFY2(copied.ok(), copied.ok() ? "" : copied.error().c_str());
  QCOMPARE(copied.value().all().size(), c.all().size());
  for (const Instrument& in : c.all()) {
    QCOMPARE(structure_difference(*copied.value().find(in.id), in), std::string());
    QCOMPARE(copied.value().find(in.id)->texts, in.texts);
  }
  ::unsetenv("EGOREACH_INSTRUMENTS_DIR");
  // Without the override: next to the executable's folder.
  QVERIFY(default_instrument_folder().ends_with("/share/egoreach/instruments"));
  ::setenv("EGOREACH_INSTRUMENTS_DIR", env, 1);
}

void TestCatalogue::official_wording_changes_texts_not_a_single_score() {
  std::mt19937 rng(5);
  for (const Instrument& original : built_in_catalogue().all()) {
    auto imported = parse_instrument(official_wording_of(original.id), original.id + "-official");
    QVERIFY2(imported.ok(), imported.ok() ? "" : imported.error().c_str());
    auto merged = with_imported_texts(original, imported.value());
    QVERIFY2(merged.ok(), merged.ok() ? "" : merged.error().c_str());
    const Instrument& m = merged.value();
    QVERIFY(m.official_wording);
    QCOMPARE(m.text("fr", "title"), "OFFICIEL title");
    QCOMPARE(m.text("en", m.items.front().id), "OFFICIAL " + m.items.front().id);
    QCOMPARE(m.text("it", m.items.front().id), "OFFICIAL " + m.items.front().id);
    QCOMPARE(structure_difference(m, original), std::string());
    // Not a single score changes, on random answers (ARAT's first items at 3 or 0 often,
    // so its credits fire).
    for (int n = 0; n < 2000; ++n) {
      Answers a;
      for (const Item& item : original.items) {
        const int r = std::uniform_int_distribution<int>(0, 3)(rng);
        a[item.id] = r == 0   ? item.min
                     : r == 1 ? item.max
                              : std::uniform_int_distribution<int>(item.min, item.max)(rng);
      }
      // Random ARAT answers often contradict a credit: refused alike.
      const auto before = score_answers(original, a);
      const auto after = score_answers(m, a);
      QCOMPARE(after.ok(), before.ok());
      if (!before.ok()) {
        QCOMPARE(after.error(), before.error());
        continue;
      }
      QCOMPARE(before.value().scores.size(), after.value().scores.size());
      for (std::size_t k = 0; k < before.value().scores.size(); ++k) {
        QCOMPARE(after.value().scores[k].id, before.value().scores[k].id);
        QCOMPARE(after.value().scores[k].value, before.value().scores[k].value);
      }
    }
    Catalogue c = built_in_catalogue();
    QVERIFY(c.apply_imported_texts(imported.value()).ok());
    QCOMPARE(c.find(original.id)->text("de", "title"), "AMTLICH title");
  }
}

void TestCatalogue::changed_structure_or_scoring_is_refused() {
  const std::string official = official_wording_of("sus");
  const Instrument& sus = built_in("sus");
  const std::vector<std::pair<std::string, std::string>> changes = {
      {"item q2 reversed", "item q2"},
      {"scale 1 5", "scale 1 6"},
      {"times 2.5 plus -25", "times 2.5 plus -20"},
      {"score total sum q1 q2", "score total mean q1 q2"},
      {"version 1.0", "version 1.1"},
      {"item q10 reversed", "item q10 reversed\nitem q11"},
      {"licence Free", "licence Not free"},
  };
  const std::vector<std::string> expected = {"item 'q2': reversed differs",
                                             "item 'q1': range differs",
                                             "score 'total': formula differs",
                                             "score 'total': formula differs",
                                             "version 1.1 differs",
                                             "11 items differ from 10",
                                             "licence differs"};
  for (std::size_t k = 0; k < changes.size(); ++k) {
    std::string text = replace_once(official, changes[k].first, changes[k].second);
    if (k == 5)
      text += "text en q11 An eleventh item\n";
    auto changed = parse_instrument(text, "changed.instrument");
    QVERIFY2(changed.ok(), changed.ok() ? "" : changed.error().c_str());
    auto merged = with_imported_texts(sus, changed.value());
    QVERIFY2(!merged.ok(), changes[k].second.c_str());
    QVERIFY2(merged.error().find(expected[k]) != std::string::npos, merged.error().c_str());
    Catalogue c = built_in_catalogue();
    QVERIFY(!c.apply_imported_texts(changed.value()).ok());
    QCOMPARE(c.find("sus")->texts, sus.texts);  // the refused import changed nothing
  }
  auto unknown = parse_instrument(replace_once(official, "id sus", "id sus_custom"), "custom");
  QVERIFY(unknown.ok());
  Catalogue c = built_in_catalogue();
  QVERIFY(c.apply_imported_texts(unknown.value()).error().find("not built in") !=
          std::string::npos);
}

void TestCatalogue::folder_errors() {
  QTemporaryDir dir;
  const std::string folder = dir.path().toStdString();
  auto empty = load_catalogue(folder);
  QVERIFY(!empty.ok());
  QVERIFY(empty.error().find("no instrument definitions") != std::string::npos);
  QVERIFY(!load_catalogue(folder + "/absent").ok());
  std::ofstream(folder + "/sus.instrument") << shipped_text("sus");
  std::ofstream(folder + "/notes.txt") << "not a definition";
  auto one = load_catalogue(folder);
  QVERIFY2(one.ok(), one.ok() ? "" : one.error().c_str());
  QCOMPARE(one.value().all().size(), std::size_t{1});
  std::ofstream(folder + "/sus2.instrument") << shipped_text("sus");
  auto twice = load_catalogue(folder);
  QVERIFY(!twice.ok());
  QVERIFY(twice.error().find("defined twice") != std::string::npos);
  std::filesystem::remove(folder + "/sus2.instrument");
  std::ofstream(folder + "/broken.instrument")
      << replace_once(shipped_text("veq"), "item ag2", "item ag2 range 9 1");
  auto broken = load_catalogue(folder);
  QVERIFY(!broken.ok());
  QVERIFY2(broken.error().find("broken.instrument:") != std::string::npos &&
               broken.error().find("item 'ag2': range 9 1 is empty") != std::string::npos,
           broken.error().c_str());
}

QTEST_APPLESS_MAIN(TestCatalogue)
#include "test_catalogue.moc"
