#pragma once
// Reading a text input within bounds. Every reader of a user's file (BVH, body
// calibration, trajectory CSV) reads it through read_text_file, so that no input, however
// hostile (a device such as /dev/zero, a 2 GB file without a line break), makes a command
// hold more than its limits in memory: a regular file larger than max_file_bytes is refused
// before anything is read, and any input is refused as soon as it grows past
// max_file_bytes or one of its lines past max_line_bytes. Lines end with '\n' (a '\r'
// before it counts as part of the line). Errors name the file, and the line for a line
// that is too long: "<file>:<line>: line longer than 1 MiB".

#include <cstddef>
#include <string>
#include <string_view>

#include "egoreach/core/result.h"

namespace egoreach {

struct TextLimits {
  std::size_t max_file_bytes = 0;
  std::size_t max_line_bytes = 0;  // without the line break
  std::string_view kind;           // for messages: "a BVH file"
};

// Regular files, devices and pipes (/dev/stdin, a shell's <(...)) are read alike; a folder
// is refused.
Result<std::string> read_text_file(const std::string& path, const TextLimits& limits);

// The same limits on text already in memory (what the parsers check, so that parsing a
// string obeys the bounds reading a file does).
Status check_text_limits(std::string_view text, std::string_view source, const TextLimits& limits);

// "512 MiB", "4 KiB", "100 bytes": sizes in messages.
std::string describe_bytes(std::size_t bytes);

}  // namespace egoreach
