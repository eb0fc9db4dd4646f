// BVH writer. Numbers go through std::to_chars (shortest round-trip form); the file is
// produced in memory and then written through an AtomicReplacement, so a reader never
// sees a half-written file.

#include <array>
#include <cassert>
#include <charconv>
#include <cmath>

#include "bvh_units.h"
#include "egoreach/core/io/atomic_file.h"
#include "egoreach/core/io/excerpt.h"
#include "egoreach/core/motion/bvh.h"

namespace egoreach {
namespace {

void append_number(std::string& out, double value) {
  std::array<char, 32> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), end);
}

void append_offset(std::string& out, const glm::dvec3& offset) {
  out += "OFFSET";
  for (int axis = 0; axis < 3; ++axis) {
    out += ' ';
    append_number(out, offset[axis]);
  }
  out += '\n';
}

// The file text of an offset: the original one while the metre offset is untouched.
glm::dvec3 offset_in_file_units(const glm::vec3& offset_m, const glm::dvec3* original,
                                double file_unit_to_m) {
  if (original != nullptr &&
      bvh_detail::file_units_to_metres(*original, file_unit_to_m) == offset_m) {
    return *original;
  }
  return glm::dvec3(offset_m) / file_unit_to_m;
}

// Joints in depth-first order, children in index order: the order of the file.
std::vector<JointIndex> depth_first_order(const Skeleton& skeleton) {
  std::vector<std::vector<JointIndex>> children(skeleton.joint_count());
  for (JointIndex j = 1; j < skeleton.joint_count(); ++j)
    children[skeleton.parent(j)].push_back(j);
  std::vector<JointIndex> order;
  order.reserve(skeleton.joint_count());
  std::vector<JointIndex> stack{0};
  while (!stack.empty()) {
    const JointIndex joint = stack.back();
    stack.pop_back();
    order.push_back(joint);
    stack.insert(stack.end(), children[joint].rbegin(), children[joint].rend());
  }
  return order;
}

void append_indent(std::string& out, int depth) {
  out.append(static_cast<std::size_t>(depth), '\t');
}

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

Status check_bvh_motion(const BvhMotion& motion) {
  const int joints = motion.skeleton.joint_count();
  if (joints == 0)
    return make_error("BVH motion has no joints");
  if (static_cast<int>(motion.channels.size()) != joints ||
      static_cast<int>(motion.first_channel.size()) != joints) {
    return make_error("BVH motion: channels and first_channel must have one entry per joint");
  }
  for (JointIndex j = 0; j < joints; ++j) {
    const std::vector<BvhChannel>& channels = motion.channels[j];
    for (std::size_t a = 0; a < channels.size(); ++a) {
      for (std::size_t b = a + 1; b < channels.size(); ++b) {
        if (channels[a] == channels[b]) {
          return make_error("BVH motion: joint '" + motion.skeleton.name(j) +
                            "' lists a channel twice");
        }
      }
    }
    if (motion.first_channel[j] < 0 ||
        motion.first_channel[j] + static_cast<int>(channels.size()) > motion.channels_per_frame) {
      return make_error("BVH motion: the channels of joint '" + motion.skeleton.name(j) +
                        "' fall outside the frame");
    }
  }
  if (motion.frame_count < 0 ||
      motion.values.size() != static_cast<std::size_t>(motion.frame_count) *
                                  static_cast<std::size_t>(motion.channels_per_frame)) {
    return make_error("BVH motion: values must hold frame_count * channels_per_frame numbers");
  }
  if (!(motion.frame_time_s > 0.0) || !std::isfinite(motion.frame_time_s)) {
    return make_error("BVH motion: frame time must be positive and finite");
  }
  if (!(motion.file_unit_to_m > 0.0) || !std::isfinite(motion.file_unit_to_m)) {
    return make_error("BVH motion: file_unit_to_m must be positive and finite");
  }
  for (JointIndex j = 0; j < joints; ++j) {
    const glm::vec3 offset = motion.skeleton.rest_offset_m(j);
    const auto end_site = motion.skeleton.end_site_m(j);
    if (!finite(offset) || (end_site && !finite(*end_site)))
      return make_error("BVH motion: an offset of joint " + excerpt(motion.skeleton.name(j)) +
                        " is not finite");
  }
  for (int frame = 0; frame < motion.frame_count; ++frame) {
    const std::span<const double> values = motion.frame_values(frame);
    for (JointIndex j = 0; j < joints; ++j) {
      for (std::size_t c = 0; c < motion.channels[j].size(); ++c) {
        const double value = values[motion.first_channel[j] + static_cast<int>(c)];
        if (!std::isfinite(value)) {
          return make_error("BVH motion: frame " + std::to_string(frame) + ", joint " +
                            excerpt(motion.skeleton.name(j)) + ", channel " +
                            std::string(bvh_channel_name(motion.channels[j][c])) + " is " +
                            (std::isnan(value) ? "NaN" : "infinite"));
        }
      }
    }
  }
  return {};
}

std::string format_bvh(const BvhMotion& motion) {
  assert(check_bvh_motion(motion).ok());
  const Skeleton& skeleton = motion.skeleton;
  const std::vector<JointIndex> order = depth_first_order(skeleton);
  std::vector<int> depth(skeleton.joint_count(), 0);
  std::string out;
  out.reserve(motion.values.size() * 12 + static_cast<std::size_t>(skeleton.joint_count()) * 120);
  out += "HIERARCHY\n";
  for (std::size_t n = 0; n < order.size(); ++n) {
    const JointIndex j = order[n];
    const JointIndex parent = skeleton.parent(j);
    depth[j] = parent == kNoJoint ? 0 : depth[parent] + 1;
    append_indent(out, depth[j]);
    out += parent == kNoJoint ? "ROOT " : "JOINT ";
    out += skeleton.name(j);
    out += '\n';
    append_indent(out, depth[j]);
    out += "{\n";
    append_indent(out, depth[j] + 1);
    const glm::dvec3* original = static_cast<std::size_t>(j) < motion.rest_offsets_file_units.size()
                                     ? &motion.rest_offsets_file_units[j]
                                     : nullptr;
    append_offset(out,
                  offset_in_file_units(skeleton.rest_offset_m(j), original, motion.file_unit_to_m));
    if (!motion.channels[j].empty()) {
      append_indent(out, depth[j] + 1);
      out += "CHANNELS ";
      out += std::to_string(motion.channels[j].size());
      for (const BvhChannel channel : motion.channels[j]) {
        out += ' ';
        out += bvh_channel_name(channel);
      }
      out += '\n';
    }
    if (const auto& end_site_m = skeleton.end_site_m(j)) {
      const bool known = static_cast<std::size_t>(j) < motion.end_sites_file_units.size() &&
                         motion.end_sites_file_units[j].has_value();
      append_indent(out, depth[j] + 1);
      out += "End Site\n";
      append_indent(out, depth[j] + 1);
      out += "{\n";
      append_indent(out, depth[j] + 2);
      append_offset(
          out, offset_in_file_units(*end_site_m, known ? &*motion.end_sites_file_units[j] : nullptr,
                                    motion.file_unit_to_m));
      append_indent(out, depth[j] + 1);
      out += "}\n";
    }
    // Close this joint and every ancestor whose last child it ends.
    const int next_depth = n + 1 < order.size() ? depth[skeleton.parent(order[n + 1])] + 1 : 0;
    for (int d = depth[j]; d >= next_depth; --d) {
      append_indent(out, d);
      out += "}\n";
    }
  }
  out += "MOTION\nFrames: ";
  out += std::to_string(motion.frame_count);
  out += "\nFrame Time: ";
  append_number(out, motion.frame_time_s);
  out += '\n';
  for (int frame = 0; frame < motion.frame_count; ++frame) {
    const std::span<const double> frame_data = motion.frame_values(frame);
    bool first = true;
    for (const JointIndex j : order) {
      for (std::size_t c = 0; c < motion.channels[j].size(); ++c) {
        if (!first)
          out += ' ';
        first = false;
        append_number(out, frame_data[motion.first_channel[j] + static_cast<int>(c)]);
      }
    }
    out += '\n';
  }
  return out;
}

Status write_bvh_file(const std::string& path, const BvhMotion& motion) {
  if (Status s = check_bvh_motion(motion); !s.ok())
    return make_error(path + ": " + s.error() + "; nothing was written");
  return replace_file_atomically(path, format_bvh(motion));
}

}  // namespace egoreach
