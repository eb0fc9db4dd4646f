#pragma once
// The questionnaires a session asks after its last trial (egoreach-play --questionnaire),
// answered by the patient on the mode's panel: each instrument in turn, item after item
// (games/framework/questionnaire_form.h), the frames coming from the mode's clock, input and
// presenter as during the trials (the avatar in the tracked pose, no distortion). Each
// completed questionnaire is scored by core's scorer and stored at once as a response of
// the session's patient with the instrument's id and version and the session's id. One left
// unfinished (the headset taken off or lost, the window closed, a stop request) stores
// nothing of it: no partial response; the trials and the questionnaires completed before
// it stay.

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "egoreach/core/instruments/instrument.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"

namespace egoreach::session {

class PlayMode;  // played_session.h

struct StoredQuestionnaire {
  std::string instrument;
  std::int64_t response_id = 0;
};

struct QuestionnaireOutcome {
  std::vector<StoredQuestionnaire> stored;  // in the order asked
  // Why a questionnaire was left unfinished ("veq: item 3 of 12: ..."); nothing of it stored.
  std::optional<std::string> unfinished;
  bool stopped = false;  // a stop request left it unfinished
};

// Precondition: every instrument is one a QuestionnaireForm accepts. Errors: the response
// could not be scored or stored.
Result<QuestionnaireOutcome> run_questionnaires(
    const db::Database& database, const db::Principal& who, std::int64_t patient_id,
    std::int64_t session_id, const std::vector<instruments::Instrument>& instruments,
    const std::string& language, PlayMode& mode, const std::atomic<bool>* stop);

}  // namespace egoreach::session
