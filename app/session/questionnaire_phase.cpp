#include "session/questionnaire_phase.h"

#include <cassert>

#include "egoreach/core/body/body_state.h"
#include "egoreach/core/instruments/scoring.h"
#include "egoreach/db/questionnaires.h"
#include "framework/questionnaire_form.h"
#include "session/played_session.h"
#include "session/stoppable_clock.h"

namespace egoreach::session {

Result<QuestionnaireOutcome> run_questionnaires(
    const db::Database& database, const db::Principal& who, std::int64_t patient_id,
    std::int64_t session_id, const std::vector<instruments::Instrument>& instruments,
    const std::string& language, PlayMode& mode, const std::atomic<bool>* stop) {
  QuestionnaireOutcome outcome;
  StoppableClock clock(mode.clock(), stop);
  games::InputSource& input = mode.input();
  const BodyModel& body = mode.body();
  const Skeleton& skeleton = input.skeleton();
  Pose pose = make_rest_pose(skeleton);
  std::vector<RigidTransform> global(static_cast<std::size_t>(skeleton.joint_count()));
  BodyState shown(body);
  games::Scene scene;
  const task::HandSample no_hand;
  for (const instruments::Instrument& instrument : instruments) {
    auto created = games::QuestionnaireForm::create(instrument, language);
    assert(created);
    games::QuestionnaireForm form = std::move(created).value();
    while (!form.complete()) {
      const auto where = [&] {
        return instrument.id + ": item " + std::to_string(form.current_item() + 1) + " of " +
               std::to_string(form.item_count()) + ": ";
      };
      const Result<double> next = clock.next_frame_s();
      if (!next) {
        outcome.unfinished = where() + next.error();
        outcome.stopped = clock.stopped();
        return outcome;
      }
      const double time_s = next.value();
      scene.form = form.page();
      input.observe(scene, no_hand, time_s);
      input.pose_at(time_s, pose);
      compute_global_transforms(skeleton, pose, global);
      shown.update(body, global);
      if (games::FramePresenter* presenter = mode.presenter()) {
        games::PresentedFrame frame;
        frame.time_s = time_s;
        frame.scene = &scene;
        frame.body = &body;
        frame.tracked = &shown;
        frame.displayed = &shown;
        frame.avatar_global = global;
        frame.tracked_global = global;
        if (Status presented = presenter->present(frame); !presented) {
          outcome.unfinished = where() + presented.error();
          return outcome;
        }
      }
      if (const auto action = input.form_action(time_s))
        form.apply(*action);
    }
    auto scored = instruments::score_answers(instrument, form.answers());
    if (!scored)
      return Error{instrument.id + ": " + scored.error()};
    db::QuestionnaireResponseData data;
    data.patient_id = patient_id;
    data.session_id = session_id;
    data.instrument = instrument.id;
    data.instrument_version = instrument.version;
    for (const auto& [item, answer] : scored.value().answers)
      data.answers[item] = answer;
    for (const instruments::NamedScore& score : scored.value().scores)
      data.scores[score.id] = score.value;
    auto stored = db::QuestionnaireRepository(database).create(who, data);
    if (!stored)
      return Error{instrument.id + ": " + stored.error()};
    outcome.stored.push_back({instrument.id, stored.value()});
  }
  return outcome;
}

}  // namespace egoreach::session
