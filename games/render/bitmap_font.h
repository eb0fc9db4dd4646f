#pragma once
// The panel's font: printable ASCII as 5 x 7 pixel glyphs, each in a 6 x 8 cell (a column
// and a row of spacing), drawn from a texture atlas with nearest-pixel sampling so the
// letters stay sharp at any distance. Built into the program: no font file to find.
// Characters outside printable ASCII show as '?'.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace egoreach::render {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kCellWidth = 6;
inline constexpr int kCellHeight = 8;
inline constexpr int kAtlasColumns = 16;
inline constexpr int kAtlasRows = 6;  // codes 32 to 127
inline constexpr int kAtlasWidth = kAtlasColumns * kCellWidth;
inline constexpr int kAtlasHeight = kAtlasRows * kCellHeight;

// The code drawn for `c`: c itself when printable ASCII, '?' otherwise.
char printable(char c);
// True when pixel (x, y) of the glyph of `c` is set; x from the left, y from the top,
// inside kGlyphWidth x kGlyphHeight (false outside).
bool glyph_pixel(char c, int x, int y);
// The atlas, kAtlasWidth x kAtlasHeight bytes (255 set, 0 clear), the top row first; the
// glyph of code c fills the upper left kGlyphWidth x kGlyphHeight of cell
// ((c - 32) % kAtlasColumns, (c - 32) / kAtlasColumns).
std::vector<std::uint8_t> font_atlas();

// UTF-8 text as the font can draw it: the accented letters of the Latin-1 range as their
// base letters (e for é, ss for ß, ae for æ; oe for œ), typographic quotes, dashes, the
// ellipsis and the no-break space as their ASCII forms, and any other character (or a
// malformed byte) as one '?', so that an imported French, German or Italian wording reads
// and wraps by its characters, not its bytes.
std::string to_font_text(std::string_view utf8);

// `text` broken into lines of at most max_chars characters, at spaces where it can (a word
// longer than a line is cut). Precondition: max_chars > 0.
std::vector<std::string> wrap_text(std::string_view text, int max_chars);

}  // namespace egoreach::render
