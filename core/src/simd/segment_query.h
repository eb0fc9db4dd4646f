#pragma once
// The segment half of an alternating projection between a segment and a batch of body
// elements: inline, so that the batches' vectorised loops take it in.

#include <algorithm>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace egoreach {

// The segment [start, start + segment]. Units: metres, any one frame.
struct SegmentQuery {
  glm::vec3 start;
  glm::vec3 segment;
  float inverse_length_sq;  // 0 for a zero-length segment, whose every parameter is 0

  SegmentQuery(glm::vec3 start_point, glm::vec3 start_to_end)
      : start(start_point),
        segment(start_to_end),
        inverse_length_sq(glm::dot(start_to_end, start_to_end) > 0.0f
                              ? 1.0f / glm::dot(start_to_end, start_to_end)
                              : 0.0f) {}

  // The parameter s in [0, 1] of the segment's point nearest to p.
  float parameter_of(glm::vec3 p) const {
    return std::min(std::max(glm::dot(p - start, segment) * inverse_length_sq, 0.0f), 1.0f);
  }
  glm::vec3 point_at(float s) const { return start + s * segment; }
};

}  // namespace egoreach
