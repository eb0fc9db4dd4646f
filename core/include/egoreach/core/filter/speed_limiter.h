#pragma once
// Bounds the speed of a point between successive samples: each output moves at most
// max_speed_m_per_s * dt from the previous output towards the input, along the straight
// line. It keeps a weight jump in the egocentric decoding from teleporting the virtual
// hand (SPEC section 3); the output catches up as soon as the input slows down.
// Units: positions in metres (one frame throughout), timestamps in seconds, speed in m/s.
// Nothing is allocated.
// Opt-in: nothing in core applies it unless the caller asks (batch processing of motion
// files runs unfiltered by default).

#include <glm/vec3.hpp>

namespace egoreach {

class SpeedLimiter {
 public:
  // max_speed_m_per_s > 0.
  explicit SpeedLimiter(float max_speed_m_per_s);

  // The first sample (after construction or reset) passes through. A timestamp not after
  // the previous one returns the previous output unchanged.
  glm::vec3 limit(glm::vec3 pos_m, double timestamp_s);
  void reset();

  float max_speed_m_per_s() const { return max_speed_m_per_s_; }

 private:
  float max_speed_m_per_s_;
  glm::vec3 last_output_m_{0.0f};
  double last_timestamp_s_ = 0.0;
  bool has_sample_ = false;
};

}  // namespace egoreach
