// The simulated runtime's parts without the loader: its settings (every variable, good and
// bad), the path rules against an independent reference over every short string of a small
// alphabet, PNG encoding decoded by Qt's own decoder, the frame pacing over random request
// times, and the interaction profile table against the bindings hello_xr suggests.
#include <QtTest>

#include <QImage>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <vector>

#include <glm/geometric.hpp>

#include "entry_points.h"
#include "frame_timing.h"
#include "gl_context.h"
#include "interaction_profiles.h"
#include "paths.h"
#include "png_writer.h"
#include "pose_source.h"
#include "settings.h"

using namespace egoreach;
using namespace egoreach::simxr;

namespace {

Result<Settings> read(const std::map<std::string, std::string>& values) {
  return read_settings([&](const char* name) -> const char* {
    const auto it = values.find(name);
    return it == values.end() ? nullptr : it->second.c_str();
  });
}

}  // namespace

class TestSimxrParts : public QObject {
  Q_OBJECT

 private slots:
  void settings_defaults_and_values() {
    auto defaults = read({});
    QVERIFY(defaults.ok());
    QVERIFY(!defaults.value().motion_bvh && !defaults.value().exit_after_frames &&
            !defaults.value().dump_dir && !defaults.value().lose_after_frames);
    QCOMPARE(defaults.value().dump_every, std::int64_t{1});
    QCOMPARE(defaults.value().refresh_hz, 90.0);
    QVERIFY(defaults.value().answer.kind == AnswerPolicy::Kind::kObserver);

    auto s = read({{"EGOREACH_SIMXR_MOTION", "/tmp/a.bvh"},
                   {"EGOREACH_SIMXR_FRAMES", "300"},
                   {"EGOREACH_SIMXR_DUMP", "/tmp/d"},
                   {"EGOREACH_SIMXR_DUMP_EVERY", "30"},
                   {"EGOREACH_SIMXR_FAIL_AFTER_FRAMES", "7"},
                   {"EGOREACH_SIMXR_ANSWER", "threshold:2.5"},
                   {"EGOREACH_SIMXR_REFRESH_HZ", "120"},
                   {"EGOREACH_SIMXR_EYE_SIZE", "640x480"},
                   {"EGOREACH_SIMXR_HAND", "left"},
                   {"EGOREACH_SIMXR_PATIENT_HEIGHT_M", "1.55"}});
    QVERIFY2(s.ok(), s.ok() ? "" : s.error().c_str());
    QCOMPARE(*s.value().motion_bvh, std::string("/tmp/a.bvh"));
    QCOMPARE(*s.value().exit_after_frames, std::int64_t{300});
    QCOMPARE(s.value().dump_every, std::int64_t{30});
    QCOMPARE(*s.value().lose_after_frames, std::int64_t{7});
    QVERIFY(s.value().answer.kind == AnswerPolicy::Kind::kThreshold);
    QCOMPARE(s.value().answer.threshold_db, 2.5);
    QCOMPARE(s.value().eye_width, 640u);
    QCOMPARE(s.value().eye_height, 480u);
    QVERIFY(s.value().hand == task::Handedness::kLeft);
    QCOMPARE(s.value().patient_height_m, 1.55f);
    // No device extension and the linear formats by default.
    QVERIFY(!defaults.value().any_tracker() && !defaults.value().hand_tracking);
    QVERIFY(defaults.value().swapchain_formats == default_swapchain_formats());
    QVERIFY(std::find(defaults.value().swapchain_formats.begin(),
                      defaults.value().swapchain_formats.end(),
                      *swapchain_format_named("GL_SRGB8_ALPHA8")) ==
            defaults.value().swapchain_formats.end());
    auto devices = read({{"EGOREACH_SIMXR_TRACKERS", "waist,left_elbow"},
                         {"EGOREACH_SIMXR_HAND_TRACKING", "1"},
                         {"EGOREACH_SIMXR_SWAPCHAIN_FORMATS", "GL_RGBA8,GL_SRGB8_ALPHA8"}});
    QVERIFY2(devices.ok(), devices.ok() ? "" : devices.error().c_str());
    QVERIFY((devices.value().trackers == std::array<bool, 4>{true, false, false, true}));
    QVERIFY(devices.value().any_tracker() && devices.value().hand_tracking);
    // The order given, as GL's values (glcorearb.h: GL_RGBA8 0x8058, GL_SRGB8_ALPHA8 0x8C43).
    QVERIFY((devices.value().swapchain_formats == std::vector<std::int64_t>{0x8058, 0x8C43}));
    auto all = read({{"EGOREACH_SIMXR_TRACKERS", "left_elbow,right_elbow,chest,waist"},
                     {"EGOREACH_SIMXR_HAND_TRACKING", "0"},
                     {"EGOREACH_SIMXR_SWAPCHAIN_FORMATS", "GL_SRGB8_ALPHA8"}});
    QVERIFY(all.ok());
    QVERIFY((all.value().trackers == std::array<bool, 4>{true, true, true, true}));
    QVERIFY(!all.value().hand_tracking);
    QVERIFY((all.value().swapchain_formats == std::vector<std::int64_t>{0x8C43}));
    QVERIFY(!read({{"EGOREACH_SIMXR_TRACKERS", ""}}).value().any_tracker());
    for (const auto& [text, kind] : std::vector<std::pair<std::string, AnswerPolicy::Kind>>{
             {"yes", AnswerPolicy::Kind::kYes},
             {"no", AnswerPolicy::Kind::kNo},
             {"observer:4", AnswerPolicy::Kind::kObserver}}) {
      auto p = read({{"EGOREACH_SIMXR_ANSWER", text}});
      QVERIFY(p.ok() && p.value().answer.kind == kind);
    }
  }

  void calibration_settings() {
    auto defaults = read({});
    QVERIFY(defaults.ok());
    const Settings& d = defaults.value();
    QVERIFY(d.controllers && d.calibration && !d.restless && !d.free_pacing);
    QCOMPARE(d.grip_hold.depth_m, 0.0f);
    auto s = read({{"EGOREACH_SIMXR_CONTROLLERS", "0"},
                   {"EGOREACH_SIMXR_HAND_TRACKING", "1"},
                   {"EGOREACH_SIMXR_CALIBRATION", "0"},
                   {"EGOREACH_SIMXR_RESTLESS", "1"},
                   {"EGOREACH_SIMXR_PACING", "free"},
                   {"EGOREACH_SIMXR_GRIP_OFFSET", "0.01,-0.005,10,0,-20"}});
    QVERIFY2(s.ok(), s.ok() ? "" : s.error().c_str());
    QVERIFY(!s.value().controllers && !s.value().calibration && s.value().restless &&
            s.value().free_pacing);
    QCOMPARE(s.value().grip_hold.depth_m, 0.01f);
    QCOMPARE(s.value().grip_hold.lateral_m, -0.005f);
    QVERIFY(std::abs(s.value().grip_hold.roll_rad - 10.0f * 3.14159265f / 180.0f) < 1e-6f);
    QVERIFY(std::abs(s.value().grip_hold.yaw_rad + 20.0f * 3.14159265f / 180.0f) < 1e-6f);
    QVERIFY(!read({{"EGOREACH_SIMXR_PACING", "real"}}).value().free_pacing);
    // Without controllers only the hands can be tracked.
    auto handless = read({{"EGOREACH_SIMXR_CONTROLLERS", "0"}});
    QVERIFY(!handless.ok());
    QVERIFY2(handless.error().find("EGOREACH_SIMXR_HAND_TRACKING") != std::string::npos,
             handless.error().c_str());
  }

  // The scripted patient performs the calibration's schedule from the first focused frame
  // (4 s a posture), then plays; held off the default, its grips move as held; a restless
  // patient never holds the headset still.
  void scripted_patient_follows_the_calibration_schedule() {
    Settings settings;
    auto made = make_pose_source(settings);
    QVERIFY2(made.ok(), made.ok() ? "" : made.error().c_str());
    PoseSource& patient = *made.value();
    const double focus_s = 0.5;
    (void)patient.sample(0.1);
    patient.focus(focus_s);
    const auto spread_m = [&](double t) {
      const tracking::TrackedDevices& d = patient.sample(t).devices;
      return glm::distance(d.grip[tracking::kLeft].position_m, d.grip[tracking::kRight].position_m);
    };
    // Upright (window 0), arms out (1), the right hand on the left shoulder (2), the left on
    // the right shoulder (3), each at its window's middle; the windows start at focus_s.
    QVERIFY2(spread_m(focus_s + 2.0) < 0.5f, qPrintable(QString::number(spread_m(focus_s + 2.0))));
    // Times go forward, as a session asks them.
    QVERIFY(spread_m(focus_s + 3.95) < 0.5f && spread_m(focus_s + 4.05) > 1.4f);
    QVERIFY2(spread_m(focus_s + 6.0) > 1.4f, qPrintable(QString::number(spread_m(focus_s + 6.0))));
    const tracking::TrackedDevices touch_left = patient.sample(focus_s + 10.0).devices;
    const tracking::TrackedDevices& head = touch_left;
    // The world's +X is the patient's left (seated at the origin facing +Z).
    QVERIFY(touch_left.grip[tracking::kRight].position_m.x > 0.1f);
    QVERIFY(touch_left.grip[tracking::kRight].position_m.y > head.head.position_m.y - 0.3f);
    const tracking::TrackedDevices touch_right = patient.sample(focus_s + 14.0).devices;
    QVERIFY(touch_right.grip[tracking::kLeft].position_m.x < -0.1f);
    // After the six windows the patient plays: its hands back where it starts reaching from.
    QVERIFY(spread_m(focus_s + 24.5) < 0.6f);

    // Held 2 cm deeper: in the same posture both grips sit 2 cm further along the hand.
    settings.grip_hold.depth_m = 0.02f;
    auto held = make_pose_source(settings);
    QVERIFY(held.ok());
    held.value()->focus(focus_s);
    auto plain = make_pose_source(Settings{});
    QVERIFY(plain.ok());
    plain.value()->focus(focus_s);
    const tracking::TrackedDevices a = plain.value()->sample(focus_s + 6.0).devices;
    const tracking::TrackedDevices b = held.value()->sample(focus_s + 6.0).devices;
    for (int side = 0; side < tracking::kHandCount; ++side) {
      const float moved_m = glm::distance(a.grip[side].position_m, b.grip[side].position_m);
      QVERIFY2(std::abs(moved_m - 0.02f) < 1e-4f, qPrintable(QString::number(moved_m)));
    }

    // Restless: through every attempt (3 x 28 s at 90 Hz) the head never stays under 5 cm/s,
    // each speed over the last 0.1 s, for the 30 frames the steadiness rule needs.
    Settings restless_settings;
    restless_settings.restless = true;
    auto restless = make_pose_source(restless_settings);
    QVERIFY(restless.ok());
    restless.value()->focus(0.0);
    std::vector<glm::vec3> head_m;
    for (int frame = 0; frame < 84 * 90; ++frame)
      head_m.push_back(restless.value()->sample(frame / 90.0).devices.head.position_m);
    int run = 0, longest = 0;
    for (std::size_t f = 9; f < head_m.size(); ++f) {
      const bool slow = glm::distance(head_m[f], head_m[f - 9]) / 0.1f < 0.05f;
      run = slow ? run + 1 : 0;
      longest = std::max(longest, run);
    }
    QVERIFY2(longest > 0 && longest < 30, qPrintable(QString::number(longest)));

    // Without controllers: no grip nor aim, the hands' joints instead.
    Settings handed;
    handed.controllers = false;
    handed.hand_tracking = true;
    auto hands = make_pose_source(handed);
    QVERIFY(hands.ok());
    const tracking::TrackedDevices h = hands.value()->sample(1.0).devices;
    for (int side = 0; side < tracking::kHandCount; ++side)
      QVERIFY(!h.grip[side].valid && !h.aim[side].valid && h.hands[side].valid);
  }

  void settings_refused_naming_the_variable() {
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"EGOREACH_SIMXR_FRAMES", "0"},
        {"EGOREACH_SIMXR_FRAMES", "12x"},
        {"EGOREACH_SIMXR_FRAMES", "-3"},
        {"EGOREACH_SIMXR_DUMP_EVERY", "0"},
        {"EGOREACH_SIMXR_FAIL_AFTER_FRAMES", ""},
        {"EGOREACH_SIMXR_ANSWER", "maybe"},
        {"EGOREACH_SIMXR_ANSWER", "threshold:"},
        {"EGOREACH_SIMXR_ANSWER", "threshold:-1"},
        {"EGOREACH_SIMXR_ANSWER", "observer:nan"},
        {"EGOREACH_SIMXR_REFRESH_HZ", "0"},
        {"EGOREACH_SIMXR_REFRESH_HZ", "inf"},
        {"EGOREACH_SIMXR_EYE_SIZE", "640"},
        {"EGOREACH_SIMXR_EYE_SIZE", "8x8"},
        {"EGOREACH_SIMXR_EYE_SIZE", "5000x100"},
        {"EGOREACH_SIMXR_HAND", "both"},
        {"EGOREACH_SIMXR_PATIENT_HEIGHT_M", "3"},
        {"EGOREACH_SIMXR_TRACKERS", "left_knee"},
        {"EGOREACH_SIMXR_TRACKERS", "chest,chest"},
        {"EGOREACH_SIMXR_TRACKERS", "chest,"},
        {"EGOREACH_SIMXR_TRACKERS", "Chest"},
        {"EGOREACH_SIMXR_HAND_TRACKING", "yes"},
        {"EGOREACH_SIMXR_HAND_TRACKING", ""},
        {"EGOREACH_SIMXR_CONTROLLERS", "no"},
        {"EGOREACH_SIMXR_CALIBRATION", "2"},
        {"EGOREACH_SIMXR_RESTLESS", "true"},
        {"EGOREACH_SIMXR_PACING", "fast"},
        {"EGOREACH_SIMXR_GRIP_OFFSET", "0.01,0,0,0"},
        {"EGOREACH_SIMXR_GRIP_OFFSET", "0.2,0,0,0,0"},
        {"EGOREACH_SIMXR_GRIP_OFFSET", "0,0,90,0,0"},
        {"EGOREACH_SIMXR_SWAPCHAIN_FORMATS", ""},
        {"EGOREACH_SIMXR_SWAPCHAIN_FORMATS", "GL_RGBA8,GL_RGBA8"},
        {"EGOREACH_SIMXR_SWAPCHAIN_FORMATS", "GL_RGBA8,,GL_RGBA16F"},
        {"EGOREACH_SIMXR_SWAPCHAIN_FORMATS", "GL_BGRA8"},
        {"EGOREACH_SIMXR_SWAPCHAIN_FORMATS", "32856"}};
    for (const auto& [name, value] : bad) {
      auto s = read({{name, value}});
      QVERIFY2(!s.ok(), qPrintable(QString::fromStdString(name + "=" + value)));
      QVERIFY2(s.error().find(name) != std::string::npos, s.error().c_str());
    }
  }

  // A refused call says on standard error which function refused it, why, and the code.
  void a_refused_call_names_its_function() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString log = dir.filePath("stderr.txt");
    std::fflush(stderr);
    const int saved = dup(STDERR_FILENO);
    const int file = open(log.toLocal8Bit().constData(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    QVERIFY(saved >= 0 && file >= 0);
    dup2(file, STDERR_FILENO);
    XrEventDataBuffer event{};
    event.type = XR_TYPE_EVENT_DATA_BUFFER;
    const XrResult result = api::xrPollEvent(reinterpret_cast<XrInstance>(0x42), &event);
    std::fflush(stderr);
    dup2(saved, STDERR_FILENO);
    close(saved);
    close(file);
    QCOMPARE(result, XR_ERROR_HANDLE_INVALID);
    QFile written(log);
    QVERIFY(written.open(QIODevice::ReadOnly));
    QCOMPARE(QString::fromLocal8Bit(written.readAll()),
             QString("egoreach-simxr: xrPollEvent: unknown instance (XR_ERROR_HANDLE_INVALID)\n"));
  }

  // A motion that cannot be replayed refuses the pose source, naming the variable and the
  // file (and the line for a malformed one).
  void motion_files_refused_naming_the_file() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    Settings settings;
    settings.motion_bvh = dir.filePath("absent.bvh").toStdString();
    auto absent = make_pose_source(settings);
    QVERIFY(!absent.ok());
    QVERIFY2(absent.error().find("EGOREACH_SIMXR_MOTION") != std::string::npos &&
                 absent.error().find("absent.bvh") != std::string::npos,
             absent.error().c_str());

    const QString broken = dir.filePath("broken.bvh");
    QFile file(broken);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 zero\n");
    file.close();
    settings.motion_bvh = broken.toStdString();
    auto malformed = make_pose_source(settings);
    QVERIFY(!malformed.ok());
    QVERIFY2(malformed.error().find("broken.bvh") != std::string::npos &&
                 malformed.error().find(":4") != std::string::npos,
             malformed.error().c_str());

    settings.motion_bvh.reset();  // the scripted patient
    QVERIFY(make_pose_source(settings).ok());
  }

  void paths_follow_the_well_formed_rules() {
    // Every string of up to 5 characters over an alphabet with the edge cases, against a
    // regular expression of the rules.
    const QRegularExpression rule("^(/(?!\\.{1,2}(/|$))[a-z0-9_.-]+)+$");
    const std::string alphabet = "/a.Z-";
    std::vector<std::string> strings = {""};
    int checked = 0;
    for (int length = 1; length <= 5; ++length) {
      std::vector<std::string> longer;
      for (const std::string& s : strings)
        for (const char c : alphabet) {
          const std::string t = s + c;
          longer.push_back(t);
          const bool expected = rule.match(QString::fromStdString(t)).hasMatch();
          QVERIFY2(is_well_formed_path(t) == expected, t.c_str());
          ++checked;
        }
      strings = std::move(longer);
    }
    QVERIFY(checked > 3000);
    QVERIFY(!is_well_formed_path("/" + std::string(XR_MAX_PATH_LENGTH, 'a')));
    PathTable table;
    const auto a = table.intern("/user/hand/left");
    QVERIFY(a && *a != XR_NULL_PATH);
    QCOMPARE(*table.intern("/user/hand/left"), *a);
    QCOMPARE(*table.find(*a), std::string("/user/hand/left"));
    QVERIFY(table.find(*a + 1) == nullptr && table.find(XR_NULL_PATH) == nullptr);
    QVERIFY(!table.intern("/user//left"));
  }

  void png_decodes_to_the_pixels_written() {
    std::mt19937 rng(7);
    for (const auto& [w, h] :
         std::vector<std::pair<std::uint32_t, std::uint32_t>>{{1, 1}, {3, 2}, {17, 33}, {256, 9}}) {
      std::vector<std::uint8_t> rgba(std::size_t{w} * h * 4);
      for (auto& b : rgba)
        b = static_cast<std::uint8_t>(rng());
      const auto png = encode_png_rgba(rgba, w, h);
      QImage image;
      QVERIFY(image.loadFromData(png.data(), static_cast<int>(png.size()), "PNG"));
      QCOMPARE(image.width(), static_cast<int>(w));
      QCOMPARE(image.height(), static_cast<int>(h));
      for (std::uint32_t y = 0; y < h; ++y)
        for (std::uint32_t x = 0; x < w; ++x) {
          const QRgb p = image.pixel(static_cast<int>(x), static_cast<int>(y));
          const std::uint8_t* e = &rgba[(std::size_t{y} * w + x) * 4];
          QVERIFY(qRed(p) == e[0] && qGreen(p) == e[1] && qBlue(p) == e[2] && qAlpha(p) == e[3]);
        }
    }
  }

  void frame_slots_pace_by_whole_periods() {
    const XrTime epoch = 1'000'000'000;
    FrameTiming timing(90.0, epoch);
    QCOMPARE(timing.period_ns(), XrDuration{11'111'111});
    std::mt19937_64 rng(3);
    XrTime now = epoch - 5'000'000;
    XrTime last_display = 0;
    for (int i = 0; i < 20000; ++i) {
      now += static_cast<XrTime>(rng() % 30'000'000);  // 0-30 ms between requests
      const FrameSlot slot = timing.next(now);
      QVERIFY(slot.display_ns > last_display);
      QCOMPARE(slot.display_ns - slot.wake_ns, timing.period_ns());
      QCOMPARE((slot.display_ns - epoch) % timing.period_ns(), XrDuration{0});
      // Never shown before one period has passed; never more than two periods ahead
      // unless frames asked faster than the display.
      QVERIFY(slot.display_ns >= now + timing.period_ns());
      QVERIFY(slot.display_ns <= std::max(now, last_display) + 2 * timing.period_ns());
      last_display = slot.display_ns;
    }
  }

  void every_profile_component_binds() {
    QCOMPARE(interaction_profiles().size(), std::size_t{10});
    for (const InteractionProfile& profile : interaction_profiles()) {
      QVERIFY(find_interaction_profile(profile.path) == &profile);
      for (const ProfileComponent& c : profile.components)
        for (const std::string_view user : profile.user_paths) {
          if (!c.user_path.empty() && c.user_path != user)
            continue;
          const std::string binding = std::string(user) + std::string(c.subpath);
          const auto target = resolve_binding(profile, binding);
          QVERIFY2(target && target->subpath == c.subpath, binding.c_str());
        }
      QVERIFY(!resolve_binding(profile, "/user/hand/left/input/no_such/click"));
      QVERIFY(!resolve_binding(profile, "/user/foot/input/select/click"));
    }
    // What hello_xr suggests, profile by profile (all must bind).
    const std::vector<std::pair<std::string, std::vector<std::string>>> hello_xr = {
        {"/interaction_profiles/khr/simple_controller",
         {"/user/hand/left/input/select/click", "/user/hand/right/input/grip/pose",
          "/user/hand/left/input/menu/click", "/user/hand/right/output/haptic"}},
        {"/interaction_profiles/oculus/touch_controller",
         {"/user/hand/left/input/squeeze/value", "/user/hand/right/input/grip/pose",
          "/user/hand/left/input/menu/click", "/user/hand/right/output/haptic"}},
        {"/interaction_profiles/htc/vive_controller",
         {"/user/hand/left/input/trigger/click", "/user/hand/right/input/grip/pose",
          "/user/hand/left/input/menu/click", "/user/hand/right/output/haptic"}},
        {"/interaction_profiles/valve/index_controller",
         {"/user/hand/left/input/squeeze/force", "/user/hand/right/input/grip/pose",
          "/user/hand/left/input/b/click", "/user/hand/right/output/haptic"}},
        {"/interaction_profiles/microsoft/motion_controller",
         {"/user/hand/left/input/squeeze/click", "/user/hand/right/input/grip/pose",
          "/user/hand/left/input/menu/click", "/user/hand/right/output/haptic"}}};
    for (const auto& [name, bindings] : hello_xr) {
      const InteractionProfile* profile = find_interaction_profile(name);
      QVERIFY2(profile != nullptr, name.c_str());
      for (const std::string& b : bindings)
        QVERIFY2(resolve_binding(*profile, b), b.c_str());
    }
    // The Vive tracker's profile (XR_HTCX_vive_tracker_interaction): every role, a grip pose
    // and no aim pose.
    const InteractionProfile* tracker = find_interaction_profile(kViveTrackerProfile);
    QVERIFY(tracker != nullptr && tracker->extension == "XR_HTCX_vive_tracker_interaction");
    QCOMPARE(tracker->user_paths.size(), std::size_t{13});
    const auto tracker_grip =
        resolve_binding(*tracker, "/user/vive_tracker_htcx/role/left_elbow/input/grip/pose");
    QVERIFY(tracker_grip && tracker_grip->type == ComponentType::kPose &&
            tracker_grip->user_path == "/user/vive_tracker_htcx/role/left_elbow");
    QVERIFY(resolve_binding(*tracker, "/user/vive_tracker_htcx/role/keyboard/output/haptic"));
    QVERIFY(!resolve_binding(*tracker, "/user/vive_tracker_htcx/role/waist/input/aim/pose"));
    QVERIFY(!resolve_binding(*tracker, "/user/vive_tracker_htcx/role/nose/input/grip/pose"));
    QVERIFY(!resolve_binding(*tracker, "/user/hand/left/input/grip/pose"));
    // An identifier alone names its component: /input/trigger on the Touch is its value.
    const auto trigger =
        resolve_binding(*find_interaction_profile("/interaction_profiles/oculus/touch_controller"),
                        "/user/hand/right/input/trigger");
    QVERIFY(trigger && trigger->type == ComponentType::kFloat);
    QVERIFY(
        !resolve_binding(*find_interaction_profile("/interaction_profiles/oculus/touch_controller"),
                         "/user/hand/left/input/a/click"));
  }
};

QTEST_GUILESS_MAIN(TestSimxrParts)
#include "test_simxr_parts.moc"
