#pragma once
// The process's resident memory, for tests that a reader's memory stays bounded:
// reset_peak_resident() starts a new measurement of the peak (Linux's
// /proc/self/clear_refs), peak_resident_bytes() reads VmHWM and current_resident_bytes()
// VmRSS from /proc/self/status.

#include <fstream>
#include <sstream>
#include <string>

namespace egoreach::test {

// False when the kernel does not allow the reset: the peak then covers the whole run.
inline bool reset_peak_resident() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.flush();
  return static_cast<bool>(clear);
}

// A "<field>: <n> kB" line of /proc/self/status, in bytes; -1 when absent.
inline long long status_bytes(const char* field) {
  std::ifstream status("/proc/self/status");
  const std::string prefix = std::string(field) + ":";
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(prefix, 0) == 0) {
      std::istringstream fields(line.substr(prefix.size()));
      long long kib = 0;
      fields >> kib;
      return kib * 1024;
    }
  }
  return -1;
}

inline long long peak_resident_bytes() {
  return status_bytes("VmHWM");
}
inline long long current_resident_bytes() {
  return status_bytes("VmRSS");
}

}  // namespace egoreach::test
