#include "pose_source.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <vector>

#include <glm/gtx/quaternion.hpp>

#include "egoreach/core/motion/bvh.h"
#include "egoreach/core/simulation/default_humanoid.h"
#include "egoreach/core/tracking/calibration_sequence.h"
#include "egoreach/core/tracking/headset_model.h"
#include "framework/simulated_input.h"
#include "framework/simulated_subject.h"

namespace egoreach::simxr {
namespace {

// Derives the devices from a body pose, with the headset's mounts for its skeleton: the
// trackers the settings wear, the hands' joints when hand tracking is on.
class DeviceDeriver {
 public:
  static Result<DeviceDeriver> make(const Skeleton& skeleton, const Pose& reference,
                                    const Settings& settings) {
    tracking::HeadsetOptions options;
    options.trackers = settings.trackers;
    options.hand_tracking = settings.hand_tracking;
    auto model = tracking::make_headset_model(skeleton, reference, options);
    if (!model)
      return Error{model.error()};
    DeviceDeriver d;
    d.model_ = std::move(model).value();
    tracking::hold_grips(settings.grip_hold, d.model_);
    d.controllers_ = settings.controllers;
    d.global_.resize(static_cast<std::size_t>(skeleton.joint_count()));
    return d;
  }
  tracking::TrackedDevices derive(const Skeleton& skeleton, const Pose& pose) {
    compute_global_transforms(skeleton, pose, global_);
    tracking::TrackedDevices devices = tracking::derive_tracked_devices(skeleton, global_, model_);
    if (!controllers_) {
      for (int h = 0; h < tracking::kHandCount; ++h)
        devices.grip[static_cast<std::size_t>(h)].valid =
            devices.aim[static_cast<std::size_t>(h)].valid = false;
    }
    return devices;
  }
  const tracking::HeadsetModel& model() const { return model_; }

 private:
  tracking::HeadsetModel model_;
  bool controllers_ = true;
  std::vector<RigidTransform> global_;
};

// The in-headset calibration as the patient performs it: the fixed schedule
// (follow_calibration_schedule) from the first focused frame, for the six postures' windows
// of one attempt, or through every attempt for a restless patient, who sways sideways on the
// chair (3 cm at 1 Hz: under 5 cm/s for less than a tenth of a second at a time).
class CalibrationScript {
 public:
  static Result<CalibrationScript> make(const Skeleton& skeleton, const Pose& reference,
                                        const tracking::HeadsetModel& held,
                                        const Settings& settings) {
    auto performer = tracking::PosturePerformer::create(skeleton, reference, held);
    if (!performer)
      return Error{"the calibration's postures: " + performer.error()};
    CalibrationScript script;
    script.performer_.emplace(std::move(performer).value());
    script.restless_ = settings.restless;
    return script;
  }
  void focus(double time_s) {
    if (!start_s_)
      start_s_ = time_s;
  }
  // When the script is over (the first focused frame's time plus its length); none before
  // that frame.
  std::optional<double> end_s() const {
    if (!start_s_)
      return std::nullopt;
    const double length_s = restless_ ? timing_.max_attempts * timing_.attempt_s()
                                      : tracking::kCalibrationPostureCount * timing_.posture_s;
    return *start_s_ + length_s;
  }
  bool performing(double time_s) const { return !end_s() || time_s < *end_s(); }
  // The posture at time_s (upright before the first focused frame). Precondition:
  // performing(time_s).
  void pose_at(double time_s, Pose& pose) {
    const double t = start_s_ ? time_s - *start_s_ : 0.0;
    (void)tracking::follow_calibration_schedule(*performer_, timing_, t, pose);
    if (restless_ && start_s_)
      pose.local_translations_m[0].x += 0.03f * static_cast<float>(std::sin(2.0 * kPi * t));
  }

 private:
  static constexpr double kPi = 3.14159265358979323846;
  std::optional<tracking::PosturePerformer> performer_;
  tracking::SequenceTiming timing_;
  bool restless_ = false;
  std::optional<double> start_s_;
};

// A BVH recording replayed in a loop: frame floor(t / frame time) modulo the frame count, so
// a session longer than the recording keeps moving (and a test can compute the frame).
class BvhReplay final : public PoseSource {
 public:
  static Result<std::unique_ptr<PoseSource>> make(const std::string& path,
                                                  const Settings& settings) {
    auto motion = read_bvh_file(path);
    if (!motion)
      return Error{motion.error()};
    if (motion.value().frame_count < 1)
      return make_error(path + ": the recording has no frames");
    std::unique_ptr<BvhReplay> replay(new BvhReplay(std::move(motion).value()));
    const Skeleton& skeleton = replay->motion_.skeleton;
    // The mounts are read in the first frame, as `egoreach-cli track` reads them: a rig's rest
    // pose need not be upright (the mocap rig's is not).
    auto deriver = DeviceDeriver::make(skeleton, replay->motion_.pose_at(0), settings);
    if (!deriver)
      return make_error(path + ": " + deriver.error());
    replay->deriver_ = std::move(deriver).value();
    replay->pose_ = replay->motion_.pose_at(0);
    if (settings.calibration) {
      auto script =
          CalibrationScript::make(skeleton, replay->pose_, replay->deriver_->model(), settings);
      if (!script)
        return make_error(path + ": " + script.error());
      replay->script_.emplace(std::move(script).value());
    }
    return std::unique_ptr<PoseSource>(std::move(replay));
  }

  const DeviceSample& sample(double time_s) override {
    if (script_ && script_->performing(time_s)) {
      script_->pose_at(time_s, pose_);
      current_.devices = deriver_->derive(motion_.skeleton, pose_);
      frame_ = -1;
      return current_;
    }
    const double from_s = script_ ? time_s - *script_->end_s() : time_s;
    const double frames = std::floor(std::max(from_s, 0.0) / motion_.frame_time_s);
    const int frame = static_cast<int>(std::fmod(frames, static_cast<double>(motion_.frame_count)));
    if (frame != frame_) {
      motion_.pose_at(frame, pose_);
      current_.devices = deriver_->derive(motion_.skeleton, pose_);
      frame_ = frame;
    }
    return current_;
  }
  void focus(double time_s) override {
    if (script_)
      script_->focus(time_s);
  }

 private:
  explicit BvhReplay(BvhMotion motion) : motion_(std::move(motion)) {}
  BvhMotion motion_;
  std::optional<DeviceDeriver> deriver_;
  std::optional<CalibrationScript> script_;
  Pose pose_;
  int frame_ = -1;
  DeviceSample current_;
};

// The scripted seated patient: core's simulated patient (the default humanoid at the
// configured height) played by the games' SimulatedPatientInput, which reaches for each new
// target and corrects from the displayed hand, as in headless sessions. It answers a new
// question kAnswerDelayS after it was asked; while buttons are shown it points its reaching
// hand's aim ray at the chosen one from kPointLeadS before, and holds select for kPressS.
// A questionnaire's item the same way: kFormReadS after the item appears it presses the
// point its settings choose (Settings::questionnaire_answers), kFormGapS later confirm; on
// the first item it changes its mind once (the next point up first, then its own), so an
// answer changed before it is confirmed is exercised.
class ScriptedPatient final : public PoseSource {
 public:
  static constexpr double kAnswerDelayS = 0.6;
  static constexpr double kPointLeadS = 0.3;
  static constexpr double kPressS = 0.25;
  static constexpr double kFormReadS = 0.5;
  static constexpr double kFormGapS = 0.35;
  static constexpr std::size_t kHistory = 256;  // ~2.8 s of 90 Hz frames

  static Result<std::unique_ptr<PoseSource>> make(const Settings& settings) {
    std::unique_ptr<ScriptedPatient> p(new ScriptedPatient(settings));
    if (const Status status = p->build(settings.hand); !status)
      return Error{status.error()};
    return std::unique_ptr<PoseSource>(std::move(p));
  }

  const DeviceSample& sample(double time_s) override {
    if (!history_.empty() && time_s < history_.back().first) {
      // An earlier time: the newest kept frame at or before it.
      for (auto it = history_.rbegin(); it != history_.rend(); ++it)
        if (it->first <= time_s)
          return it->second;
      return history_.front().second;
    }
    if (!history_.empty() && time_s == history_.back().first)
      return history_.back().second;
    if (script_ && script_->performing(time_s))
      script_->pose_at(time_s, pose_);
    else
      subject_->patient().pose_at(time_s, pose_);
    DeviceSample s;
    s.devices = deriver_->derive(subject_->skeleton(), pose_);
    apply_answer(time_s, s);
    apply_form(time_s, s);
    latest_s_ = std::max(latest_s_, time_s);
    history_.emplace_back(time_s, s);
    if (history_.size() > kHistory)
      history_.pop_front();
    return history_.back().second;
  }

  void focus(double time_s) override {
    focused_s_ = time_s;
    if (script_)
      script_->focus(time_s);
  }

  void observe(const PatientScene& scene) override {
    latest_s_ = std::max(latest_s_, scene.time_s);
    // The application names the playing hand in every scene, from the in-headset calibration
    // on: the patient is rebuilt to reach with it (same body, same calibration schedule).
    if (scene.hand && *scene.hand != hand_)
      (void)build(*scene.hand);
    games::Scene seen;
    if (scene.target_active) {
      games::SceneTarget target;
      target.name = scene.target_on_body ? "body" : "air";
      target.position_world_m = scene.target_m;
      target.radius_m = scene.target_radius_m;
      target.on_body = scene.target_on_body;
      target.state = scene.target_held ? games::TargetState::kHeld : games::TargetState::kShown;
      seen.targets.push_back(target);
      seen.active = 0;
    }
    seen.activation_serial = static_cast<int>(scene.target_serial);
    task::HandSample hand;
    hand.palm_world_m =
        scene.displayed_hand_m.value_or(subject_->patient().planned_palm_world_m(scene.time_s));
    if (scene.target_active)
      input_->observe(seen, hand, scene.time_s);
    if (scene.question_active && (!question_ || question_->serial != scene.question_serial)) {
      Question q;
      q.serial = scene.question_serial;
      q.asked_s = scene.time_s;
      q.noticed = decide(scene.question_gain_db);
      question_ = q;
    }
    if (question_ && question_->serial == scene.question_serial)
      question_->buttons = scene.question_active ? scene.buttons_m : std::nullopt;
    observe_form(scene);
  }

  std::optional<PatientAnswer> answer() const override {
    if (!question_ || latest_s_ < question_->asked_s + kAnswerDelayS)
      return std::nullopt;
    return PatientAnswer{question_->serial, question_->noticed};
  }

 private:
  struct Question {
    std::uint32_t serial = 0;
    double asked_s = 0.0;
    bool noticed = false;
    std::optional<std::array<glm::vec3, 2>> buttons;  // yes, no
  };

  struct Form {
    std::uint32_t serial = 0;
    std::vector<glm::vec3> buttons;  // the points, then confirm
    int selected = -1;
    int wanted = 0;
    bool change_of_mind = false;
    double next_press_s = 0.0;
    int pressing = -1;  // the button of the press under way
  };

  explicit ScriptedPatient(const Settings& settings) : settings_(settings) {}

  void observe_form(const PatientScene& scene) {
    if (!scene.form || scene.form->buttons_m.size() < 2) {
      form_.reset();
      return;
    }
    if (!form_ || form_->serial != scene.form->serial) {
      const int points = static_cast<int>(scene.form->buttons_m.size()) - 1;
      const std::vector<int>& chosen = settings_.questionnaire_answers;
      const int point = chosen.empty()
                            ? (points - 1) / 2
                            : chosen[static_cast<std::size_t>(forms_seen_) % chosen.size()];
      Form f;
      f.serial = scene.form->serial;
      f.wanted = std::min(point, points - 1);
      f.change_of_mind = forms_seen_ == 0 && points > 1;
      f.next_press_s = scene.time_s + kFormReadS;
      form_ = f;
      ++forms_seen_;
    }
    form_->buttons = scene.form->buttons_m;
    form_->selected = scene.form->selected;
  }

  // Points the reaching hand at the next button to press and presses select.
  void apply_form(double time_s, DeviceSample& s) {
    if (!form_ || time_s < form_->next_press_s - kPointLeadS)
      return;
    Form& f = *form_;
    const int points = static_cast<int>(f.buttons.size()) - 1;
    if (f.pressing < 0) {
      f.pressing = f.change_of_mind         ? (f.wanted + 1) % points
                   : f.selected == f.wanted ? points
                                            : f.wanted;
      f.change_of_mind = false;
    }
    const std::size_t hand = hand_ == task::Handedness::kLeft ? 0 : 1;
    tracking::DevicePose& aim = s.devices.aim[hand];
    const glm::vec3 to = f.buttons[static_cast<std::size_t>(f.pressing)] - aim.position_m;
    if (glm::length(to) > 1e-4f)
      aim.orientation = glm::rotation(glm::vec3(0.0f, 0.0f, -1.0f), glm::normalize(to));
    s.select[hand] = time_s >= f.next_press_s;
    if (time_s >= f.next_press_s + kPressS) {
      s.select[hand] = false;  // released, so that the next press is a new one
      f.pressing = -1;
      f.next_press_s = time_s + kFormGapS;
    }
  }

  Status build(task::Handedness hand) {
    simulation::PatientProfile profile;
    profile.handedness = hand;
    profile.seed = settings_.seed;
    if (settings_.answer.kind == AnswerPolicy::Kind::kObserver) {
      profile.amplification_detection.threshold_db = settings_.answer.threshold_db;
      profile.hindrance_detection.threshold_db = settings_.answer.threshold_db;
    }
    auto subject = games::SimulatedSubject::synthetic(settings_.patient_height_m, profile);
    if (!subject)
      return Error{"the scripted patient: " + subject.error()};
    subject_ = std::move(subject).value();
    pose_ = make_rest_pose(subject_->skeleton());
    subject_->patient().pose_at(0.0, pose_);  // seated, arms hanging: the mounts' reference
    auto deriver = DeviceDeriver::make(subject_->skeleton(), pose_, settings_);
    if (!deriver)
      return Error{"the scripted patient's headset: " + deriver.error()};
    deriver_ = std::move(deriver).value();
    script_.reset();
    if (settings_.calibration) {
      // From the seated pose with both arms hanging (the patient's pose at 0 has the reaching
      // hand on its start point).
      auto script = CalibrationScript::make(subject_->skeleton(),
                                            simulation::make_seated_pose(subject_->skeleton()),
                                            deriver_->model(), settings_);
      if (!script)
        return Error{"the scripted patient: " + script.error()};
      script_.emplace(std::move(script).value());
      if (focused_s_)
        script_->focus(*focused_s_);
    }
    input_ = std::make_unique<games::SimulatedPatientInput>(subject_->patient());
    hand_ = hand;
    history_.clear();
    return {};
  }

  bool decide(float gain_db) {
    const double level = std::fabs(static_cast<double>(gain_db));
    switch (settings_.answer.kind) {
      case AnswerPolicy::Kind::kYes:
        return false;
      case AnswerPolicy::Kind::kNo:
        return true;
      case AnswerPolicy::Kind::kThreshold:
        return level >= settings_.answer.threshold_db;
      case AnswerPolicy::Kind::kObserver:
        break;
    }
    return subject_->patient().answer_detection(gain_db) == calibration::Answer::no;
  }

  // Points the reaching hand at the chosen button and presses select, while answering.
  void apply_answer(double time_s, DeviceSample& s) const {
    if (!question_ || !question_->buttons)
      return;
    const double answer_s = question_->asked_s + kAnswerDelayS;
    if (time_s < answer_s - kPointLeadS || time_s >= answer_s + kPressS)
      return;
    const std::size_t hand = hand_ == task::Handedness::kLeft ? 0 : 1;
    tracking::DevicePose& aim = s.devices.aim[hand];
    const glm::vec3 button = (*question_->buttons)[question_->noticed ? 1 : 0];
    const glm::vec3 to = button - aim.position_m;
    if (glm::length(to) > 1e-4f)
      aim.orientation = glm::rotation(glm::vec3(0.0f, 0.0f, -1.0f), glm::normalize(to));
    s.select[hand] = time_s >= answer_s;
  }

  Settings settings_;
  std::unique_ptr<games::SimulatedSubject> subject_;
  std::unique_ptr<games::SimulatedPatientInput> input_;
  std::optional<DeviceDeriver> deriver_;
  std::optional<CalibrationScript> script_;
  std::optional<double> focused_s_;
  task::Handedness hand_ = task::Handedness::kRight;
  Pose pose_;
  std::deque<std::pair<double, DeviceSample>> history_;
  double latest_s_ = 0.0;
  std::optional<Question> question_;
  std::optional<Form> form_;
  int forms_seen_ = 0;  // items of questionnaires seen, for the answer list
};

}  // namespace

Result<std::unique_ptr<PoseSource>> make_pose_source(const Settings& settings) {
  if (settings.motion_bvh) {
    auto replay = BvhReplay::make(*settings.motion_bvh, settings);
    if (!replay)
      return Error{"EGOREACH_SIMXR_MOTION: " + replay.error()};
    return replay;
  }
  return ScriptedPatient::make(settings);
}

}  // namespace egoreach::simxr
