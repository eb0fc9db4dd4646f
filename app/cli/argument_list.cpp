#include "cli/argument_list.h"

#include <charconv>
#include <cmath>

#include "egoreach/core/io/excerpt.h"

namespace egoreach::cli {

Result<ArgumentList> ArgumentList::parse(std::string_view command,
                                         const std::vector<std::string>& args,
                                         const OptionSpec& spec) {
  ArgumentList list;
  list.command_ = std::string(command);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.rfind("--", 0) != 0) {
      list.positional_.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::optional<std::string> inline_value;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (spec.flags.contains(name)) {
      if (inline_value)
        return make_error("option --" + name + " of " + list.command_ + " takes no value");
      list.flags_.insert(name);
    } else if (spec.valued.contains(name)) {
      if (list.has(name))
        return make_error("option --" + name + " of " + list.command_ + " given twice");
      if (inline_value) {
        list.values_.emplace_back(name, *inline_value);
      } else if (i + 1 < args.size()) {
        list.values_.emplace_back(name, args[++i]);
      } else {
        return make_error("option --" + name + " of " + list.command_ + " needs a value");
      }
    } else {
      return make_error("unknown option --" + name + " for " + list.command_);
    }
  }
  return list;
}

bool ArgumentList::has(std::string_view name) const {
  if (flags_.contains(name))
    return true;
  for (const auto& [key, value] : values_) {
    if (key == name)
      return true;
  }
  return false;
}

std::optional<std::string> ArgumentList::value(std::string_view name) const {
  for (const auto& [key, value] : values_) {
    if (key == name)
      return value;
  }
  return std::nullopt;
}

Result<double> ArgumentList::number(std::string_view name) const {
  const auto text = value(name);
  if (!text)
    return make_error("missing option --" + std::string(name) + " for " + command_);
  double parsed = 0.0;
  const char* end = text->data() + text->size();
  const auto [ptr, ec] = std::from_chars(text->data(), end, parsed);
  if (ec != std::errc() || ptr != end || !std::isfinite(parsed)) {
    return make_error("option --" + std::string(name) + " of " + command_ +
                      " expects a number, got " + excerpt(*text));
  }
  return parsed;
}

Result<int> ArgumentList::integer(std::string_view name) const {
  const auto text = value(name);
  if (!text)
    return make_error("missing option --" + std::string(name) + " for " + command_);
  int parsed = 0;
  const char* end = text->data() + text->size();
  const auto [ptr, ec] = std::from_chars(text->data(), end, parsed);
  if (ec != std::errc() || ptr != end) {
    return make_error("option --" + std::string(name) + " of " + command_ +
                      " expects an integer, got " + excerpt(*text));
  }
  return parsed;
}

Result<double> ArgumentList::number_in(std::string_view name, double min, double max,
                                       std::string_view range_text) const {
  auto parsed = number(name);
  if (parsed && !(parsed.value() >= min && parsed.value() <= max)) {
    return make_error("option --" + std::string(name) + " of " + command_ + " must be within " +
                      std::string(range_text) + ", got " + excerpt(*value(name)));
  }
  return parsed;
}

Result<int> ArgumentList::integer_in(std::string_view name, int min, int max) const {
  auto parsed = integer(name);
  if (parsed && !(parsed.value() >= min && parsed.value() <= max)) {
    return make_error("option --" + std::string(name) + " of " + command_ +
                      " must be an integer from " + std::to_string(min) + " to " +
                      std::to_string(max) + ", got " + excerpt(*value(name)));
  }
  return parsed;
}

}  // namespace egoreach::cli
