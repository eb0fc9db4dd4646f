#include "cli/commands/motion_options.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>

#include "egoreach/core/io/excerpt.h"

namespace egoreach::cli {
namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

}  // namespace

Result<Distortion> distortion_from_options(const ArgumentList& args, bool gain_required,
                                           std::vector<std::string>& warnings) {
  const bool has_gain = args.has("gain-db");
  const bool has_function = args.has("function");
  if (has_gain && has_function) {
    return make_error("give either --gain-db or --function, not both");
  }
  if (has_gain) {
    auto gain = args.number_in("gain-db", -kMaxAbsGainDb, kMaxAbsGainDb,
                               format_gain(-kMaxAbsGainDb) + " to " + format_gain(kMaxAbsGainDb));
    if (!gain)
      return Error{gain.error()};
    return Distortion::linear_gain(gain.value());
  }
  if (!has_function) {
    if (gain_required) {
      return make_error(
          "missing distortion: give --gain-db G or --function exponential|cosine "
          "--strength S --action-range M");
    }
    return Distortion::identity();
  }
  const std::string function = lower(*args.value("function"));
  if (function != "exponential" && function != "cosine")
    return make_error("--function must be exponential or cosine, got " + excerpt(function));
  const bool exponential = function == "exponential";
  const double max_strength = exponential ? kMaxAbsExponentialStrength : kMaxAbsCosineStrengthM;
  auto strength = args.number_in(
      "strength", -max_strength, max_strength,
      exponential ? "-10 to 10 for the exponential function" : "-1 to 1 m for the cosine function");
  if (!strength)
    return Error{strength.error()};
  auto range = args.number_in("action-range", kMinActionRangeM, kMaxActionRangeM, "0.01 to 2 m");
  if (!range)
    return Error{range.error()};
  if (exponential)
    return Distortion::exponential(strength.value(), range.value());
  const std::string warning = cosine_backward_warning(strength.value(), range.value());
  if (!warning.empty())
    warnings.push_back(warning);
  return Distortion::cosine(strength.value(), range.value());
}

Result<std::array<bool, kEffectorCount>> effectors_from_options(const ArgumentList& args) {
  std::array<bool, kEffectorCount> chosen = {true, true, false, false};
  const auto list = args.value("effectors");
  if (!list)
    return chosen;
  chosen = {false, false, false, false};
  std::stringstream stream(*list);
  std::string item;
  while (std::getline(stream, item, ',')) {
    const std::string name = lower(item);
    if (name == "all") {
      chosen = {true, true, true, true};
    } else if (name == "hands") {
      chosen[0] = chosen[1] = true;
    } else if (name == "feet") {
      chosen[2] = chosen[3] = true;
    } else {
      bool found = false;
      for (int e = 0; e < kEffectorCount; ++e) {
        if (lower(effector_name(kAllEffectors[e])) == name)
          chosen[e] = found = true;
      }
      if (!found) {
        return make_error("--effectors: unknown effector " + excerpt(item) +
                          " (LeftHand, RightHand, LeftFoot, RightFoot, hands, feet, all)");
      }
    }
  }
  return chosen;
}

Status proximity_exponent_from_options(const ArgumentList& args, float& k) {
  if (!args.has("proximity-exponent"))
    return {};
  auto value = args.number_in("proximity-exponent", kMinProximityExponent, kMaxProximityExponent,
                              "0.25 to 8");
  if (!value)
    return Error{value.error()};
  k = static_cast<float>(value.value());
  return {};
}

Result<BvhReadOptions> bvh_options(const ArgumentList& args) {
  BvhReadOptions options;
  const auto units = args.value("units");
  if (!units || *units == "auto")
    return options;
  if (*units == "cm") {
    options.unit = LengthUnit::kCentimetres;
  } else if (*units == "m") {
    options.unit = LengthUnit::kMetres;
  } else {
    return make_error("--units must be auto, cm or m, got " + excerpt(*units));
  }
  return options;
}

Result<BodyModel> load_body(const BvhMotion& motion,
                            const std::optional<std::string>& calibration_path) {
  const Pose first = motion.pose_at(0);
  if (!calibration_path)
    return build_body_from_proportions(motion.skeleton, first);
  auto calibration = read_body_calibration_file(*calibration_path);
  if (!calibration)
    return Error{calibration.error()};
  auto body = build_body_from_calibration(motion.skeleton, first, calibration.value());
  if (!body)
    return make_error(*calibration_path + ": " + body.error());
  return body;
}

std::string describe_distortion(const Distortion& distortion) {
  switch (distortion.kind) {
    case DistortionKind::kLinearGain:
      return "linear gain " + format_gain(distortion.gain_db);
    case DistortionKind::kExponential:
      return "exponential, strength " + std::to_string(distortion.strength) + ", action range " +
             std::to_string(distortion.action_range_m) + " m";
    case DistortionKind::kCosine:
      return "cosine, strength " + std::to_string(distortion.strength) + " m, action range " +
             std::to_string(distortion.action_range_m) + " m";
  }
  return "?";
}

Result<MotionCommandSetup> motion_setup_from_options(const ArgumentList& args, bool gain_required) {
  MotionCommandSetup setup;
  auto distortion = distortion_from_options(args, gain_required, setup.warnings);
  if (!distortion)
    return Error{distortion.error()};
  auto effectors = effectors_from_options(args);
  if (!effectors)
    return Error{effectors.error()};
  auto read_options = bvh_options(args);
  if (!read_options)
    return Error{read_options.error()};
  setup.settings.distortion = distortion.value();
  setup.settings.distorted = effectors.value();
  setup.read_options = read_options.value();
  if (Status k =
          proximity_exponent_from_options(args, setup.settings.egocentric.proximity_exponent);
      !k)
    return Error{k.error()};
  return setup;
}

Status check_output_is_not_an_input(const ArgumentList& args, const std::string& out_path) {
  for (const char* option : {"in", "target", "body"}) {
    const auto input = args.value(option);
    std::error_code error;  // a missing output is not an input
    if (input && std::filesystem::equivalent(*input, out_path, error)) {
      return make_error("--out " + out_path + " is the --" + option + " file " + *input +
                        ": write the output elsewhere");
    }
  }
  return {};
}

}  // namespace egoreach::cli
