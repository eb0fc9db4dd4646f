// The panel's built-in font: every printable ASCII character has a glyph of its own (none
// blank but the space, no two alike), the atlas holds exactly those pixels with a clear
// column and row of spacing around each, anything else shows as '?'; UTF-8 text (an imported
// translation) is drawn with accented letters as their base letters (against Unicode's own
// decomposition), typographic punctuation as ASCII and one '?' per other character or
// malformed byte; and text wraps into
// lines that fit, keep every word in order, break at spaces and cut only words longer than
// a line, greedily (a line ends only when the next word would not fit).
#include <QtTest>

#include <random>
#include <set>
#include <string>
#include <vector>

#include "render/bitmap_font.h"

using namespace egoreach::render;

namespace {

std::vector<std::string> words_of(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  for (const char c : text) {
    if (c == ' ') {
      if (!word.empty())
        words.push_back(word);
      word.clear();
    } else {
      word += c;
    }
  }
  if (!word.empty())
    words.push_back(word);
  return words;
}

}  // namespace

class TestBitmapFont : public QObject {
  Q_OBJECT
 private slots:
  void every_printable_character_has_its_own_glyph();
  void the_atlas_holds_the_glyphs_with_spacing();
  void other_characters_show_as_a_question_mark();
  void utf8_text_reads_in_the_font();
  void wrapping_examples();
  void wrapping_keeps_every_word_and_fits_every_line();
};

void TestBitmapFont::every_printable_character_has_its_own_glyph() {
  std::set<std::string> seen;
  for (int c = ' '; c <= '~'; ++c) {
    std::string bits;
    int set = 0;
    for (int y = 0; y < kGlyphHeight; ++y)
      for (int x = 0; x < kGlyphWidth; ++x) {
        const bool on = glyph_pixel(static_cast<char>(c), x, y);
        bits += on ? '#' : '.';
        set += on ? 1 : 0;
      }
    if (c == ' ')
      QCOMPARE(set, 0);
    else
      QVERIFY2(set > 0, qPrintable(QString("glyph '%1' is blank").arg(QChar(c))));
    QVERIFY2(seen.insert(bits).second,
             qPrintable(QString("glyph '%1' repeats another").arg(QChar(c))));
    // Outside the glyph's box nothing is set.
    QVERIFY(!glyph_pixel(static_cast<char>(c), -1, 0));
    QVERIFY(!glyph_pixel(static_cast<char>(c), kGlyphWidth, 0));
    QVERIFY(!glyph_pixel(static_cast<char>(c), 0, kGlyphHeight));
  }
  // A few shapes a reader relies on: the bar of 'I', the crossbar of 'A', the dot of '!'.
  for (int y = 1; y < 6; ++y)
    QVERIFY(glyph_pixel('I', 2, y));
  for (int x = 0; x < 5; ++x)
    QVERIFY(glyph_pixel('A', x, 3));
  QVERIFY(glyph_pixel('!', 2, 6) && !glyph_pixel('!', 2, 5));
}

void TestBitmapFont::the_atlas_holds_the_glyphs_with_spacing() {
  const std::vector<std::uint8_t> atlas = font_atlas();
  QCOMPARE(atlas.size(), static_cast<std::size_t>(kAtlasWidth * kAtlasHeight));
  for (int y = 0; y < kAtlasHeight; ++y) {
    for (int x = 0; x < kAtlasWidth; ++x) {
      const int cell = (y / kCellHeight) * kAtlasColumns + x / kCellWidth;
      const int gx = x % kCellWidth, gy = y % kCellHeight;
      const int code = ' ' + cell;
      const bool expected = code <= '~' && glyph_pixel(static_cast<char>(code), gx, gy);
      const std::uint8_t v = atlas[static_cast<std::size_t>(y * kAtlasWidth + x)];
      QVERIFY(v == 0 || v == 255);
      QCOMPARE(v == 255, expected);
    }
  }
}

void TestBitmapFont::other_characters_show_as_a_question_mark() {
  for (const char c : {'\0', '\t', '\n', '\x7f', static_cast<char>(0xC3), static_cast<char>(0xA9)})
    QCOMPARE(printable(c), '?');
  for (int c = ' '; c <= '~'; ++c)
    QCOMPARE(printable(static_cast<char>(c)), static_cast<char>(c));
}

void TestBitmapFont::utf8_text_reads_in_the_font() {
  QCOMPARE(to_font_text("Le corps virtuel \xC3\xA9tait \xC3\xA0 moi"),
           std::string("Le corps virtuel etait a moi"));
  QCOMPARE(to_font_text("Gr\xC3\xB6\xC3\x9F"
                        "e, perch\xC3\xA9, \xC5\x93uvre"),
           std::string("Grosse, perche, oeuvre"));
  QCOMPARE(to_font_text("l\xE2\x80\x99"
                        "avatar \xC2\xAB"
                        "oui\xC2\xBB \xE2\x80\x94 fin\xE2\x80\xA6"),
           std::string("l'avatar \"oui\" - fin..."));
  // One '?' per character the font lacks (the euro sign, an emoji), per malformed byte.
  QCOMPARE(to_font_text("5 \xE2\x82\xAC \xF0\x9F\x98\x80!"), std::string("5 ? ?!"));
  QCOMPARE(to_font_text("a\x80"
                        "b\xC3"),
           std::string("a?b?"));
  QCOMPARE(to_font_text("tab\there"), std::string("tab?here"));
  // Every letter of U+00C0..U+00FF that Unicode decomposes reads as its base letter.
  for (char16_t code = 0xC0; code <= 0xFF; ++code) {
    const QString letter(QChar(static_cast<ushort>(code)));
    const std::string drawn = to_font_text(letter.toUtf8().toStdString());
    QVERIFY(!drawn.empty());
    for (char c : drawn)
      QVERIFY(c >= ' ' && c <= '~' && c != '?');
    const QString decomposed = letter.normalized(QString::NormalizationForm_D);
    if (decomposed.size() > 1)
      QCOMPARE(drawn, std::string(1, decomposed.at(0).toLatin1()));
  }
}

void TestBitmapFont::wrapping_examples() {
  QCOMPARE(wrap_text("Did the movements you saw exactly correspond", 16),
           (std::vector<std::string>{"Did the", "movements you", "saw exactly", "correspond"}));
  QCOMPARE(wrap_text("  two   spaces  ", 20), (std::vector<std::string>{"two spaces"}));
  QCOMPARE(wrap_text("abcdefghij", 4), (std::vector<std::string>{"abcd", "efgh", "ij"}));
  QCOMPARE(wrap_text("a abcdefghij", 4), (std::vector<std::string>{"a", "abcd", "efgh", "ij"}));
  QVERIFY(wrap_text("", 10).empty());
  QVERIFY(wrap_text("   ", 10).empty());
}

void TestBitmapFont::wrapping_keeps_every_word_and_fits_every_line() {
  std::mt19937 rng(20261216);
  for (int run = 0; run < 3000; ++run) {
    const int width = 1 + static_cast<int>(rng() % 40);
    std::string text;
    const int words = static_cast<int>(rng() % 30);
    for (int w = 0; w < words; ++w) {
      text.append(1 + rng() % 3, ' ');
      const int length = 1 + static_cast<int>(rng() % 15);
      for (int k = 0; k < length; ++k)
        text += static_cast<char>('a' + rng() % 26);
    }
    const std::vector<std::string> lines = wrap_text(text, width);
    // Every line fits, none is empty or padded, spaces are single.
    std::vector<std::string> pieces;
    for (const std::string& line : lines) {
      QVERIFY(!line.empty() && static_cast<int>(line.size()) <= width);
      QVERIFY(line.front() != ' ' && line.back() != ' ');
      QVERIFY(line.find("  ") == std::string::npos);
      for (const std::string& w : words_of(line))
        pieces.push_back(w);
    }
    // The words come back in order: a word longer than a line as consecutive cuts of the
    // line's width, each starting a line.
    std::vector<std::string> expected;
    for (const std::string& w : words_of(text)) {
      for (std::size_t at = 0; at < w.size(); at += static_cast<std::size_t>(width))
        expected.push_back(w.substr(at, static_cast<std::size_t>(width)));
    }
    QCOMPARE(pieces, expected);
    // Greedy: a line ends only because the next line's first word would not fit after it.
    for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
      const std::string first = words_of(lines[i + 1]).front();
      QVERIFY(static_cast<int>(lines[i].size() + 1 + first.size()) > width);
    }
  }
}

QTEST_APPLESS_MAIN(TestBitmapFont)
#include "test_bitmap_font.moc"
