// egoreach-cli encode: the egocentric coordinates of a recording's frames, one JSON object
// per frame and line (SPEC section 8), with each element's world geometry, so that anyone
// can check the gaps and weights the pipeline uses: the effector's capsule, and for every
// body element its corners, normal and inside depths (triangle) or axis and radius
// (capsule), the signed gap between the effector's capsule and the element's surface, and
// the normalised weight (0 for the effector's own limb). World frame, metres.

#include <charconv>
#include <cstdio>
#include <string>

#include "cli/commands/commands.h"
#include "cli/commands/motion_options.h"
#include "cli/json_writer.h"
#include "egoreach/core/body/body_state.h"
#include "egoreach/core/egocentric/egocentric_coordinates.h"
#include "egoreach/core/task/self_contact.h"

namespace egoreach::cli {
namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "egoreach-cli encode: %s\n", message.c_str());
  return 1;
}

// A float as the double with its shortest decimal form, so that the output reads
// 0.0123457 rather than the float's exact binary value.
double shortest(float value) {
  char buffer[32];
  const auto written = std::to_chars(buffer, buffer + sizeof buffer, value);
  double out = 0.0;
  std::from_chars(buffer, written.ptr, out);
  return out;
}

void point(JsonWriter& json, glm::vec3 p, std::string_view key = {}) {
  json.begin_array(key)
      .field({}, shortest(p.x))
      .field({}, shortest(p.y))
      .field({}, shortest(p.z))
      .end_array();
}

// --frames A:B (A included, B excluded; either may be left out).
Result<std::pair<int, int>> frame_range(const ArgumentList& args, int frame_count) {
  const auto text = args.value("frames");
  if (!text)
    return std::pair{0, frame_count};
  const std::size_t colon = text->find(':');
  const auto parse = [&](std::string_view part, int fallback) -> Result<int> {
    if (part.empty())
      return fallback;
    int value = 0;
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (error != std::errc() || end != part.data() + part.size() || value < 0)
      return make_error("--frames: '" + *text + "' is not A:B with frame numbers A < B");
    return value;
  };
  if (colon == std::string::npos)
    return make_error("--frames: '" + *text + "' is not A:B with frame numbers A < B");
  auto first = parse(std::string_view(*text).substr(0, colon), 0);
  if (!first)
    return Error{first.error()};
  auto last = parse(std::string_view(*text).substr(colon + 1), frame_count);
  if (!last)
    return Error{last.error()};
  if (first.value() >= last.value() || last.value() > frame_count) {
    return make_error("--frames " + *text + ": the recording has frames 0 to " +
                      std::to_string(frame_count - 1));
  }
  return std::pair{first.value(), last.value()};
}

std::string element_id(const BodyModel& body, int element) {
  if (!body.is_triangle(element))
    return body.capsules[element - body.triangles.size()].name;
  std::string id;
  for (const int p : body.triangles[element].points)
    id += (id.empty() ? "" : "/") + body.points[p].name;
  return id;
}

}  // namespace

int run_encode_command(const std::vector<std::string>& raw_args) {
  const OptionSpec spec{{"in", "body", "frames", "effectors", "proximity-exponent", "units"}, {}};
  auto parsed = ArgumentList::parse("encode", raw_args, spec);
  if (!parsed)
    return fail(parsed.error());
  const ArgumentList& args = parsed.value();
  if (!args.positional().empty())
    return fail("unexpected argument '" + args.positional()[0] + "'");
  const auto in_path = args.value("in");
  if (!in_path)
    return fail("--in IN.bvh is required");
  auto effectors = effectors_from_options(args);
  if (!effectors)
    return fail(effectors.error());
  auto read_options = bvh_options(args);
  if (!read_options)
    return fail(read_options.error());
  EgocentricParams params;
  params.local_parameters = false;  // gaps, weights and directions: what the pipeline uses
  if (auto k = proximity_exponent_from_options(args, params.proximity_exponent); !k)
    return fail(k.error());

  auto motion = read_bvh_file(*in_path, read_options.value());
  if (!motion)
    return fail(motion.error());
  auto body = load_body(motion.value(), args.value("body"));
  if (!body)
    return fail(*in_path + ": " + body.error());
  auto range = frame_range(args, motion.value().frame_count);
  if (!range)
    return fail(*in_path + ": " + range.error());

  const BvhMotion& m = motion.value();
  const BodyModel& b = body.value();
  BodyState state(b, BodyState::Detail::kSurface);
  EgocentricCoordinates coordinates;
  reserve_coordinates(b, coordinates);
  std::vector<RigidTransform> global(m.skeleton.joint_count());
  Pose pose = m.pose_at(0);
  for (int frame = range.value().first; frame < range.value().second; ++frame) {
    m.pose_at(frame, pose);
    compute_global_transforms(m.skeleton, pose, global);
    state.update(b, global);
    JsonWriter json;
    json.begin_object().field("frame", frame).begin_object("effectors");
    for (int e = 0; e < kEffectorCount; ++e) {
      if (!effectors.value()[e])
        continue;
      const Effector effector = kAllEffectors[e];
      encode_effector(b, state, effector, params, coordinates);
      json.begin_object(effector_name(effector));
      json.begin_array("axis");
      point(json, state.effector_base_world_m[e]);
      point(json, state.effector_base_world_m[e] + state.effector_axis_world_m[e]);
      json.end_array()
          .field("radius", shortest(b.effector(effector).radius_m))
          .field("contact", coordinates.nearest_gap_m < task::kSelfContactGapM)
          .begin_array("elements");
      for (int element = 0; element < b.element_count(); ++element) {
        json.begin_object().field("id", element_id(b, element));
        if (b.is_triangle(element)) {
          json.field("kind", "triangle").begin_array("points");
          for (const int p : b.triangles[element].points)
            point(json, state.point_pos_world_m[p]);
          json.end_array();
          point(json, state.triangle_batch.normal(element), "normal");
          // How deep beneath the face a point counts as inside (triangle_batch.h).
          const auto& depth = b.triangles[element].inside_depth_m;
          point(json, {depth[0], depth[1], depth[2]}, "inside_depth_m");
        } else {
          const int c = element - static_cast<int>(b.triangles.size());
          json.field("kind", "capsule").begin_array("points");
          point(json, state.capsule_start_world_m[c]);
          point(json, state.capsule_end_world_m[c]);
          json.end_array().field("radius", shortest(b.capsules[c].radius_m));
        }
        json.field("gap_m", shortest(coordinates.gap_m[element]))
            .field("weight", shortest(coordinates.weight[element]))
            .end_object();
      }
      json.end_array().end_object();
    }
    json.end_object().end_object();
    std::printf("%s\n", json.str().c_str());
  }
  std::fflush(stdout);
  return 0;
}

}  // namespace egoreach::cli
