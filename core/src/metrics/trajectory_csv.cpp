#include "egoreach/core/metrics/trajectory_csv.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>

#include "egoreach/core/io/excerpt.h"
#include "egoreach/core/io/input_bounds.h"
#include "egoreach/core/io/text_file.h"

namespace egoreach::metrics {
namespace {

constexpr TextLimits kTrajectoryTextLimits{kTrajectoryCsvMaxFileBytes, kTrajectoryCsvMaxLineBytes,
                                           "a trajectory file"};

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos)
    return {};
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

bool is_nan_word(std::string_view field) {
  return field.size() == 3 && (field[0] | 0x20) == 'n' && (field[1] | 0x20) == 'a' &&
         (field[2] | 0x20) == 'n';
}

// A field as a number; "" and "nan" are a dropout (NaN). Empty optional: not a number.
std::optional<double> parse_field(std::string_view field) {
  if (field.empty() || is_nan_word(field))
    return std::numeric_limits<double>::quiet_NaN();
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (ec != std::errc() || ptr != field.data() + field.size() || std::isnan(value))
    return std::nullopt;
  return value;
}

}  // namespace

Result<Trajectory> parse_trajectory_csv(std::string_view text, std::string_view source) {
  if (Status s = check_text_limits(text, source, kTrajectoryTextLimits); !s)
    return Error{s.error()};
  auto where = [&](int line) { return std::string(source) + ":" + std::to_string(line) + ": "; };
  Trajectory trajectory;
  bool header = false;
  int number = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line = trim(text.substr(pos, end - pos));
    pos = end + 1;
    ++number;
    if (line.empty())
      continue;
    if (!header) {
      std::string compact;
      for (const char c : line) {
        if (c != ' ' && c != '\t')
          compact += c;
      }
      if (compact != "t,x,y,z")
        return make_error(where(number) + "expected the header 't,x,y,z', got " + excerpt(line));
      header = true;
      continue;
    }
    if (static_cast<int>(trajectory.size()) == kTrajectoryCsvMaxSamples) {
      return make_error(where(number) + "more than " + std::to_string(kTrajectoryCsvMaxSamples) +
                        " samples (the limit for a trajectory file)");
    }
    double values[4];
    int count = 0;
    for (std::size_t begin = 0;;) {
      const std::size_t comma = std::min(line.find(',', begin), line.size());
      if (count == 4)
        return make_error(where(number) + "expected 4 values (t,x,y,z), got more");
      const std::string_view field = trim(line.substr(begin, comma - begin));
      const auto value = parse_field(field);
      if (!value)
        return make_error(where(number) + excerpt(field) + " is not a number");
      const double bound = count == 0 ? kTrajectoryMaxAbsTimeS : kMaxInputCoordinateM;
      if (std::abs(*value) > bound) {
        return make_error(where(number) + excerpt(field) + " is beyond " +
                          (count == 0 ? "1e10 s" : "1 km"));
      }
      values[count++] = *value;
      if (comma == line.size())
        break;
      begin = comma + 1;
    }
    if (count != 4) {
      return make_error(where(number) + "expected 4 values (t,x,y,z), got " +
                        std::to_string(count));
    }
    trajectory.push_back({values[0], {values[1], values[2], values[3]}});
  }
  if (!header)
    return make_error(where(std::max(number, 1)) + "empty file, expected the header 't,x,y,z'");
  return trajectory;
}

Result<Trajectory> read_trajectory_csv_file(const std::string& path) {
  auto text = read_text_file(path, kTrajectoryTextLimits);
  if (!text)
    return Error{text.error()};
  return parse_trajectory_csv(text.value(), path);
}

}  // namespace egoreach::metrics
