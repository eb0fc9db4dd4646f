#pragma once
// Closest points between the body's triangles and a point or a segment, for every triangle
// at once. The triangles are prepared once per frame in structure-of-arrays form (edges,
// their plane's dual basis, outward normals) and each query is one branch-free loop that
// the compiler vectorises: the projection's barycentric coordinates take two dot products;
// outside the face the nearest point lies on an edge whose line separates the projection
// from the triangle (one with a negative weight), so the clamped projections on those
// edges are compared. This is the hot loop of egocentric encoding (every effector, every
// frame). Units: metres; all points in one frame (world).

#include <vector>

#include <glm/vec3.hpp>

namespace egoreach {

struct SegmentQuery;

class TriangleBatch {
 public:
  // The columns hold a whole number of 8-float steps: the padding triangles (all corners
  // at the origin) keep the loops free of a scalar tail.
  static int padded(int count) { return (count + 7) / 8 * 8; }

  void resize(int count);
  int size() const { return count_; }
  // Stores triangle i's corners, wound so that (b - a) x (c - a) points outwards.
  void set_corners(int i, glm::vec3 a, glm::vec3 b, glm::vec3 c);
  // Derives what the queries need from the corners: call once after setting them, before
  // querying. A degenerate (collinear) triangle is answered as Ericson's test does: the
  // nearest point of its edges.
  void prepare();

  // The outward unit normal of triangle i ((0, 0, 1) for a degenerate one).
  glm::vec3 normal(int i) const { return {nx_[i], ny_[i], nz_[i]}; }
  const float* normal_x() const { return nx_.data(); }
  const float* normal_y() const { return ny_.data(); }
  const float* normal_z() const { return nz_.data(); }

  // Per triangle: the point of the pair on the triangle, its barycentric weights of b and c
  // (that of a is 1 - v - w), and the parameter s in [0, 1] of the segment's point.
  struct Hits {
    std::vector<float> x, y, z, v, w, s;
    void resize(int count);  // for a batch of `count` triangles (padded likewise)
  };
  // The nearest pair between the segment [start, start + segment] and each triangle, by
  // alternating projections from `first`: triangle, segment, triangle, segment. Both sets
  // are convex, so each round brings the pair closer; two rounds are within a millimetre
  // on a body mesh. A zero-length segment gives every triangle's point nearest to `start`.
  // Fills `hits`, sized for the batch, without allocating.
  void closest_to_segment(glm::vec3 start, glm::vec3 segment, glm::vec3 first, Hits& hits) const;

 private:
  // One round for every triangle: from `point`, or from the segment's point paired in the
  // previous round (hits.s).
  template <bool kFromPairedPoint>
  void project(glm::vec3 point, const SegmentQuery& segment, Hits& hits) const;

  int count_ = 0;
  std::vector<float> ax_, ay_, az_, bx_, by_, bz_, cx_, cy_, cz_;  // the corners
  std::vector<float> abx_, aby_, abz_, acx_, acy_, acz_, bcx_, bcy_, bcz_;
  std::vector<float> dbx_, dby_, dbz_, dcx_, dcy_, dcz_;  // the plane's dual basis
  std::vector<float> inv_ab2_, inv_ac2_, inv_bc2_;        // 1 / squared edge lengths
  std::vector<float> nx_, ny_, nz_;                       // outward unit normals
  std::vector<float> face_;  // 1, or -1 for a degenerate triangle: no face, only edges
};

}  // namespace egoreach
