#pragma once
// A short, safe quotation of user input for an error message: whatever a file or an
// option holds (a megabyte without a line break, terminal escape sequences, NUL bytes),
// the message stays one short printable line.

#include <cstddef>
#include <string>
#include <string_view>

namespace egoreach {

inline constexpr std::size_t kExcerptMaxBytes = 40;

// The first `max_bytes` bytes of `text` between single quotes, every byte outside
// printable ASCII (0x20-0x7e) written as an escape (\n, \r, \t, \xNN), and "..." after the
// closing quote when `text` was longer: excerpt("ab\x1b[2J") == "'ab\\x1b[2J'".
std::string excerpt(std::string_view text, std::size_t max_bytes = kExcerptMaxBytes);

}  // namespace egoreach
