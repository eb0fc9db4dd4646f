#pragma once
// Egocentric encoding and decoding of an end effector's goal against the body surface
// (SPEC section 3; Molla, Galvan Debarba & Boulic 2018, with the thesis's changes):
//
//   encode:  for each body element i (not of the effector's own limb), x_i = the element's
//            point nearest to the effector's surface, v_i = effector surface point - x_i,
//            stored in the element's local frame with x_i's local parameters;
//            lambda_i = 1 / max(g_i, eps)^k * max(cos(alpha_i), eps), normalised to sum 1,
//            g_i the signed gap;
//   decode:  p' = sum_i lambda_i (x'_i + D(v'_i) + the effector's own offsets), on the same
//            body or another one (x'_i rebuilt from the local parameters).
//
// The effector's goal p is its palm centre (ankle for a foot); the gap g_i is the exact
// signed distance between the effector's own capsule and element i (triangle_batch.h,
// capsule_batch.h): 0 for a touch, negative inside a capsule or beneath a trunk or head
// triangle. A touch or a penetration has the largest weight, 1 / eps^k, and is never
// distorted, so no gain moves it; eps is small enough that the other elements' share of a
// touching goal's displacement is negligible (below 0.1 mm at +-9 dB on the calibrated
// bodies). All positions are world-frame metres.

#include <vector>

#include <glm/vec3.hpp>

#include "egoreach/core/body/body_model.h"
#include "egoreach/core/body/body_state.h"
#include "egoreach/core/distortion/distortion.h"

namespace egoreach {

// The range offered for k: with eps = 1 mm, 1 / eps^k stays far inside float up to k = 8.
inline constexpr double kMinProximityExponent = 0.25;
inline constexpr double kMaxProximityExponent = 8.0;

struct EgocentricParams {
  float proximity_exponent = 2.0f;  // k: 1 is Molla's original, 2 the thesis's (section 3.2)
  // Below this gap the proximity weight stops growing: 1 / eps^k for every touch or
  // penetration. The leak of the other elements' displacement into a touching goal is
  // about (factor - 1) eps^k sum_j 1 / g_j^(k-1) (their normalised weights times their
  // gaps): with eps = 1 mm it reached millimetres at +9 dB; 10 um keeps it under a micrometre.
  float proximity_epsilon_m = 1e-5f;
  float orthogonality_epsilon = 1e-2f;
  // Scale |v_i| by the kinematic path from element i to the effector (Molla's tau), for
  // decoding on a body of other proportions. Needless (and skipped) on the same body.
  bool normalise_by_path = false;
  // Store each element's local parameters (surface point, frame directions), which decoding
  // on another pose or body needs. The same-pose path (goal_displacement_in_encoding_pose,
  // the per-frame pipeline) uses only gaps, weights and world directions and skips them.
  bool local_parameters = true;
};

// One element's share of an effector's goal.
struct ElementCoordinate {
  int element;                // index into the body's elements
  glm::vec3 surface_param;    // triangle: barycentric (a, b, c); capsule: (t along axis, 0, 0)
  glm::vec3 normal_local;     // capsule only: outward normal at x_i, in the capsule's frame
  glm::vec3 direction_local;  // unit direction of v_i in the element's frame
  glm::vec3 direction_world;  // the same in the world frame of the encoding pose
  float gap_m;                // signed |v_i|: the effector surface's distance to x_i (< 0 inside)
  float effector_param;       // where along the effector's axis its nearest point lies
  float weight;               // lambda_i, normalised
  float path_length_m;        // tau_i (1 when not normalising)
};

// An effector's goal encoded against the body: one column per quantity of
// ElementCoordinate, indexed by body element (the triangles, then the capsules), so that
// encoding and same-pose decoding run as vectorised loops over the whole body. Elements
// the effector is not encoded against (its own limb) have weight 0. Sized once for a body
// (reserve_coordinates), then reused every frame without allocating.
struct EgocentricCoordinates {
  Effector effector = Effector::kRightHand;
  std::vector<int> elements;  // the elements encoded against, as BodyModel lists them
  std::vector<float> weight, gap_m, effector_param, path_length_m;
  std::vector<float> direction_x, direction_y, direction_z;  // world
  // Set with EgocentricParams::local_parameters only.
  std::vector<glm::vec3> surface_param, normal_local, direction_local;
  float nearest_gap_m = 0.0f;  // the smallest gap: < ~1 cm is a self-contact
  int nearest_element = -1;

  // Scratch of encode_effector: the nearest pairs, and which elements are encoded against.
  TriangleBatch::Hits triangle_hits;
  CapsuleBatch::Hits capsule_hits;
  std::vector<float> included;

  // Element e's coordinate, gathered from the columns.
  ElementCoordinate at(int e) const;
};

// Sizes the columns for every element of the body, so that encode() never allocates.
void reserve_coordinates(const BodyModel& body, EgocentricCoordinates& out);

// Encodes the effector's current goal (from `state`) against the body in the same pose.
// Local parameters need a state with triangle frames (BodyState::Detail::kSurfaceAndFrames).
void encode_effector(const BodyModel& body, const BodyState& state, Effector effector,
                     const EgocentricParams& params, EgocentricCoordinates& out);

// Decodes on `body` in `state` (the same body, or another with the same landmarks), with
// distortion D applied to every gap. Returns the effector's goal (palm centre / ankle).
glm::vec3 decode_effector(const BodyModel& body, const BodyState& state,
                          const EgocentricCoordinates& coordinates, const Distortion& distortion,
                          const EgocentricParams& params);

// The distorted goal minus the goal, decoded on the body and pose that were encoded:
// there every x_i is unchanged, so p' - p = sum_i lambda_i dir_i (f(|v_i|) - |v_i|).
// Equal to decode_effector(...) - goal, at a fraction of its cost (the per-frame path).
glm::vec3 goal_displacement_in_encoding_pose(const EgocentricCoordinates& coordinates,
                                             const Distortion& distortion);

}  // namespace egoreach
