#include "kiosk/due_questionnaires.h"

#include <algorithm>
#include <set>

#include "egoreach/db/programs.h"
#include "egoreach/db/questionnaires.h"
#include "egoreach/db/sessions.h"

namespace egoreach::ui {

Result<std::vector<DueQuestionnaire>> due_questionnaires(const db::Database& database,
                                                         const db::Principal& who,
                                                         std::int64_t patient_id) {
  auto program = db::ProgramRepository(database).active_for_patient(who, patient_id);
  if (!program)
    return make_error(program.error());
  std::vector<DueQuestionnaire> out;
  if (!program.value())
    return out;
  auto sessions = db::SessionRepository(database).list_for_patient(who, patient_id);
  if (!sessions)
    return make_error(sessions.error());
  auto responses = db::QuestionnaireRepository(database).list_for_patient(who, patient_id);
  if (!responses)
    return make_error(responses.error());
  std::vector<const db::Session*> completed;
  std::set<std::int64_t> of_program;
  for (const db::Session& s : sessions.value()) {
    if (s.program_id != program.value()->id)
      continue;
    of_program.insert(s.id);
    if (s.status == db::SessionStatus::kCompleted)
      completed.push_back(&s);
  }
  if (completed.empty())
    return out;
  const db::Session* latest = *std::max_element(
      completed.begin(), completed.end(), [](const db::Session* a, const db::Session* b) {
        return std::pair(a->started_at_ms, a->id) < std::pair(b->started_at_ms, b->id);
      });
  const auto answered = [&](const std::string& instrument, const auto& session_matches) {
    return std::any_of(responses.value().begin(), responses.value().end(),
                       [&](const db::QuestionnaireResponse& r) {
                         return r.data.instrument == instrument && r.data.session_id &&
                                session_matches(*r.data.session_id);
                       });
  };
  if (!answered("veq", [&](std::int64_t id) { return id == latest->id; }))
    out.push_back({"veq", latest->id});
  if (static_cast<int>(completed.size()) >= program.value()->data.sessions_per_week &&
      !answered("sus", [&](std::int64_t id) { return of_program.count(id) > 0; }))
    out.push_back({"sus", latest->id});
  return out;
}

}  // namespace egoreach::ui
