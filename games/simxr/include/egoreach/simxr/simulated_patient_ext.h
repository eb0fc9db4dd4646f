/* XR_EGOREACH_simulated_patient: a vendor extension of EgoReach's simulated OpenXR runtime
 * (games/simxr). Its scripted patient cannot see the application's scene, so the application
 * describes, once per frame, what the patient would see: the target to reach, the hand as it
 * is displayed (after the distortion), and the detection question with its yes/no buttons.
 * The patient reaches for each new target, corrects from what it sees, and answers the
 * question after a reaction time, both by pointing the reaching hand's aim pose at the chosen
 * button and pressing select (when the buttons are given) and through
 * xrGetSimulatedPatientAnswerEGOREACH. A questionnaire's page (version 2) is described by an
 * XrSimulatedPatientFormEGOREACH chained to the scene; the patient answers it by pointing and
 * selecting too (the runtime's questionnaire answer policy, EGOREACH_SIMXR_QUESTIONNAIRE_ANSWERS).
 * An application uses it only when xrEnumerateInstanceExtensionProperties lists it (a real runtime
 * never does) and it was enabled in xrCreateInstance; the functions are fetched with
 * xrGetInstanceProcAddr.
 *
 * C, OpenXR style. Units: metres, seconds (XrTime in nanoseconds), dB. Positions are in the
 * space given, located at the time given. */
#ifndef EGOREACH_SIMXR_SIMULATED_PATIENT_EXT_H_
#define EGOREACH_SIMXR_SIMULATED_PATIENT_EXT_H_ 1

#include <openxr/openxr.h>

#ifdef __cplusplus
extern "C" {
#endif

#define XR_EGOREACH_simulated_patient 1
#define XR_EGOREACH_simulated_patient_SPEC_VERSION 2
#define XR_EGOREACH_SIMULATED_PATIENT_EXTENSION_NAME "XR_EGOREACH_simulated_patient"

/* Structure types of an extension number far above the registered ones (9901). */
#define XR_TYPE_SIMULATED_PATIENT_SCENE_EGOREACH ((XrStructureType)1009900000)
#define XR_TYPE_SIMULATED_PATIENT_ANSWER_STATE_EGOREACH ((XrStructureType)1009900001)
#define XR_TYPE_SIMULATED_PATIENT_FORM_EGOREACH ((XrStructureType)1009900002)
#define XR_SIMULATED_PATIENT_MAX_FORM_BUTTONS_EGOREACH 16

/* The answer to "Did the movements you saw exactly correspond to the movements you
 * performed?": YES = nothing noticed, NO = the distortion was noticed. */
typedef enum XrSimulatedPatientAnswerEGOREACH {
  XR_SIMULATED_PATIENT_ANSWER_NONE_EGOREACH = 0, /* not answered (yet) */
  XR_SIMULATED_PATIENT_ANSWER_YES_EGOREACH = 1,
  XR_SIMULATED_PATIENT_ANSWER_NO_EGOREACH = 2,
  XR_SIMULATED_PATIENT_ANSWER_MAX_ENUM_EGOREACH = 0x7FFFFFFF
} XrSimulatedPatientAnswerEGOREACH;

/* What the patient sees this frame. */
typedef struct XrSimulatedPatientSceneEGOREACH {
  XrStructureType type; /* XR_TYPE_SIMULATED_PATIENT_SCENE_EGOREACH */
  const void* XR_MAY_ALIAS next;
  XrSpace space; /* the space of every position below (a reference or action space) */
  XrTime time;   /* when the scene is shown: the frame's predicted display time */
  /* The hand that plays: /user/hand/left or /user/hand/right (the patient switches to it
   * when it changes); XR_NULL_PATH keeps the runtime's (EGOREACH_SIMXR_HAND, right by
   * default). */
  XrPath reachingHand;
  XrBool32 targetActive;     /* a target waits to be reached */
  uint32_t targetSerial;     /* incremented each time a target becomes active (a go signal,
                                also when the same spot is shown twice in a row) */
  XrVector3f targetPosition; /* the target's centre */
  float targetRadius;
  XrBool32 targetOnBody; /* a spot on the patient's skin, reached by a touch */
  XrBool32 targetHeld;   /* the hand is on the target and its dwell runs */
  XrBool32 displayedHandValid;
  XrVector3f displayedHandPosition; /* the palm centre as displayed (the patient corrects
                                       from it); without it the patient sees its real hand */
  XrBool32 questionActive;          /* the detection question is asked */
  uint32_t questionSerial;          /* incremented for each new question */
  float questionGainDb;             /* the gain of the trial asked about, for the answer policy */
  XrBool32 answerButtonsValid;      /* the panel's yes and no buttons are shown at: */
  XrVector3f yesButtonPosition;
  XrVector3f noButtonPosition;
} XrSimulatedPatientSceneEGOREACH;

/* A questionnaire's page shown this frame, chained to XrSimulatedPatientSceneEGOREACH::next:
 * its buttons are the item's response points from the lowest, then the confirm button. */
typedef struct XrSimulatedPatientFormEGOREACH {
  XrStructureType type; /* XR_TYPE_SIMULATED_PATIENT_FORM_EGOREACH */
  const void* XR_MAY_ALIAS next;
  uint32_t formSerial;  /* changes with each new item */
  uint32_t buttonCount; /* 2..XR_SIMULATED_PATIENT_MAX_FORM_BUTTONS_EGOREACH */
  XrVector3f buttonPositions[XR_SIMULATED_PATIENT_MAX_FORM_BUTTONS_EGOREACH];
  int32_t selectedButton; /* the point chosen and not yet confirmed, -1 for none */
} XrSimulatedPatientFormEGOREACH;

/* The patient's answer to the latest question. */
typedef struct XrSimulatedPatientAnswerStateEGOREACH {
  XrStructureType type; /* XR_TYPE_SIMULATED_PATIENT_ANSWER_STATE_EGOREACH */
  void* XR_MAY_ALIAS next;
  uint32_t questionSerial; /* the question the answer is for */
  XrSimulatedPatientAnswerEGOREACH answer;
} XrSimulatedPatientAnswerStateEGOREACH;

/* Errors: XR_ERROR_HANDLE_INVALID (session, space), XR_ERROR_VALIDATION_FAILURE (structure
 * type, a non-finite value, a negative radius, a form's button count or selection off range),
 * XR_ERROR_TIME_INVALID (time <= 0), XR_ERROR_PATH_INVALID / XR_ERROR_PATH_UNSUPPORTED
 * (reachingHand), XR_ERROR_SESSION_LOST. */
typedef XrResult(XRAPI_PTR* PFN_xrSetSimulatedPatientSceneEGOREACH)(
    XrSession session, const XrSimulatedPatientSceneEGOREACH* scene);
/* Errors: XR_ERROR_HANDLE_INVALID, XR_ERROR_VALIDATION_FAILURE, XR_ERROR_SESSION_LOST. */
typedef XrResult(XRAPI_PTR* PFN_xrGetSimulatedPatientAnswerEGOREACH)(
    XrSession session, XrSimulatedPatientAnswerStateEGOREACH* answer);

#ifdef __cplusplus
}
#endif

#endif /* EGOREACH_SIMXR_SIMULATED_PATIENT_EXT_H_ */
