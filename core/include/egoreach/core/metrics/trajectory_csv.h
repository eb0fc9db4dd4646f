#pragma once
// The trajectory file of egoreach-cli metrics (SPEC section 8): a header line "t,x,y,z"
// (spaces allowed), then one sample per line, seconds and metres in any fixed frame. An
// empty or "nan" (any case) field is a tracking dropout, left to the dropout rule
// (dropout_rule.h); blank lines are skipped.
// Bounds (refused with the file and line, quoting at most a short excerpt): 16 MiB, lines
// of 4 KiB, 100,000 samples (18 minutes at 90 Hz, far beyond one reach); every number
// finite, positions within 1 km (kMaxInputCoordinateM), times within 1e10 s (Unix times in
// seconds fit).

#include <cstddef>
#include <string>
#include <string_view>

#include "egoreach/core/metrics/trajectory.h"
#include "egoreach/core/result.h"

namespace egoreach::metrics {

inline constexpr std::size_t kTrajectoryCsvMaxFileBytes = std::size_t{16} << 20;
inline constexpr std::size_t kTrajectoryCsvMaxLineBytes = 4 * 1024;
inline constexpr int kTrajectoryCsvMaxSamples = 100'000;
inline constexpr double kTrajectoryMaxAbsTimeS = 1e10;

// Errors: "<source>:<line>: <what>".
Result<Trajectory> parse_trajectory_csv(std::string_view text, std::string_view source);
Result<Trajectory> read_trajectory_csv_file(const std::string& path);

}  // namespace egoreach::metrics
