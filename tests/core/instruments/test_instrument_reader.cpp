// The definition reader (core/instruments/instrument_reader.h): the shipped definitions
// read with what instruments.md states (item counts, ranges, reversed items, unconfirmed
// facts), and malformed definitions refused with the file, the line and the item or rule
// at fault.
#include <QtTest>

#include "built_in_instruments.h"
#include "egoreach/core/instruments/instrument_reader.h"

using namespace egoreach;
using namespace egoreach::instruments;
using namespace egoreach::test;

namespace {

const char* const kValid = R"(# a comment
egoreach-instrument 1
id demo
version 2.1
kind questionnaire
citation A. Author (2020).
licence CC-BY
wording own
unconfirmed the total
scale 1 5
item a
item b reversed
item c range 0 10
credit a 5 b
score both mean a b
score all sum both c times 2 plus -1
text en title Demo
text en a First
text en b Second
text en c Third
text en anchor.1 Low
text en c.anchor.10 High
text fr a Premier
)";

// kValid with the line holding `from` replaced by `to` (or removed when `to` is empty).
std::string with_line(const std::string& from, const std::string& to) {
  std::string text = kValid;
  const std::size_t at = text.find(from);
  if (at == std::string::npos)
    qFatal("no '%s' in the fixture", from.c_str());
  const std::size_t end = text.find('\n', at);
  text.replace(at, end - at + (to.empty() ? 1 : 0), to);
  return text;
}

std::string error_of(const std::string& text) {
  auto parsed = parse_instrument(text, "demo.instrument");
  return parsed ? std::string() : parsed.error();
}

}  // namespace

class TestInstrumentReader : public QObject {
  Q_OBJECT
 private slots:
  void valid_definition_is_read_completely();
  void shipped_definitions_state_the_published_structure();
  void malformed_definitions_name_file_line_and_item_data();
  void malformed_definitions_name_file_line_and_item();
  void bounded_and_clean_text();
  void file_errors_name_the_file();
};

void TestInstrumentReader::valid_definition_is_read_completely() {
  auto parsed = parse_instrument(kValid, "demo.instrument");
  QVERIFY2(parsed.ok(), parsed.ok() ? "" : parsed.error().c_str());
  const Instrument& in = parsed.value();
  QCOMPARE(in.id, std::string("demo"));
  QCOMPARE(in.version, std::string("2.1"));
  QCOMPARE(in.unconfirmed, std::vector<std::string>{"the total"});
  QCOMPARE(in.items.size(), std::size_t{3});
  QVERIFY(in.items[1].reversed && !in.items[0].reversed);
  QCOMPARE(in.items[2].max, 10);
  QCOMPARE(in.items[0].max, 5);
  QCOMPARE(in.credits.size(), std::size_t{1});
  QCOMPARE(in.scores[1].times, 2.0);
  QCOMPARE(in.scores[1].plus, -1.0);
  QCOMPARE(in.scores[1].operands, (std::vector<std::string>{"both", "c"}));
  QCOMPARE(in.text("fr", "a"), std::string("Premier"));
  QCOMPARE(in.text("fr", "b"), std::string("Second"));  // English when untranslated
  QCOMPARE(in.text("de", "c.anchor.10"), std::string("High"));
  QCOMPARE(in.scale_text(), std::string("mixed"));
  QVERIFY(!in.official_wording);
  // CRLF line ends read alike.
  std::string crlf;
  for (char c : std::string(kValid)) {
    if (c == '\n')
      crlf += '\r';
    crlf += c;
  }
  auto again = parse_instrument(crlf, "crlf.instrument");
  QVERIFY2(again.ok(), again.ok() ? "" : again.error().c_str());
  QCOMPARE(structure_difference(again.value(), in), std::string());
}

void TestInstrumentReader::shipped_definitions_state_the_published_structure() {
  struct Expected {
    const char* id;
    std::size_t items;
    const char* scale;
    int reversed;
    bool unconfirmed;
    InstrumentKind kind;
  };
  const Expected expected[] = {
      {"aeq", 16, "-3..3", 0, true, InstrumentKind::questionnaire},
      {"arat", 19, "0..3", 0, false, InstrumentKind::clinical_scale},
      {"box_and_block", 2, "0..150", 0, false, InstrumentKind::clinical_scale},
      {"characterisation", 5, "mixed", 0, false, InstrumentKind::questionnaire},
      {"detection", 1, "0..1", 0, false, InstrumentKind::questionnaire},
      {"fugl_meyer_ue", 33, "0..2", 0, false, InstrumentKind::clinical_scale},
      {"imi", 23, "1..7", 7, true, InstrumentKind::questionnaire},
      {"sus", 10, "1..5", 5, false, InstrumentKind::questionnaire},
      {"veq", 12, "1..7", 0, false, InstrumentKind::questionnaire},
  };
  QCOMPARE(built_in_catalogue().all().size(), std::size(expected));
  for (const Expected& e : expected) {
    const Instrument& in = built_in(e.id);
    QCOMPARE(in.items.size(), e.items);
    QCOMPARE(in.scale_text(), std::string(e.scale));
    QCOMPARE(static_cast<int>(std::count_if(in.items.begin(), in.items.end(),
                                            [](const Item& i) { return i.reversed; })),
             e.reversed);
    QCOMPARE(!in.unconfirmed.empty(), e.unconfirmed);
    QVERIFY(in.kind == e.kind);
    QVERIFY2(!in.official_wording, e.id);  // our own words, said so
    QVERIFY(!in.citation.empty() && !in.licence.empty());
    QCOMPARE(in.version, std::string("1.0"));
  }
  // SUS: the even items are the reversed ones.
  for (const Item& i : built_in("sus").items)
    QCOMPARE(i.reversed, std::stoi(i.id.substr(1)) % 2 == 0);
  // IMI: 2 of 7, 1 of 6, 2 of 5, 2 of 5 reversed; commercial use needs permission.
  for (const auto& [prefix, count] :
       std::vector<std::pair<std::string, int>>{{"ie", 2}, {"pc", 1}, {"ei", 2}, {"pt", 2}}) {
    int n = 0;
    for (const Item& i : built_in("imi").items)
      n += i.id.rfind(prefix, 0) == 0 && i.reversed;
    QCOMPARE(n, count);
  }
  QVERIFY(built_in("imi").licence.find("commercial") != std::string::npos);
  QCOMPARE(built_in("aeq").unconfirmed.size(), std::size_t{3});
  QVERIFY(built_in("aeq").licence.find("CC-BY") != std::string::npos);
}

void TestInstrumentReader::malformed_definitions_name_file_line_and_item_data() {
  QTest::addColumn<QString>("text");
  QTest::addColumn<QString>("expected");
  const auto row = [](const char* name, const std::string& text, const char* expected) {
    QTest::newRow(name) << QString::fromStdString(text) << QString::fromLatin1(expected);
  };
  row("empty", "", "demo.instrument:1: empty");
  row("no header", with_line("egoreach-instrument 1", ""),
      "demo.instrument:2: expected 'egoreach-instrument 1'");
  row("future format", with_line("egoreach-instrument 1", "egoreach-instrument 2"),
      "demo.instrument:2: expected 'egoreach-instrument 1'");
  row("unknown directive", with_line("licence CC-BY", "licence CC-BY\nweight 3"),
      "demo.instrument:8: unknown directive 'weight'");
  row("id twice", with_line("version 2.1", "id other"), "demo.instrument:4: 'id' given twice");
  row("bad id", with_line("id demo", "id Demo"), "demo.instrument:3: id 'Demo' is not");
  row("no version", with_line("version 2.1", ""), "no 'version' directive");
  row("bad kind", with_line("kind questionnaire", "kind survey"), ":5: kind 'survey'");
  row("bad wording", with_line("wording own", "wording mine"), ":8: wording 'mine'");
  row("empty scale", with_line("scale 1 5", "scale 5 1"), ":10: scale: range 5 1 is empty");
  row("scale not numbers", with_line("scale 1 5", "scale 1 five"), ":10: scale: range");
  row("item without range", with_line("scale 1 5", ""), ":10: item 'a': no range");
  row("item range empty", with_line("item c range 0 10", "item c range 3 2"),
      ":13: item 'c': range 3 2 is empty");
  row("item range huge", with_line("item c range 0 10", "item c range 0 1000000"),
      ":13: item 'c': range beyond");
  row("item unknown word", with_line("item b reversed", "item b inverted"),
      ":12: item 'b': unknown word 'inverted'");
  row("item twice", with_line("item b reversed", "item a"), ":12: item 'a': id already used");
  row("item after scores", with_line("text en title Demo", "item d\ntext en title Demo"),
      ":17: item 'd': declared after the scores");
  row("credit unknown item", with_line("credit a 5 b", "credit z 5 b"),
      ":14: credit on item 'z': 'z' is not an item");
  row("credit value off range", with_line("credit a 5 b", "credit a 6 b"),
      ":14: credit on item 'a': value '6' is not on the item's range");
  row("credit itself", with_line("credit a 5 b", "credit a 5 a"),
      ":14: credit on item 'a': credits itself");
  row("credit unknown target", with_line("credit a 5 b", "credit a 5 q"), "'q' is not an item");
  row("score unknown operand", with_line("score both mean a b", "score both mean a x"),
      ":15: score 'both': 'x' is neither an item nor a score defined above");
  row("score forward reference", with_line("score both mean a b", "score both mean a b all"),
      ":15: score 'both': 'all'");
  row("score bad aggregate", with_line("score both mean a b", "score both median a b"),
      ":15: score 'both': 'median' is not sum or mean");
  row("score no operands", with_line("score both mean a b", "score both mean times 2"),
      ":15: score 'both': no operands");
  row("score operand twice", with_line("score both mean a b", "score both mean a a"),
      ":15: score 'both': operand 'a' listed twice");
  row("score bad number",
      with_line("score all sum both c times 2 plus -1", "score all sum both c times x"),
      ":16: score 'all': 'x' after 'times' is not a finite number");
  row("score infinite number",
      with_line("score all sum both c times 2 plus -1", "score all sum both c times inf"),
      ":16: score 'all': 'inf' after 'times'");
  row("score transform twice",
      with_line("score all sum both c times 2 plus -1", "score all sum both c times 2 times 3"),
      ":16: score 'all': 'times' needs one number, once");
  row("score id clash", with_line("score both mean a b", "score a mean a b"),
      ":15: score 'a': id already used");
  row("text unknown key", with_line("text fr a Premier", "text fr z Premier"),
      ":23: text fr: key 'z' is not title");
  row("text bad language", with_line("text fr a Premier", "text french a Premier"),
      ":23: text: language 'french'");
  row("anchor off scale", with_line("text en anchor.1 Low", "text en anchor.9 Low"),
      ":21: text en anchor.9: anchor '9' is not a value of the scale");
  row("item anchor off range", with_line("text en c.anchor.10 High", "text en c.anchor.11 High"),
      ":22: text en c.anchor.11: anchor '11' is not a value of the item's range");
  row("text twice", with_line("text fr a Premier", "text en a Again"),
      ":23: text en a given twice");
  row("no English text", with_line("text en b Second", ""),
      "demo.instrument:12: item 'b': no English text");
  row("no title", with_line("text en title Demo", ""), "no English title");
  row("no items",
      "egoreach-instrument 1\nid x\nversion 1\nkind questionnaire\ncitation c\nlicence l\nwording "
      "own\n",
      ":8: no items");
}

void TestInstrumentReader::malformed_definitions_name_file_line_and_item() {
  QFETCH(QString, text);
  QFETCH(QString, expected);
  const std::string e = error_of(text.toStdString());
  QVERIFY2(!e.empty(), "accepted");
  QVERIFY2(e.find(expected.toStdString()) != std::string::npos, e.c_str());
  QVERIFY2(e.rfind("demo.instrument:", 0) == 0, e.c_str());
}

void TestInstrumentReader::bounded_and_clean_text() {
  QVERIFY(error_of(with_line("text en a First", "text en a Fi\x01rst")).find(":18: text en 'a'") !=
          std::string::npos);
  QVERIFY(!error_of(with_line("text en a First", "text en a Fi\xffrst")).empty());
  QVERIFY(!error_of(with_line("text en a First", "text en a Fi\xc3")).empty());
  QVERIFY(!error_of(with_line("text en a First", "text en a Fi\trst")).empty());
  QVERIFY(error_of(with_line("text en a First", "text en a Caf\xc3\xa9 \xe2\x82\xac")).empty());
  const std::string long_line = "text en a " + std::string(kMaxDefinitionLineBytes, 'x');
  QVERIFY(error_of(with_line("text en a First", long_line)).find(":18: line longer than 16 KiB") !=
          std::string::npos);
  std::string huge = kValid;
  while (huge.size() <= kMaxDefinitionBytes)
    huge += "# padding padding padding padding padding padding padding padding padding\n";
  QVERIFY(error_of(huge).find("larger than 1 MiB") != std::string::npos);
}

void TestInstrumentReader::file_errors_name_the_file() {
  QTemporaryDir dir;
  const std::string path = dir.filePath(QStringLiteral("bad.instrument")).toStdString();
  QFile f(QString::fromStdString(path));
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(with_line("item b reversed", "item b range 1").c_str());
  f.close();
  auto read = read_instrument_file(path);
  QVERIFY(!read.ok());
  QVERIFY2(read.error().rfind(path + ":12: item 'b'", 0) == 0, read.error().c_str());
  auto missing = read_instrument_file(path + ".absent");
  QVERIFY(!missing.ok());
  QVERIFY(missing.error().find("cannot open") != std::string::npos);
  QVERIFY(!read_instrument_file(dir.path().toStdString()).ok());
}

QTEST_APPLESS_MAIN(TestInstrumentReader)
#include "test_instrument_reader.moc"
