// XR_EGOREACH_simulated_patient: the scene the application describes, handed to the pose
// source (positions brought into STAGE at the scene's time), and the patient's answer.

#include <cmath>

#include "api.h"
#include "entry_points.h"
#include "session.h"
#include "spaces.h"

namespace egoreach::simxr::api {
namespace {

bool finite(const XrVector3f& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

glm::vec3 to_glm(const XrVector3f& v) {
  return {v.x, v.y, v.z};
}

}  // namespace

XrResult xrSetSimulatedPatientSceneEGOREACH(XrSession session,
                                            const XrSimulatedPatientSceneEGOREACH* scene) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if (!has_type(scene, XR_TYPE_SIMULATED_PATIENT_SCENE_EGOREACH))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "not an XrSimulatedPatientSceneEGOREACH");
    const Space* space = runtime().spaces.find(raw(scene->space));
    if (space == nullptr || space->session != raw(session))
      return fail(XR_ERROR_HANDLE_INVALID, where, "unknown space");
    if (scene->time <= 0)
      return fail(XR_ERROR_TIME_INVALID, where, "time " + std::to_string(scene->time));
    if (!finite(scene->targetPosition) || !finite(scene->displayedHandPosition) ||
        !finite(scene->yesButtonPosition) || !finite(scene->noButtonPosition) ||
        !std::isfinite(scene->questionGainDb) || !(scene->targetRadius >= 0.0f))
      return fail(XR_ERROR_VALIDATION_FAILURE, where, "a value is not finite, or the radius < 0");
    PatientScene seen;
    if (scene->reachingHand != XR_NULL_PATH) {
      const Instance& instance = *runtime().instance;
      if (instance.paths.find(scene->reachingHand) == nullptr)
        return fail(XR_ERROR_PATH_INVALID, where, "unknown reachingHand path");
      const int hand = device_index(instance, scene->reachingHand);
      if (hand < 0 || is_tracker_device(hand))
        return fail(XR_ERROR_PATH_UNSUPPORTED, where,
                    "reachingHand must be /user/hand/left or /user/hand/right");
      seen.hand = hand == 0 ? task::Handedness::kLeft : task::Handedness::kRight;
    }
    const auto in_stage = locate_in_stage(*s, *space, scene->time);
    if (!in_stage)
      return XR_SUCCESS;  // the space is not located now: the patient sees nothing new
    const auto world = [&](const XrVector3f& v) { return in_stage->apply(to_glm(v)); };
    seen.time_s = session_seconds(*s, scene->time);
    seen.target_active = scene->targetActive == XR_TRUE;
    seen.target_serial = scene->targetSerial;
    seen.target_m = world(scene->targetPosition);
    seen.target_radius_m = scene->targetRadius;
    seen.target_on_body = scene->targetOnBody == XR_TRUE;
    seen.target_held = scene->targetHeld == XR_TRUE;
    if (scene->displayedHandValid == XR_TRUE)
      seen.displayed_hand_m = world(scene->displayedHandPosition);
    seen.question_active = scene->questionActive == XR_TRUE;
    seen.question_serial = scene->questionSerial;
    seen.question_gain_db = scene->questionGainDb;
    if (scene->answerButtonsValid == XR_TRUE)
      seen.buttons_m =
          std::array<glm::vec3, 2>{world(scene->yesButtonPosition), world(scene->noButtonPosition)};
    for (const auto* chained = static_cast<const XrBaseInStructure*>(scene->next);
         chained != nullptr; chained = chained->next) {
      if (chained->type != XR_TYPE_SIMULATED_PATIENT_FORM_EGOREACH)
        continue;
      const auto* form = reinterpret_cast<const XrSimulatedPatientFormEGOREACH*>(chained);
      if (form->buttonCount < 2 ||
          form->buttonCount > XR_SIMULATED_PATIENT_MAX_FORM_BUTTONS_EGOREACH ||
          form->selectedButton < -1 ||
          form->selectedButton >= static_cast<std::int32_t>(form->buttonCount) - 1)
        return fail(XR_ERROR_VALIDATION_FAILURE, where, "a form's button count or selection");
      PatientScene::Form page;
      page.serial = form->formSerial;
      page.selected = form->selectedButton;
      for (std::uint32_t b = 0; b < form->buttonCount; ++b) {
        if (!finite(form->buttonPositions[b]))
          return fail(XR_ERROR_VALIDATION_FAILURE, where, "a form's button is not finite");
        page.buttons_m.push_back(world(form->buttonPositions[b]));
      }
      seen.form = std::move(page);
    }
    s->poses->observe(seen);
    return XR_SUCCESS;
  });
}

XrResult xrGetSimulatedPatientAnswerEGOREACH(XrSession session,
                                             XrSimulatedPatientAnswerStateEGOREACH* answer) {
  return guarded(__func__, [&, where = __func__]() -> XrResult {
    std::lock_guard lock(runtime().mutex);
    Session* s = nullptr;
    if (const XrResult r = find_session(where, session, &s); XR_FAILED(r))
      return r;
    if (!has_type(answer, XR_TYPE_SIMULATED_PATIENT_ANSWER_STATE_EGOREACH))
      return fail(XR_ERROR_VALIDATION_FAILURE, where,
                  "not an XrSimulatedPatientAnswerStateEGOREACH");
    const auto given = s->poses->answer();
    answer->questionSerial = given ? given->question_serial : 0;
    answer->answer = !given           ? XR_SIMULATED_PATIENT_ANSWER_NONE_EGOREACH
                     : given->noticed ? XR_SIMULATED_PATIENT_ANSWER_NO_EGOREACH
                                      : XR_SIMULATED_PATIENT_ANSWER_YES_EGOREACH;
    return XR_SUCCESS;
  });
}

}  // namespace egoreach::simxr::api
