#include "settings.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>
#include <tuple>

#include "gl_context.h"

namespace egoreach::simxr {
namespace {

Error bad(const char* name, std::string_view value, std::string_view expected) {
  return make_error(std::string(name) + "='" + std::string(value) + "': expected " +
                    std::string(expected));
}

template <typename T>
std::optional<T> parse_number(std::string_view text) {
  T value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end)
    return std::nullopt;
  return value;
}

// An integer variable in [min, max]; absent = nullopt.
Result<std::optional<std::int64_t>> integer(const Environment& env, const char* name,
                                            std::int64_t min, std::int64_t max) {
  const char* text = env(name);
  if (text == nullptr)
    return std::optional<std::int64_t>{};
  const auto value = parse_number<std::int64_t>(text);
  if (!value || *value < min || *value > max)
    return bad(name, text, "an integer from " + std::to_string(min) + " to " + std::to_string(max));
  return std::optional<std::int64_t>(*value);
}

Result<std::optional<double>> real(const Environment& env, const char* name, double min,
                                   double max) {
  const char* text = env(name);
  if (text == nullptr)
    return std::optional<double>{};
  const auto value = parse_number<double>(text);
  if (!value || !std::isfinite(*value) || *value < min || *value > max)
    return bad(name, text, "a number from " + std::to_string(min) + " to " + std::to_string(max));
  return std::optional<double>(*value);
}

// "3,6,0": the points of a scale chosen item after item, each 0 to 15.
Result<std::vector<int>> questionnaire_points(const char* text) {
  constexpr const char* kName = "EGOREACH_SIMXR_QUESTIONNAIRE_ANSWERS";
  const std::string_view value(text);
  std::vector<int> points;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = value.find(',', start);
    const std::string_view entry =
        value.substr(start, comma == std::string_view::npos ? value.npos : comma - start);
    const auto point = parse_number<int>(entry);
    if (!point || *point < 0 || *point > 15 || points.size() >= 1000)
      return bad(kName, value, "at most 1000 comma-separated points of a scale, each 0 to 15");
    points.push_back(*point);
    if (comma == std::string_view::npos)
      return points;
    start = comma + 1;
  }
}

Result<AnswerPolicy> answer_policy(const char* text) {
  constexpr const char* kName = "EGOREACH_SIMXR_ANSWER";
  constexpr std::string_view kExpected =
      "yes, no, threshold:DB or observer[:JND_DB] (DB from 0 to 40)";
  const std::string_view value(text);
  AnswerPolicy policy;
  if (value == "yes") {
    policy.kind = AnswerPolicy::Kind::kYes;
    return policy;
  }
  if (value == "no") {
    policy.kind = AnswerPolicy::Kind::kNo;
    return policy;
  }
  if (value == "observer")
    return policy;
  const std::size_t colon = value.find(':');
  if (colon == std::string_view::npos)
    return bad(kName, value, kExpected);
  const std::string_view kind = value.substr(0, colon);
  const auto db = parse_number<double>(value.substr(colon + 1));
  if (!db || !std::isfinite(*db) || *db < 0.0 || *db > 40.0)
    return bad(kName, value, kExpected);
  if (kind == "threshold")
    policy.kind = AnswerPolicy::Kind::kThreshold;
  else if (kind != "observer")
    return bad(kName, value, kExpected);
  policy.threshold_db = *db;
  return policy;
}

std::optional<std::string> path(const Environment& env, const char* name) {
  const char* text = env(name);
  if (text == nullptr || *text == '\0')
    return std::nullopt;
  return std::string(text);
}

// The comma-separated items of `text` (empty items kept, so that "a,,b" is refused).
std::vector<std::string_view> split_list(std::string_view text) {
  std::vector<std::string_view> items;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    items.push_back(
        text.substr(start, comma == std::string_view::npos ? text.npos : comma - start));
    if (comma == std::string_view::npos)
      return items;
    start = comma + 1;
  }
}

Status trackers(const char* text, std::array<bool, tracking::kTrackerRoleCount>& worn) {
  constexpr const char* kName = "EGOREACH_SIMXR_TRACKERS";
  constexpr std::string_view kExpected =
      "a comma-separated list of left_elbow, right_elbow, chest and waist, each once";
  for (const std::string_view item : split_list(text)) {
    int found = -1;
    for (int role = 0; role < tracking::kTrackerRoleCount; ++role)
      if (item == tracking::tracker_role_name(static_cast<tracking::TrackerRole>(role)))
        found = role;
    if (found < 0 || worn[static_cast<std::size_t>(found)])
      return bad(kName, text, kExpected);
    worn[static_cast<std::size_t>(found)] = true;
  }
  return {};
}

// A 0 / 1 switch; absent = `otherwise`.
Result<bool> flag(const Environment& env, const char* name, bool otherwise) {
  const char* text = env(name);
  if (text == nullptr)
    return otherwise;
  const std::string_view value(text);
  if (value != "0" && value != "1")
    return bad(name, value, "0 or 1");
  return value == "1";
}

Result<std::vector<std::int64_t>> formats(const char* text) {
  constexpr const char* kName = "EGOREACH_SIMXR_SWAPCHAIN_FORMATS";
  std::vector<std::int64_t> list;
  for (const std::string_view item : split_list(text)) {
    const std::optional<std::int64_t> format = swapchain_format_named(item);
    if (!format || std::find(list.begin(), list.end(), *format) != list.end())
      return bad(kName, text,
                 "a comma-separated list of distinct formats among " + swapchain_format_names());
    list.push_back(*format);
  }
  return list;
}

}  // namespace

bool Settings::any_tracker() const {
  return std::find(trackers.begin(), trackers.end(), true) != trackers.end();
}

Result<Settings> read_settings(const Environment& env) {
  Settings s;
  s.motion_bvh = path(env, "EGOREACH_SIMXR_MOTION");
  s.dump_dir = path(env, "EGOREACH_SIMXR_DUMP");
  s.haptics_log = path(env, "EGOREACH_SIMXR_HAPTICS_LOG");

  constexpr std::int64_t kMaxFrames = std::int64_t{1} << 40;
  auto frames = integer(env, "EGOREACH_SIMXR_FRAMES", 1, kMaxFrames);
  if (!frames)
    return Error{frames.error()};
  s.exit_after_frames = frames.value();
  auto every = integer(env, "EGOREACH_SIMXR_DUMP_EVERY", 1, kMaxFrames);
  if (!every)
    return Error{every.error()};
  s.dump_every = every.value().value_or(1);
  auto lose = integer(env, "EGOREACH_SIMXR_FAIL_AFTER_FRAMES", 1, kMaxFrames);
  if (!lose)
    return Error{lose.error()};
  s.lose_after_frames = lose.value();
  auto seed = integer(env, "EGOREACH_SIMXR_SEED", 0, std::int64_t{1} << 62);
  if (!seed)
    return Error{seed.error()};
  s.seed = static_cast<std::uint64_t>(seed.value().value_or(1));

  auto refresh = real(env, "EGOREACH_SIMXR_REFRESH_HZ", 1.0, 1000.0);
  if (!refresh)
    return Error{refresh.error()};
  s.refresh_hz = refresh.value().value_or(90.0);
  auto height = real(env, "EGOREACH_SIMXR_PATIENT_HEIGHT_M", 1.0, 2.3);
  if (!height)
    return Error{height.error()};
  s.patient_height_m = static_cast<float>(height.value().value_or(1.70));

  if (const char* text = env("EGOREACH_SIMXR_ANSWER")) {
    auto policy = answer_policy(text);
    if (!policy)
      return Error{policy.error()};
    s.answer = policy.value();
  }
  if (const char* text = env("EGOREACH_SIMXR_QUESTIONNAIRE_ANSWERS")) {
    auto points = questionnaire_points(text);
    if (!points)
      return Error{points.error()};
    s.questionnaire_answers = std::move(points).value();
  }
  if (const char* text = env("EGOREACH_SIMXR_HAND")) {
    const std::string_view hand(text);
    if (hand == "left")
      s.hand = task::Handedness::kLeft;
    else if (hand != "right")
      return bad("EGOREACH_SIMXR_HAND", hand, "left or right");
  }
  if (const char* text = env("EGOREACH_SIMXR_EYE_SIZE")) {
    const std::string_view size(text);
    const std::size_t x = size.find('x');
    const auto w =
        x == std::string_view::npos ? std::nullopt : parse_number<std::uint32_t>(size.substr(0, x));
    const auto h = x == std::string_view::npos ? std::nullopt
                                               : parse_number<std::uint32_t>(size.substr(x + 1));
    if (!w || !h || *w < 16 || *h < 16 || *w > 4096 || *h > 4096)
      return bad("EGOREACH_SIMXR_EYE_SIZE", size, "WIDTHxHEIGHT, each from 16 to 4096 pixels");
    s.eye_width = *w;
    s.eye_height = *h;
  }
  if (const char* text = env("EGOREACH_SIMXR_TRACKERS"); text != nullptr && *text != '\0') {
    if (Status worn = trackers(text, s.trackers); !worn)
      return Error{worn.error()};
  }
  for (const auto& [name, value, otherwise] :
       {std::tuple{"EGOREACH_SIMXR_HAND_TRACKING", &s.hand_tracking, false},
        std::tuple{"EGOREACH_SIMXR_CONTROLLERS", &s.controllers, true},
        std::tuple{"EGOREACH_SIMXR_CALIBRATION", &s.calibration, true},
        std::tuple{"EGOREACH_SIMXR_RESTLESS", &s.restless, false}}) {
    auto set = flag(env, name, otherwise);
    if (!set)
      return Error{set.error()};
    *value = set.value();
  }
  if (!s.controllers && !s.hand_tracking)
    return make_error(
        "EGOREACH_SIMXR_CONTROLLERS=0 needs EGOREACH_SIMXR_HAND_TRACKING=1: without controllers "
        "only the hands can be tracked");
  if (const char* text = env("EGOREACH_SIMXR_GRIP_OFFSET")) {
    auto hold = tracking::parse_grip_hold(text);
    if (!hold)
      return bad("EGOREACH_SIMXR_GRIP_OFFSET", text,
                 "depth_m,lateral_m,roll_deg,pitch_deg,yaw_deg (" + hold.error() + ")");
    s.grip_hold = hold.value();
  }
  if (const char* text = env("EGOREACH_SIMXR_PACING")) {
    const std::string_view value(text);
    if (value != "real" && value != "free")
      return bad("EGOREACH_SIMXR_PACING", value, "real or free");
    s.free_pacing = value == "free";
  }
  s.swapchain_formats = default_swapchain_formats();
  if (const char* text = env("EGOREACH_SIMXR_SWAPCHAIN_FORMATS")) {
    auto listed = formats(text);
    if (!listed)
      return Error{listed.error()};
    s.swapchain_formats = std::move(listed).value();
  }
  return s;
}

}  // namespace egoreach::simxr
