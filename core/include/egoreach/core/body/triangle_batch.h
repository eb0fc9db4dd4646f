#pragma once
// The signed distance between a segment (an effector's axis) and each of the body's
// triangles, for every triangle at once. The triangles are prepared once per frame in
// structure-of-arrays form (edges, their plane's dual basis, outward normals) and each query
// is one branch-free loop that the compiler vectorises. This is the hot loop of egocentric
// encoding (every effector, every frame). Units: metres; all points in one frame (world).
//
// The nearest pair is exact, in closed form: the part of the segment inside the triangle's
// prism (the points that project onto the face; its ends are found from the barycentric
// coordinates, which are linear along the segment) against the face, and the segment
// against each of the three edges (closest_pair_of_segments). These candidates contain the
// nearest pair in every configuration, crossing included, so the result is continuous
// and needs no iteration.
//
// Sign: a point of the segment in the triangle's prism on its inner side, no deeper below
// the face than the triangle's inside depth there (a per-corner depth, linear over the
// face: a share of the body's thickness, see SurfaceTriangle), is inside the body; the signed
// distance of the segment is the smallest over its points (negative inside: minus the
// depth of its deepest inside point). Deeper points, and points that project outside the
// face, are outside (a point behind the back is not inside the chest, a point under the
// jaw not inside the face). So a segment crossing the triangle, or lying beneath it, has a
// negative distance however it lies, down to the inside depth.

#include <array>
#include <vector>

#include <glm/vec3.hpp>

namespace egoreach {

class TriangleBatch {
 public:
  // The columns hold a whole number of 8-float steps: the padding triangles (all corners
  // at the origin) keep the loops free of a scalar tail.
  static int padded(int count) { return (count + 7) / 8 * 8; }

  void resize(int count);
  int size() const { return count_; }
  // Stores triangle i's corners, wound so that (b - a) x (c - a) points outwards.
  void set_corners(int i, glm::vec3 a, glm::vec3 b, glm::vec3 c);
  // Triangle i's inside depth at its corners (SurfaceTriangle::inside_depth_m); 0 until set.
  void set_inside_depths(int i, const std::array<float, 3>& depth_m);
  // Derives what the queries need from the corners: call once after setting them, before
  // querying. A degenerate (collinear) triangle has no face and no inside: only its edges.
  void prepare();

  // The outward unit normal of triangle i ((0, 0, 1) for a degenerate one).
  glm::vec3 normal(int i) const { return {nx_[i], ny_[i], nz_[i]}; }
  const float* normal_x() const { return nx_.data(); }
  const float* normal_y() const { return ny_.data(); }
  const float* normal_z() const { return nz_.data(); }

  // Per triangle, the pair that realises the signed distance: the triangle's point, its
  // barycentric weights of b and c (that of a is 1 - v - w), the parameter s in [0, 1] of
  // the segment's point, the signed distance, and the unit direction from the triangle's
  // point towards the segment's one (the outward normal when they meet or the segment's
  // point is inside: then segment point = triangle point + signed distance x direction).
  struct Hits {
    std::vector<float> x, y, z, v, w, s, signed_distance_m, direction_x, direction_y, direction_z;
    void resize(int count);  // for a batch of `count` triangles (padded likewise)
  };
  // The signed distance between the segment [start, start + segment] and each triangle
  // (a zero-length segment is a point). Fills `hits`, sized for the batch, without
  // allocating.
  void closest_to_segment(glm::vec3 start, glm::vec3 segment, Hits& hits) const;

 private:
  int count_ = 0;
  std::vector<float> ax_, ay_, az_;  // the first corner
  std::vector<float> abx_, aby_, abz_, acx_, acy_, acz_, bcx_, bcy_, bcz_;
  std::vector<float> dbx_, dby_, dbz_, dcx_, dcy_, dcz_;  // the plane's dual basis
  std::vector<float> ab2_, ac2_, bc2_;                    // squared edge lengths
  std::vector<float> inv_ab2_, inv_ac2_, inv_bc2_;        // their inverses (0: no edge)
  std::vector<float> nx_, ny_, nz_;                       // outward unit normals
  std::vector<float> face_;  // 1, or -1 for a degenerate triangle: no face, only edges
  std::vector<float> depth_a_, depth_b_, depth_c_;  // inside depths at the corners
  // Scratch corners, between set_corners() and prepare().
  std::vector<float> bx_, by_, bz_, cx_, cy_, cz_;
};

}  // namespace egoreach
