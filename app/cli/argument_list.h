#pragma once
// The options of one egoreach-cli subcommand: "--name value" pairs and "--flag"s,
// checked against the options the subcommand declares, so that a typo is an error
// ("unknown option --gain for distort") rather than silently ignored.

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "egoreach/core/result.h"

namespace egoreach::cli {

struct OptionSpec {
  std::set<std::string, std::less<>> valued;  // options that take a value, without "--"
  std::set<std::string, std::less<>> flags;   // options without a value
};

class ArgumentList {
 public:
  static Result<ArgumentList> parse(std::string_view command, const std::vector<std::string>& args,
                                    const OptionSpec& spec);

  bool has(std::string_view name) const;
  std::optional<std::string> value(std::string_view name) const;
  // The value as a number; an error naming the option when it is absent or not a number.
  Result<double> number(std::string_view name) const;
  Result<int> integer(std::string_view name) const;
  // The same, refused outside [min, max] with an error naming the option, the range (as
  // `range_text` states it, e.g. "0.01 to 2 m") and the value given.
  Result<double> number_in(std::string_view name, double min, double max,
                           std::string_view range_text) const;
  Result<int> integer_in(std::string_view name, int min, int max) const;
  // Positional arguments (those not starting with "--"), in order.
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::string command_;
  std::vector<std::pair<std::string, std::string>> values_;
  std::set<std::string, std::less<>> flags_;
  std::vector<std::string> positional_;
};

}  // namespace egoreach::cli
