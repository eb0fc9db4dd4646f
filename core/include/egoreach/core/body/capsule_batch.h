#pragma once
// Closest points between the body's limb capsules and a segment, for every capsule at once:
// the structure-of-arrays companion of TriangleBatch (one vectorised loop; a body has 8
// capsules, one AVX2 step). Units: metres; all points in one frame (world).

#include <vector>

#include <glm/vec3.hpp>

namespace egoreach {

struct SegmentQuery;

class CapsuleBatch {
 public:
  void resize(int count);
  int size() const { return static_cast<int>(start_x_.size()); }
  // Capsule i: the segment [start, end] thickened by radius_m.
  void set(int i, glm::vec3 start, glm::vec3 end, float radius_m);

  // Per capsule: the nearest surface point, the outward normal there, its parameter t in
  // [0, 1] along the axis and the parameter s in [0, 1] of the query segment's point paired
  // with it.
  struct Hits {
    std::vector<float> x, y, z, normal_x, normal_y, normal_z, t, s;
    void resize(int count);
  };
  // The nearest pair between the segment [start, start + segment] and each capsule's
  // surface, by the same two rounds of alternating projections from `first` as
  // TriangleBatch::closest_to_segment. On a capsule's axis any radial direction is as near:
  // the normal is then a fixed perpendicular of the axis. Allocation-free.
  void closest_to_segment(glm::vec3 start, glm::vec3 segment, glm::vec3 first, Hits& hits) const;

 private:
  // One round for every capsule, as TriangleBatch's.
  template <bool kFromPairedPoint>
  void project(glm::vec3 point, const SegmentQuery& segment, Hits& hits) const;

  std::vector<float> start_x_, start_y_, start_z_, axis_x_, axis_y_, axis_z_;  // end - start
  std::vector<float> inverse_length_sq_, radius_m_;
  std::vector<float> across_x_, across_y_, across_z_;  // a unit perpendicular of the axis
};

}  // namespace egoreach
