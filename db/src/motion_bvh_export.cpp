#include "egoreach/db/motion_bvh_export.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

namespace egoreach::db {

namespace {

// The frame time: the mean of the intervals within a quarter of the median one (so that
// gaps of dropped frames do not count), which undoes the microsecond rounding of the
// recorded times.
double frame_time_s(const std::vector<double>& times_s) {
  if (times_s.size() < 2)
    return 1.0 / 90.0;
  std::vector<double> steps;
  steps.reserve(times_s.size() - 1);
  for (std::size_t f = 1; f < times_s.size(); ++f)
    steps.push_back(times_s[f] - times_s[f - 1]);
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  const double median = sorted[sorted.size() / 2];
  if (!(median > 0.0))
    return 1.0 / 90.0;
  double sum = 0.0;
  int n = 0;
  for (const double step : steps) {
    if (std::abs(step - median) <= 0.25 * median) {
      sum += step;
      ++n;
    }
  }
  return sum / n;
}

// The shortest decimal in the file's unit that reads back to the recorded (float) metres:
// the file shows 10.9693 rather than 10.969300270080566.
double file_value(float metres) {
  std::array<char, 32> text{};
  const float value = metres / static_cast<float>(kBvhExportUnitToMetres);
  const auto written = std::to_chars(text.data(), text.data() + text.size(), value);
  double shortest = 0.0;
  std::from_chars(text.data(), written.ptr, shortest);
  return static_cast<float>(shortest * kBvhExportUnitToMetres) == metres
             ? shortest
             : static_cast<double>(metres) / kBvhExportUnitToMetres;
}

}  // namespace

BvhMotion motion_to_bvh(const MotionRecording& recording) {
  BvhMotion bvh;
  bvh.skeleton = recording.skeleton;
  bvh.file_unit_to_m = kBvhExportUnitToMetres;
  bvh.frame_count = recording.frame_count();
  bvh.frame_time_s = frame_time_s(recording.times_s);
  const int joints = recording.joint_count();
  for (JointIndex j = 0; j < joints; ++j) {
    const glm::vec3 offset = bvh.skeleton.rest_offset_m(j);
    bvh.rest_offsets_file_units.emplace_back(file_value(offset.x), file_value(offset.y),
                                             file_value(offset.z));
    std::vector<BvhChannel> channels;
    if (j == 0 || recording.translated[static_cast<std::size_t>(j)]) {
      channels = {BvhChannel::kXposition, BvhChannel::kYposition, BvhChannel::kZposition};
    }
    channels.insert(channels.end(),
                    {BvhChannel::kZrotation, BvhChannel::kXrotation, BvhChannel::kYrotation});
    bvh.first_channel.push_back(bvh.channels_per_frame);
    bvh.channels_per_frame += static_cast<int>(channels.size());
    bvh.channels.push_back(std::move(channels));
  }
  bvh.values.assign(
      static_cast<std::size_t>(bvh.frame_count) * static_cast<std::size_t>(bvh.channels_per_frame),
      0.0);
  Pose pose = make_rest_pose(bvh.skeleton);
  for (int f = 0; f < bvh.frame_count; ++f) {
    // Starting from the previous frame's angles, set_pose picks the Euler angles nearest
    // them: the curves have no 360-degree jumps.
    if (f > 0) {
      const auto previous = bvh.frame_values(f - 1);
      std::copy(previous.begin(), previous.end(), bvh.frame_values(f).begin());
    }
    const auto local = recording.local_frame(f);
    for (JointIndex j = 0; j < joints; ++j) {
      pose.local_rotations[j] = local[static_cast<std::size_t>(j)].rotation;
      pose.local_translations_m[j] = local[static_cast<std::size_t>(j)].translation_m;
    }
    bvh.set_pose(f, pose);
  }
  return bvh;
}

}  // namespace egoreach::db
