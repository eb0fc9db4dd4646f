#pragma once
// Closest points from one point to every triangle of the body at once. The triangles are
// prepared once per frame in structure-of-arrays form (their plane's dual basis and edge
// data) and the query is one branch-free loop that the compiler vectorises: the
// projection's barycentric coordinates take two dot products; outside the face the nearest
// point lies on an edge whose line separates the projection from the triangle (one with a
// negative weight), so the clamped projections on those edges are compared. This is the
// hot loop of egocentric encoding (every effector, every frame).
// Units: metres; all points in one frame (world).

#include <vector>

#include <glm/vec3.hpp>

namespace egoreach {

class TriangleBatch {
 public:
  void resize(int count);
  int size() const { return static_cast<int>(ax_.size()); }
  // Prepares triangle i. Degenerate (collinear) triangles are answered by Ericson's test.
  void set(int i, glm::vec3 a, glm::vec3 b, glm::vec3 c);

  // Per triangle: the closest point and its barycentric weights of b and c (that of a is
  // 1 - v - w).
  struct Hits {
    std::vector<float> x, y, z, v, w;
    void resize(int count);
  };
  // Fills `hits` (sized for the batch) for point p. Allocation-free.
  void closest_points(glm::vec3 p, Hits& hits) const;

 private:
  std::vector<float> ax_, ay_, az_, abx_, aby_, abz_, acx_, acy_, acz_, bcx_, bcy_, bcz_;
  std::vector<float> dbx_, dby_, dbz_, dcx_, dcy_, dcz_;  // the plane's dual basis
  std::vector<float> inv_ab2_, inv_ac2_, inv_bc2_;        // 1 / squared edge lengths
  std::vector<int> degenerate_;                           // answered by Ericson's test
};

}  // namespace egoreach
