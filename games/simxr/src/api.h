#pragma once
// Helpers every entry point uses: the exception barrier (no exception reaches the
// application), a one-line diagnostic on standard error for each failure (what and where:
// the function and the reason), structure type checks and the two-call idiom.

#include <cstdint>
#include <cstdio>
#include <new>
#include <string>

#include <openxr/openxr.h>

namespace egoreach::simxr {

// The name of an XrResult ("XR_ERROR_HANDLE_INVALID"), "XR_UNKNOWN_..." for others.
std::string result_name(XrResult result);

// Prints "egoreach-simxr: <function>: <why> (<code>)" and returns code. Quiet when
// EGOREACH_SIMXR_QUIET is set (tests of misuse make many on purpose).
XrResult fail(XrResult code, const char* function, const std::string& why);

// Runs an entry point's body; an exception becomes XR_ERROR_OUT_OF_MEMORY (bad_alloc) or
// XR_ERROR_RUNTIME_FAILURE, with a message.
template <typename Body>
XrResult guarded(const char* function, Body&& body) noexcept {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return fail(XR_ERROR_OUT_OF_MEMORY, function, "out of memory");
  } catch (...) {
    return fail(XR_ERROR_RUNTIME_FAILURE, function, "internal error");
  }
}

// The structure's type is `expected` (and the pointer not null).
template <typename Struct>
bool has_type(const Struct* s, XrStructureType expected) {
  return s != nullptr && s->type == expected;
}

// The two-call idiom: count always written; capacity 0 asks for the count; a capacity below
// it is XR_ERROR_SIZE_INSUFFICIENT; fill(item, index) writes each item.
template <typename Item, typename Fill>
XrResult two_call(const char* function, std::uint32_t capacity, std::uint32_t* count_output,
                  Item* items, std::uint32_t count, Fill&& fill) {
  if (count_output == nullptr)
    return fail(XR_ERROR_VALIDATION_FAILURE, function, "the count output is null");
  *count_output = count;
  if (capacity == 0)
    return XR_SUCCESS;
  if (capacity < count)
    return fail(XR_ERROR_SIZE_INSUFFICIENT, function,
                "capacity " + std::to_string(capacity) + " < " + std::to_string(count));
  if (items == nullptr)
    return fail(XR_ERROR_VALIDATION_FAILURE, function, "the array is null");
  for (std::uint32_t i = 0; i < count; ++i)
    if (!fill(items[i], i))
      return fail(XR_ERROR_VALIDATION_FAILURE, function,
                  "element " + std::to_string(i) + " has the wrong structure type");
  return XR_SUCCESS;
}

}  // namespace egoreach::simxr
