#pragma once
// Writing output files atomically: content goes to a temporary file in the destination
// folder, is flushed to disk, and is renamed over the destination only when complete,
// so a failure never leaves a half-written file behind.

#include <string>
#include <vector>

#include "egoreach/core/result.h"

namespace egoreach::db {

// A temporary path next to `dest` (same folder, so rename() is atomic).
std::string temporary_path_for(const std::string& dest);

// Writes `content` to `dest` (owner-only permissions) through a temporary file.
Status write_file_atomically(const std::string& dest, const std::string& content);

// Writes several files into a new folder `dest_dir` through a temporary folder renamed
// into place; `dest_dir` must not exist yet. Each pair is (file name, content).
Status write_folder_atomically(const std::string& dest_dir,
                               const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace egoreach::db
