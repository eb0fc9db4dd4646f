#pragma once
// Trials: one reach of a session, with its outcome and kinematic metrics, committed in
// its own transaction as soon as it ends (with its motion recording, when there is one).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"

namespace egoreach::db {

struct TrialRecord {
  std::int64_t session_id = 0;
  int trial_index = 0;  // 0-based, unique within the session
  std::int64_t started_at_ms = 0;
  std::int64_t ended_at_ms = 0;
  glm::dvec3 target_pos_world_m{0.0};  // world frame (Y up), metres
  double gain_db = 0.0;
  bool success = false;
  std::optional<double> movement_time_s;
  std::optional<double> peak_speed_m_s;
  std::optional<double> path_length_ratio;  // path length / straight distance, >= 1
  std::optional<double> sparc;              // spectral arc length (dimensionless, <= 0)
  std::optional<double> ldlj;               // log dimensionless jerk (dimensionless)
  std::optional<bool> detected;             // the patient said they noticed the distortion
  // The complete trial record (targets, every reach's metrics on the real and displayed
  // hands with the rules used, the displayed-hand trajectory) as JSON object text, stored
  // as given. Empty for trials recorded before schema version 4.
  std::optional<std::string> details_json;
};

struct Trial {
  std::int64_t id = 0;
  TrialRecord record;
};

// An encoded motion recording (motion_format.h) stored with its trial.
struct MotionBlob {
  int joint_count = 0;
  int frame_count = 0;
  std::string bytes;
};

// One session of a patient's progress (the dashboard's progress chart).
struct SessionProgress {
  std::int64_t session_id = 0;
  std::int64_t started_at_ms = 0;
  std::string game;
  std::int64_t trial_count = 0;
  double success_rate = 0.0;  // 0..1
  std::optional<double> mean_gain_db;
  std::optional<double> mean_peak_speed_m_s;
  std::optional<double> mean_movement_time_s;
};

class TrialRepository {
 public:
  explicit TrialRepository(const Database& db) : db_(db) {}

  // Staff, or the kiosk of the session's patient; the session must be active.
  Result<std::int64_t> commit(const Principal& who, const TrialRecord& trial,
                              const std::optional<MotionBlob>& motion = std::nullopt);
  Result<std::vector<Trial>> list_for_session(const Principal& who, std::int64_t session_id) const;
  Result<std::vector<Trial>> list_for_patient(const Principal& who, std::int64_t patient_id) const;
  Result<std::optional<MotionBlob>> motion(const Principal& who, std::int64_t trial_id) const;
  Result<std::vector<SessionProgress>> progress(const Principal& who,
                                                std::int64_t patient_id) const;

 private:
  const Database& db_;
};

// Errors name the field: out-of-range or non-finite values, details_json that is not the
// text of one JSON object.
Status validate_trial(const TrialRecord& trial);

}  // namespace egoreach::db
