#pragma once
// Which questionnaires the kiosk asks its patient, from what is already stored (no list of
// its own): after the patient's latest completed session of the active program, the
// Virtual Embodiment Questionnaire (VEQ) about that session unless it was answered; and
// once per program, when the patient has completed as many of its sessions as it
// prescribes a week, the System Usability Scale (SUS) unless a session of that program
// already has one. Each answer is stored against the session it follows.

#include <cstdint>
#include <string>
#include <vector>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"

namespace egoreach::ui {

struct DueQuestionnaire {
  std::string instrument;  // "veq", "sus"
  std::int64_t session_id = 0;
};

// In the order asked (VEQ first).
Result<std::vector<DueQuestionnaire>> due_questionnaires(const db::Database& database,
                                                         const db::Principal& who,
                                                         std::int64_t patient_id);

}  // namespace egoreach::ui
