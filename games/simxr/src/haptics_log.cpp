#include "haptics_log.h"

#include <cerrno>
#include <cstring>
#include <memory>

namespace egoreach::simxr {

Result<std::unique_ptr<HapticsLog>> HapticsLog::open(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "a");
  if (file == nullptr)
    return make_error("EGOREACH_SIMXR_HAPTICS_LOG: " + path + ": " + std::strerror(errno));
  return std::unique_ptr<HapticsLog>(new HapticsLog(file));
}

HapticsLog::~HapticsLog() {
  std::fclose(file_);
}

void HapticsLog::apply(long long time_ns, const std::string& action, const std::string& user_path,
                       long long duration_ns, float frequency_hz, float amplitude) {
  std::fprintf(file_, "apply %lld %s %s duration_ns=%lld frequency_hz=%g amplitude=%g\n", time_ns,
               action.c_str(), user_path.c_str(), duration_ns, static_cast<double>(frequency_hz),
               static_cast<double>(amplitude));
  std::fflush(file_);
}

void HapticsLog::stop(long long time_ns, const std::string& action, const std::string& user_path) {
  std::fprintf(file_, "stop %lld %s %s\n", time_ns, action.c_str(), user_path.c_str());
  std::fflush(file_);
}

}  // namespace egoreach::simxr
