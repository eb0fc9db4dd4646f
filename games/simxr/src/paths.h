#pragma once
// XrPath atoms of one instance: xrStringToPath / xrPathToString, with the well-formed path
// rules of the specification (section "Path Atom Type"): a leading '/', components of
// [a-z0-9-_.] that are neither empty, "." nor "..", no trailing '/', shorter than
// XR_MAX_PATH_LENGTH.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <openxr/openxr.h>

namespace egoreach::simxr {

bool is_well_formed_path(std::string_view path);

class PathTable {
 public:
  // The atom of a well-formed path (the same atom for the same string); nullopt otherwise.
  std::optional<XrPath> intern(std::string_view path);
  // The string of an atom, nullptr for an unknown one (XR_NULL_PATH included).
  const std::string* find(XrPath path) const;
  // The atom of a path already interned, XR_NULL_PATH otherwise (no new atom).
  XrPath lookup(std::string_view path) const;

 private:
  std::vector<std::string> strings_;  // atom - 1 -> string
  std::unordered_map<std::string, XrPath> atoms_;
};

}  // namespace egoreach::simxr
