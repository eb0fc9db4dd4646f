// BVH reader. Line-oriented: every hierarchy statement (ROOT, JOINT, End Site, {, },
// OFFSET, CHANNELS) is one line, and every frame of the MOTION section is one line, so
// each error can name its line. The hierarchy is walked with an explicit stack (a
// hostile nesting depth cannot overflow the call stack) and every count read from the
// file is checked against what the remaining text can hold before anything is allocated.
// The bounds of bvh.h are checked where each value is read, so the error names its line.

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_set>

#include "bvh_units.h"
#include "egoreach/core/io/excerpt.h"
#include "egoreach/core/io/input_bounds.h"
#include "egoreach/core/io/text_file.h"
#include "egoreach/core/motion/bvh.h"

namespace egoreach {
namespace {

constexpr TextLimits kBvhTextLimits{kBvhMaxFileBytes, kBvhMaxLineBytes, "a BVH file"};

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back()))
    s.remove_suffix(1);
  return s;
}

// Splits off the first whitespace-separated token of `rest`; empty at the end.
std::string_view next_token(std::string_view& rest) {
  std::size_t begin = 0;
  while (begin < rest.size() && is_blank(rest[begin]))
    ++begin;
  std::size_t end = begin;
  while (end < rest.size() && !is_blank(rest[end]))
    ++end;
  const std::string_view token = rest.substr(begin, end - begin);
  rest.remove_prefix(end);
  return token;
}

bool iequals(std::string_view a, std::string_view b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](char x, char y) {
    return (x >= 'A' && x <= 'Z' ? x - 'A' + 'a' : x) == (y >= 'A' && y <= 'Z' ? y - 'A' + 'a' : y);
  });
}

// A finite decimal number, the whole token (a leading '+' is accepted).
bool parse_number(std::string_view token, double& out) {
  if (token.size() > 1 && token.front() == '+' && token[1] != '-' && token[1] != '+') {
    token.remove_prefix(1);
  }
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

bool parse_integer(std::string_view token, long long& out) {
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, out);
  return ec == std::errc() && ptr == end && !token.empty();
}

class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}

  // The next line without its line break; false at the end of the text.
  bool next(std::string_view& line) {
    if (pos_ >= text_.size())
      return false;
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++line_number_;
    return true;
  }
  // Skips lines holding only whitespace.
  bool next_nonblank(std::string_view& line) {
    while (next(line)) {
      if (!trim(line).empty())
        return true;
    }
    return false;
  }
  // Number of the last line returned (the last line of the text once at its end).
  int line_number() const { return std::max(line_number_, 1); }
  std::size_t remaining_bytes() const { return pos_ >= text_.size() ? 0 : text_.size() - pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_number_ = 0;
};

// A ROOT, JOINT or End Site whose braces are open.
struct OpenNode {
  JointIndex joint;  // the joint, or the joint owning the end site
  bool end_site;
  int line;  // where it was declared
  bool has_offset = false;
  bool has_channels = false;
};

class BvhParser {
 public:
  BvhParser(std::string_view text, std::string_view source, const BvhReadOptions& options)
      : lines_(text), source_(source), options_(options) {}

  Result<BvhMotion> parse() {
    if (Status s = parse_hierarchy(); !s.ok())
      return make_error(s.error());
    if (Status s = choose_unit_and_convert(); !s.ok())
      return make_error(s.error());
    if (Status s = parse_motion(); !s.ok())
      return make_error(s.error());
    return std::move(motion_);
  }

 private:
  Error error_at(int line, const std::string& what) const {
    std::ostringstream out;
    out << source_ << ':' << line << ": " << what;
    return make_error(out.str());
  }
  Error error_here(const std::string& what) const { return error_at(lines_.line_number(), what); }

  std::string node_description(const OpenNode& node) const {
    const std::string& name = motion_.skeleton.name(node.joint);
    return node.end_site ? "the End Site of " + excerpt(name) : "joint " + excerpt(name);
  }

  Status parse_hierarchy() {
    std::string_view line;
    if (!lines_.next_nonblank(line))
      return error_here("empty file: expected HIERARCHY");
    std::string_view rest = line;
    if (!iequals(next_token(rest), "HIERARCHY") || !trim(rest).empty()) {
      return error_here("expected HIERARCHY, found " + excerpt(trim(line)));
    }
    std::vector<OpenNode> open;
    bool expect_brace = false;
    bool root_done = false;
    while (!root_done) {
      if (!lines_.next_nonblank(line)) {
        if (open.empty() && !expect_brace)
          return error_here("truncated hierarchy: no ROOT");
        const OpenNode& node = open.back();
        return error_here("truncated hierarchy: missing '}' for " + node_description(node) +
                          " opened at line " + std::to_string(node.line));
      }
      rest = line;
      const std::string_view keyword = next_token(rest);
      if (open.empty() && !iequals(keyword, "ROOT")) {
        return error_here("expected ROOT, found " + excerpt(trim(line)));
      }
      if (expect_brace) {
        if (keyword != "{" || !trim(rest).empty()) {
          return error_here("expected '{' after the declaration of " +
                            node_description(open.back()) + ", found " + excerpt(trim(line)));
        }
        expect_brace = false;
        continue;
      }
      if (iequals(keyword, "ROOT") || iequals(keyword, "JOINT")) {
        const bool is_root = iequals(keyword, "ROOT");
        if (is_root != open.empty()) {
          return error_here(is_root ? "ROOT inside a joint" : "JOINT outside the ROOT");
        }
        if (!open.empty() && open.back().end_site)
          return error_here("JOINT inside an End Site");
        const std::string_view name = trim(rest);
        if (name.empty())
          return error_here("missing joint name");
        if (name.size() > kBvhMaxNameBytes)
          return error_here("joint name " + excerpt(name) + " is longer than 256 bytes");
        if (!names_.insert(name).second)
          return error_here("duplicate joint name " + excerpt(name));
        if (motion_.skeleton.joint_count() == kBvhMaxJoints) {
          return error_here("more than " + std::to_string(kBvhMaxJoints) +
                            " joints (the limit for a BVH file)");
        }
        const JointIndex parent = open.empty() ? kNoJoint : open.back().joint;
        const JointIndex joint = motion_.skeleton.add_joint(std::string(name), parent, {});
        motion_.channels.emplace_back();
        motion_.rest_offsets_file_units.emplace_back(0.0);
        motion_.end_sites_file_units.emplace_back();
        offset_lines_.push_back(0);
        end_site_lines_.push_back(0);
        open.push_back({joint, false, lines_.line_number()});
        expect_brace = true;
      } else if (iequals(keyword, "End")) {
        if (!iequals(next_token(rest), "Site") || !trim(rest).empty()) {
          return error_here("expected 'End Site'");
        }
        if (open.empty() || open.back().end_site)
          return error_here("End Site outside a joint");
        if (motion_.end_sites_file_units[open.back().joint]) {
          return error_here("a second End Site in " + node_description(open.back()));
        }
        open.push_back({open.back().joint, true, lines_.line_number()});
        expect_brace = true;
      } else if (keyword == "}") {
        if (!trim(rest).empty())
          return error_here("unexpected text after '}'");
        if (!open.back().has_offset) {
          return error_here("missing OFFSET in " + node_description(open.back()));
        }
        open.pop_back();
        root_done = open.empty();
      } else if (iequals(keyword, "OFFSET")) {
        if (Status s = parse_offset(rest, open.back()); !s.ok())
          return s;
      } else if (iequals(keyword, "CHANNELS")) {
        if (Status s = parse_channels(rest, open.back()); !s.ok())
          return s;
      } else if (iequals(keyword, "MOTION")) {
        return error_here("truncated hierarchy: MOTION before the '}' of " +
                          node_description(open.back()) + " opened at line " +
                          std::to_string(open.back().line));
      } else {
        return error_here("unexpected " + excerpt(keyword) + " in the hierarchy");
      }
    }
    motion_.first_channel.resize(motion_.channels.size());
    int first = 0;
    for (std::size_t j = 0; j < motion_.channels.size(); ++j) {
      motion_.first_channel[j] = first;
      first += static_cast<int>(motion_.channels[j].size());
    }
    motion_.channels_per_frame = first;
    return {};
  }

  Status parse_offset(std::string_view rest, OpenNode& node) {
    if (node.has_offset)
      return error_here("a second OFFSET in " + node_description(node));
    glm::dvec3 offset(0.0);
    for (int axis = 0; axis < 3; ++axis) {
      const std::string_view token = next_token(rest);
      if (token.empty())
        return error_here("OFFSET needs 3 numbers");
      if (!parse_number(token, offset[axis]))
        return error_here("OFFSET: " + excerpt(token) + " is not a finite number");
    }
    if (!trim(rest).empty())
      return error_here("OFFSET has more than 3 numbers");
    node.has_offset = true;
    // Checked against the bound once the unit is known (choose_unit_and_convert).
    (node.end_site ? end_site_lines_ : offset_lines_)[node.joint] = lines_.line_number();
    if (node.end_site) {
      motion_.end_sites_file_units[node.joint] = offset;
    } else {
      motion_.rest_offsets_file_units[node.joint] = offset;
    }
    return {};
  }

  Status parse_channels(std::string_view rest, OpenNode& node) {
    if (node.end_site)
      return error_here("CHANNELS in an End Site");
    if (node.has_channels)
      return error_here("a second CHANNELS in " + node_description(node));
    const std::string_view count_token = next_token(rest);
    long long count = 0;
    if (!parse_integer(count_token, count) || count < 0 || count > 6) {
      return error_here("CHANNELS count " + excerpt(count_token) +
                        " is not an integer from 0 to 6");
    }
    std::vector<BvhChannel>& channels = motion_.channels[node.joint];
    for (std::string_view token = next_token(rest); !token.empty(); token = next_token(rest)) {
      const std::optional<BvhChannel> channel = bvh_channel_from_name(token);
      if (!channel)
        return error_here("unknown channel " + excerpt(token));
      if (std::find(channels.begin(), channels.end(), *channel) != channels.end())
        return error_here("channel " + excerpt(token) + " listed twice");
      channels.push_back(*channel);
    }
    if (static_cast<long long>(channels.size()) != count) {
      return error_here("CHANNELS says " + std::to_string(count) + " but names " +
                        std::to_string(channels.size()));
    }
    node.has_channels = true;
    return {};
  }

  double detect_unit_to_m() const {
    switch (options_.unit) {
      case LengthUnit::kCentimetres:
        return 0.01;
      case LengthUnit::kMetres:
        return 1.0;
      case LengthUnit::kAuto:
        break;
    }
    const Skeleton& skeleton = motion_.skeleton;
    std::vector<glm::dvec3> position(skeleton.joint_count());
    glm::dvec3 low(std::numeric_limits<double>::max());
    glm::dvec3 high(std::numeric_limits<double>::lowest());
    for (JointIndex j = 0; j < skeleton.joint_count(); ++j) {
      const JointIndex parent = skeleton.parent(j);
      position[j] = (parent == kNoJoint ? glm::dvec3(0.0) : position[parent]) +
                    motion_.rest_offsets_file_units[j];
      low = glm::min(low, position[j]);
      high = glm::max(high, position[j]);
      if (const auto& end = motion_.end_sites_file_units[j]) {
        low = glm::min(low, position[j] + *end);
        high = glm::max(high, position[j] + *end);
      }
    }
    const glm::dvec3 extent = high - low;
    const double largest = std::max({extent.x, extent.y, extent.z});
    return largest > kBvhAutoCentimetreExtent ? 0.01 : 1.0;
  }

  Status choose_unit_and_convert() {
    motion_.file_unit_to_m = detect_unit_to_m();
    Skeleton& skeleton = motion_.skeleton;
    for (JointIndex j = 0; j < skeleton.joint_count(); ++j) {
      const auto& end = motion_.end_sites_file_units[j];
      if (!within_coordinate_bound(motion_.rest_offsets_file_units[j]))
        return error_at(offset_lines_[j],
                        "OFFSET of " + excerpt(skeleton.name(j)) + beyond_bound());
      if (end && !within_coordinate_bound(*end)) {
        return error_at(end_site_lines_[j],
                        "OFFSET of the End Site of " + excerpt(skeleton.name(j)) + beyond_bound());
      }
    }
    for (JointIndex j = 0; j < skeleton.joint_count(); ++j) {
      skeleton.set_rest_offset_m(
          j, bvh_detail::file_units_to_metres(motion_.rest_offsets_file_units[j],
                                              motion_.file_unit_to_m));
      if (const auto& end = motion_.end_sites_file_units[j]) {
        skeleton.set_end_site(j, bvh_detail::file_units_to_metres(*end, motion_.file_unit_to_m));
      }
    }
    return {};
  }

  bool within_coordinate_bound(double file_value) const {
    return std::abs(file_value) * motion_.file_unit_to_m <= kMaxInputCoordinateM;
  }
  bool within_coordinate_bound(const glm::dvec3& file_value) const {
    return within_coordinate_bound(file_value.x) && within_coordinate_bound(file_value.y) &&
           within_coordinate_bound(file_value.z);
  }
  std::string beyond_bound() const {
    return std::string(" is beyond 1 km (read as ") +
           (motion_.file_unit_to_m == 1.0 ? "metres" : "centimetres") + ")";
  }

  Status parse_motion() {
    std::string_view line;
    if (!lines_.next_nonblank(line))
      return error_here("missing MOTION section");
    std::string_view rest = line;
    const std::string_view keyword = next_token(rest);
    if (iequals(keyword, "ROOT")) {
      return error_here("a second ROOT: only one skeleton per file is supported");
    }
    if (!iequals(keyword, "MOTION") || !trim(rest).empty()) {
      return error_here("expected MOTION after the hierarchy, found " + excerpt(trim(line)));
    }

    if (!lines_.next_nonblank(line))
      return error_here("missing 'Frames:' line");
    rest = line;
    long long frames = 0;
    const std::string_view frames_word = next_token(rest);
    const std::string_view frames_token = next_token(rest);
    if (!iequals(frames_word, "Frames:") || !parse_integer(frames_token, frames) ||
        !trim(rest).empty()) {
      return error_here("expected 'Frames: <count>', found " + excerpt(trim(line)));
    }
    const int frames_line = lines_.line_number();

    if (!lines_.next_nonblank(line))
      return error_here("missing 'Frame Time:' line");
    rest = line;
    const std::string_view frame_word = next_token(rest);
    const std::string_view time_word = next_token(rest);
    const std::string_view time_token = next_token(rest);
    double frame_time_s = 0.0;
    if (!iequals(frame_word, "Frame") || !iequals(time_word, "Time:") ||
        !parse_number(time_token, frame_time_s) || !trim(rest).empty()) {
      return error_here("expected 'Frame Time: <seconds>', found " + excerpt(trim(line)));
    }
    if (!(frame_time_s >= kBvhMinFrameTimeS && frame_time_s <= kBvhMaxFrameTimeS)) {
      return error_here("Frame Time " + excerpt(time_token) + " is outside [0.0001, 10] s");
    }

    // Every frame line holds channels_per_frame numbers of at least one character, with
    // separators: 2 * channels_per_frame - 1 characters, plus a line break between lines.
    const auto cpf = static_cast<unsigned long long>(motion_.channels_per_frame);
    const unsigned long long capacity = std::min<unsigned long long>(
        INT_MAX, cpf == 0 ? INT_MAX : (lines_.remaining_bytes() + 1) / (2 * cpf));
    if (frames < 0 || static_cast<unsigned long long>(frames) > capacity) {
      return error_at(frames_line,
                      "frame count " + std::to_string(frames) +
                          (frames < 0 ? " is negative" : " is more than the file can hold"));
    }
    if (frames > kBvhMaxFrames || static_cast<unsigned long long>(frames) * cpf > kBvhMaxValues) {
      return error_at(frames_line, "frame count " + std::to_string(frames) + " x " +
                                       std::to_string(cpf) +
                                       " channels is more than a BVH file may hold (" +
                                       std::to_string(kBvhMaxFrames) + " frames, " +
                                       std::to_string(kBvhMaxValues) + " values)");
    }
    motion_.frame_count = static_cast<int>(frames);
    motion_.frame_time_s = frame_time_s;
    // Reserved, not filled: memory is used as frame lines are actually read.
    motion_.values.reserve(static_cast<std::size_t>(frames) * cpf);

    int frame = 0;
    while (lines_.next_nonblank(line)) {
      if (frame >= motion_.frame_count) {
        return error_here("more frame lines than 'Frames: " + std::to_string(frames) + "' (line " +
                          std::to_string(frames_line) + ")");
      }
      const std::size_t first_value = motion_.values.size();
      motion_.values.resize(first_value + cpf);
      const std::span<double> out(motion_.values.data() + first_value, cpf);
      std::size_t count = 0;
      rest = line;
      for (std::string_view token = next_token(rest); !token.empty(); token = next_token(rest)) {
        if (count == out.size()) {
          return error_here("frame " + std::to_string(frame) + " has more than " +
                            std::to_string(out.size()) + " values");
        }
        if (!parse_number(token, out[count])) {
          return error_here("frame " + std::to_string(frame) + ": " + excerpt(token) +
                            " is not a finite number");
        }
        if (Status s = check_frame_value(frame, count, token, out[count]); !s.ok())
          return s;
        ++count;
      }
      if (count != out.size()) {
        return error_here("frame " + std::to_string(frame) + " has " + std::to_string(count) +
                          " values, expected " + std::to_string(out.size()));
      }
      ++frame;
    }
    // Without channels a frame line is empty and cannot be counted.
    if (cpf > 0 && frame != motion_.frame_count) {
      return error_here("file ends after " + std::to_string(frame) + " frame lines, but 'Frames: " +
                        std::to_string(frames) + "' (line " + std::to_string(frames_line) + ")");
    }
    return {};
  }

  // The bounds of one frame value: positions within 1 km, rotations within 1e6 degrees.
  Status check_frame_value(int frame, std::size_t index, std::string_view token, double value) {
    if (channel_of_value_.empty()) {
      for (std::size_t j = 0; j < motion_.channels.size(); ++j) {
        for (const BvhChannel channel : motion_.channels[j])
          channel_of_value_.push_back({static_cast<JointIndex>(j), channel});
      }
    }
    const auto [joint, channel] = channel_of_value_[index];
    const bool rotation = is_rotation_channel(channel);
    if (rotation ? std::abs(value) <= kBvhMaxRotationDeg : within_coordinate_bound(value))
      return {};
    return error_here("frame " + std::to_string(frame) + ": " +
                      excerpt(motion_.skeleton.name(joint)) + " " +
                      std::string(bvh_channel_name(channel)) + " " + excerpt(token) +
                      (rotation ? " is beyond 1e6 degrees" : beyond_bound()));
  }

  LineReader lines_;
  std::string_view source_;
  BvhReadOptions options_;
  BvhMotion motion_;
  std::unordered_set<std::string_view> names_;
  // Per joint, where its OFFSET and its End Site's were read, for the bound's error.
  std::vector<int> offset_lines_, end_site_lines_;
  std::vector<std::pair<JointIndex, BvhChannel>> channel_of_value_;  // per frame value
};

}  // namespace

Result<BvhMotion> parse_bvh(std::string_view text, std::string_view source_name,
                            const BvhReadOptions& options) {
  if (Status s = check_text_limits(text, source_name, kBvhTextLimits); !s.ok())
    return make_error(s.error());
  return BvhParser(text, source_name, options).parse();
}

Result<BvhMotion> read_bvh_file(const std::string& path, const BvhReadOptions& options) {
  auto text = read_text_file(path, kBvhTextLimits);
  if (!text)
    return Error{text.error()};
  return BvhParser(text.value(), path, options).parse();
}

}  // namespace egoreach
