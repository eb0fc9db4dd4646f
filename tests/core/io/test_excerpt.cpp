// excerpt(): every byte string becomes one short printable line that still says exactly
// what the input began with (checked by decoding the escapes with an independent decoder).
#include <QtTest>

#include <random>
#include <string>

#include "egoreach/core/io/excerpt.h"

using namespace egoreach;

class TestExcerpt : public QObject {
  Q_OBJECT
 private slots:
  void plain_text_is_quoted();
  void control_bytes_are_escaped();
  void long_text_is_cut();
  void any_bytes_give_a_short_printable_quotation_of_the_start();
};

namespace {

// Undoes excerpt's escapes; false on anything excerpt never writes.
bool decode(const std::string& quoted, std::string& bytes, bool& cut) {
  std::string body = quoted;
  cut = body.size() >= 3 && body.compare(body.size() - 3, 3, "...") == 0;
  if (cut)
    body.resize(body.size() - 3);
  if (body.size() < 2 || body.front() != '\'' || body.back() != '\'')
    return false;
  body = body.substr(1, body.size() - 2);
  bytes.clear();
  for (std::size_t i = 0; i < body.size(); ++i) {
    const char c = body[i];
    if (c < 0x20 || c > 0x7e)
      return false;
    if (c != '\\') {
      bytes += c;
      continue;
    }
    if (++i == body.size())
      return false;
    switch (body[i]) {
      case 'n':
        bytes += '\n';
        break;
      case 'r':
        bytes += '\r';
        break;
      case 't':
        bytes += '\t';
        break;
      case '\\':
        bytes += '\\';
        break;
      case 'x': {
        if (i + 2 >= body.size())
          return false;
        const std::string hex = body.substr(i + 1, 2);
        if (hex.find_first_not_of("0123456789abcdef") != std::string::npos)
          return false;
        bytes += static_cast<char>(std::stoi(hex, nullptr, 16));
        i += 2;
        break;
      }
      default:
        return false;
    }
  }
  return true;
}

}  // namespace

void TestExcerpt::plain_text_is_quoted() {
  QCOMPARE(excerpt("Frame Time: 0.0083"), std::string("'Frame Time: 0.0083'"));
  QCOMPARE(excerpt(""), std::string("''"));
}

void TestExcerpt::control_bytes_are_escaped() {
  QCOMPARE(excerpt(std::string("a\nb\tc\rd\\e\x1b[2J\x7f", 14)),
           std::string("'a\\nb\\tc\\rd\\\\e\\x1b[2J\\x7f'"));
  QCOMPARE(excerpt(std::string("\0\xff\xc3\xa9", 4)), std::string("'\\x00\\xff\\xc3\\xa9'"));
}

void TestExcerpt::long_text_is_cut() {
  const std::string forty(40, 'a');
  QCOMPARE(excerpt(forty), "'" + forty + "'");
  QCOMPARE(excerpt(forty + "b"), "'" + forty + "'...");
  QCOMPARE(excerpt("abcdef", 3), std::string("'abc'..."));
}

void TestExcerpt::any_bytes_give_a_short_printable_quotation_of_the_start() {
  std::mt19937_64 random(20240601);
  for (int round = 0; round < 20000; ++round) {
    std::string input(random() % 120, '\0');
    for (char& c : input) {
      // Half of the rounds in printable text, half in arbitrary bytes.
      c = static_cast<char>(round % 2 ? random() % 256 : 0x20 + random() % 95);
    }
    const std::size_t max = random() % 60;
    const std::string out = excerpt(input, max);
    QVERIFY(out.size() <= 2 + 4 * max + 3);
    std::string bytes;
    bool cut = false;
    QVERIFY2(decode(out, bytes, cut), out.c_str());
    QCOMPARE(bytes, input.substr(0, max));
    QCOMPARE(cut, input.size() > max);
  }
}

QTEST_APPLESS_MAIN(TestExcerpt)
#include "test_excerpt.moc"
