#pragma once
// The patient the session tests play: right-handed, right arm affected (unless
// `affected_side` says "left"), 1.7 m tall, with a
// program of every game at a fixed +1.5 dB within [-1, +2] dB (the first session's change
// limit, 1 dB from 0 dB, brings it to +1 dB), 30 trials a session.

#include <cstdint>
#include <string>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/programs.h"

namespace egoreach::test {

// The new patient's id.
inline Result<std::int64_t> create_played_patient(const db::Database& database,
                                                  const std::string& pseudonym,
                                                  const std::string& affected_side = "right") {
  const db::Principal op = db::Principal::local_operator();
  db::PatientData patient;
  patient.pseudonym = pseudonym;
  patient.handedness = "right";
  patient.affected_side = affected_side;
  patient.height_m = 1.7;
  auto id = db::PatientRepository(database).create(op, patient);
  if (!id)
    return Error{id.error()};
  db::ProgramData program;
  program.patient_id = id.value();
  program.name = "test";
  program.games = {"reaching", "self-touch", "calibration"};
  program.trials_per_session = 30;
  program.gain_policy = "fixed";
  program.gain_db = 1.5;
  program.min_gain_db = -1.0;
  program.max_gain_db = 2.0;
  if (auto created = db::ProgramRepository(database).create(op, program); !created)
    return Error{created.error()};
  return id.value();
}

}  // namespace egoreach::test
