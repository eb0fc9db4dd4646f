#pragma once
// The signed distance between a segment (an effector's axis) and each of the body's limb
// capsules, for every capsule at once: the structure-of-arrays companion of TriangleBatch
// (one vectorised loop; a body has 8 capsules, one AVX2 step). The nearest pair of the
// segment and the capsule's axis is exact (closest_pair_of_segments); the signed distance
// is their distance minus the capsule's radius, negative inside the capsule at any depth.
// Units: metres; all points in one frame (world).

#include <vector>

#include <glm/vec3.hpp>

namespace egoreach {

class CapsuleBatch {
 public:
  void resize(int count);
  int size() const { return static_cast<int>(start_x_.size()); }
  // Capsule i: the segment [start, end] thickened by radius_m.
  void set(int i, glm::vec3 start, glm::vec3 end, float radius_m);

  // Per capsule: the surface point of the nearest pair, the outward normal there (also the
  // direction from the capsule's axis towards the segment's point), its parameter t in [0,
  // 1] along the axis, the parameter s in [0, 1] of the segment's point, and the signed
  // distance (segment point = surface point + signed distance x normal).
  struct Hits {
    std::vector<float> x, y, z, normal_x, normal_y, normal_z, t, s, signed_distance_m;
    void resize(int count);
  };
  // The signed distance between the segment [start, start + segment] and each capsule's
  // surface. Where the segment crosses a capsule's axis any radial direction is as near:
  // the normal is then a fixed perpendicular of the axis. Allocation-free.
  void closest_to_segment(glm::vec3 start, glm::vec3 segment, Hits& hits) const;

 private:
  std::vector<float> start_x_, start_y_, start_z_, axis_x_, axis_y_, axis_z_;  // end - start
  std::vector<float> length_sq_, inverse_length_sq_, radius_m_;
  std::vector<float> across_x_, across_y_, across_z_;  // a unit perpendicular of the axis
};

}  // namespace egoreach
