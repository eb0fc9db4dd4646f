// egoreach-play --xr and --desktop (SPEC section 8) as real processes on a real database,
// under Xvfb: without an OpenXR runtime or a display they say so, exit non-zero and write
// nothing; on the simulated runtime (games/simxr) every game plays a short session under the
// Khronos core validation layer with no message from it (also with the runtime's Vive
// trackers, and with its hand tracking), its trials committed with their metrics and one
// 40 ms haptic pulse on the playing hand per target reached, when it was; the dumped eye images
// show the active target where it projects, with the hand reaching it, each eye from its own
// position, in the swapchain format the client prefers among those the runtime lists: the
// palette's sRGB bytes in an sRGB image, linear values otherwise, never encoded twice; a
// runtime that fails mid-session leaves the committed trials and the session marked
// interrupted. Every --xr session starts with the in-headset calibration, which the scripted
// patient performs: controllers held off the default are measured as held (and the session
// then plays), a patient who never holds still fails it with nothing written, and a patient
// tracked by hand tracking alone is calibrated and plays. After the trials, --questionnaire veq is
// answered on the headset's panel by the runtime's scripted patient (pointing and select, through
// the OpenXR actions, under the validation layer) and stored with the session's id, its scores
// those of the published rule recomputed here from the scripted answers; the dumped eye images show
// the panel with its text where it projects; a session that ends during the questionnaire keeps its
// trials and stores no response; an unknown id, a clinical scale or a headless session's
// questionnaire is refused with nothing written. A patient whose left arm is affected plays
// with the left hand (the runtime learns it from the application's scenes), and a
// calibration session stores the body the headset measured, not the record's.
#include <QtTest>

#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "egoreach/core/tracking/grip_offset.h"
#include "egoreach/db/calibrations.h"
#include "egoreach/db/database.h"
#include "egoreach/db/questionnaires.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"
#include "played_patient.h"

using namespace egoreach;

namespace {

struct Run {
  int code = -1;
  QString out, err;
};

// The eyes the simulated runtime renders for these tests: small, so that a software
// renderer keeps its frames paced.
constexpr const char* kEyeSize = "240x264";
// The in-headset calibration's frames before the session plays: six postures of 4 s at the
// simulated runtime's 90 Hz (tracking/calibration_sequence.h).
constexpr int kCalibrationFrames = 6 * 4 * 90;
// Frames after which the runtime ends a one-trial session during its questionnaire.
constexpr int kCutAfterFrames = kCalibrationFrames + 400;

// The number n of a dumped record frame-<n>.json (frames submitted so far).
int dumped_frame(const QString& name) {
  return name.mid(6, name.indexOf(QLatin1Char('.')) - 6).toInt();
}

// The grip offset a "calibration, <hand> grip:" line of egoreach-play's standard error
// reports, or none.
std::optional<tracking::GripOffset> reported_grip(const QString& err, const QString& hand) {
  static const QString kNumber = QStringLiteral(R"((-?\d+\.\d+))");
  QString pattern = QStringLiteral("calibration, %1 grip: wrist_in_grip_m").arg(hand);
  for (const char* field : {"", " distal", " radial", " palmar"}) {
    pattern += QString::fromLatin1(field);
    for (int i = 0; i < 3; ++i)
      pattern += QStringLiteral(" ") + kNumber;
  }
  const QRegularExpressionMatch m = QRegularExpression(pattern).match(err);
  if (!m.hasMatch())
    return std::nullopt;
  const auto vec = [&](int first) {
    return glm::vec3(m.captured(first).toFloat(), m.captured(first + 1).toFloat(),
                     m.captured(first + 2).toFloat());
  };
  return tracking::GripOffset{vec(1), vec(4), vec(7), vec(10)};
}

// One eye image the simulated runtime dumped and where a world point projects in it.
struct EyeImage {
  QImage image;
  QPointF point_px;  // pixels, rows from the top
  bool in_front = false;
};

// The dumped frames' records (frame-<n>.json) in `folder`, by name, with their contents.
std::vector<std::pair<QString, QByteArray>> dumped_records(const QString& folder) {
  std::vector<std::pair<QString, QByteArray>> records;
  const QDir dir(folder);
  for (const QString& name :
       dir.entryList({QStringLiteral("frame-*.json")}, QDir::Files, QDir::Name)) {
    QFile file(dir.filePath(name));
    records.emplace_back(name, file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray());
  }
  return records;
}

// The eyes of one dumped frame (its frame-<n>.json, in `folder`), with `point_world_m`
// projected through each eye's submitted pose and field of view.
std::vector<EyeImage> dumped_eyes(const QString& folder, const QByteArray& record,
                                  glm::vec3 point_world_m) {
  std::vector<EyeImage> eyes;
  for (const QJsonValue& value :
       QJsonDocument::fromJson(record).object()[QStringLiteral("views")].toArray()) {
    const QJsonObject view = value.toObject();
    const QJsonArray p =
        view[QStringLiteral("pose")].toObject()[QStringLiteral("position")].toArray();
    const QJsonArray q =
        view[QStringLiteral("pose")].toObject()[QStringLiteral("orientation")].toArray();
    const glm::vec3 eye(static_cast<float>(p[0].toDouble()), static_cast<float>(p[1].toDouble()),
                        static_cast<float>(p[2].toDouble()));
    const glm::quat orientation(
        static_cast<float>(q[3].toDouble()), static_cast<float>(q[0].toDouble()),
        static_cast<float>(q[1].toDouble()), static_cast<float>(q[2].toDouble()));
    const QJsonObject fov = view[QStringLiteral("fov")].toObject();
    // The point in the eye's frame (-Z forward), then through the tangent field of view to
    // the image.
    const glm::vec3 local = glm::conjugate(orientation) * (point_world_m - eye);
    const double tl = std::tan(fov[QStringLiteral("angle_left")].toDouble());
    const double tr = std::tan(fov[QStringLiteral("angle_right")].toDouble());
    const double tu = std::tan(fov[QStringLiteral("angle_up")].toDouble());
    const double td = std::tan(fov[QStringLiteral("angle_down")].toDouble());
    const double x = -local.x / local.z, y = -local.y / local.z;
    EyeImage out;
    out.image = QImage(QDir(folder).filePath(view[QStringLiteral("image")].toString()));
    out.in_front = local.z < 0.0f;
    out.point_px = QPointF((x - tl) / (tr - tl) * out.image.width(),
                           (tu - y) / (tu - td) * out.image.height());
    eyes.push_back(std::move(out));
  }
  return eyes;
}

// The sRGB transfer function (IEC 61966-2-1) and its inverse, on 0..1.
double srgb_to_linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double linear_to_srgb(double c) {
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

// Why the reach to the trial's target (the first after the start point) has no metrics of
// the real hand, from the trial's stored details.
QString reach_error(const std::string& details_json) {
  const QJsonArray reaches = QJsonDocument::fromJson(QByteArray::fromStdString(details_json))
                                 .object()[QStringLiteral("reaches")]
                                 .toArray();
  for (const QJsonValue& reach : reaches)
    if (reach[QStringLiteral("target")].toInt() == 1)
      return reach[QStringLiteral("real_error")].toString();
  return QStringLiteral("no reach to the target in the details");
}

}  // namespace

// The tests that play need a runtime (QSKIP must be in the test function itself).
#ifdef EGOREACH_XR_RUNTIME_MANIFEST
#define SKIP_WITHOUT_RUNTIME()
#else
#define SKIP_WITHOUT_RUNTIME()                                                            \
  QSKIP(                                                                                  \
      "no OpenXR runtime to play on: the simulated runtime (games/simxr) is not part of " \
      "this build and EGOREACH_XR_TEST_RUNTIME is not set")
#endif

class TestPlayModes : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void no_runtime_writes_nothing_data();
  void no_runtime_writes_nothing();
  void desktop_without_display_writes_nothing();
  void every_game_plays_on_the_simulated_runtime_data();
  void every_game_plays_on_the_simulated_runtime();
  void eye_images_show_the_target_and_the_reaching_hand();
  void eye_images_are_encoded_for_the_chosen_format_data();
  void eye_images_are_encoded_for_the_chosen_format();
  void failing_runtime_interrupts_the_session();
  void questionnaire_refusals_write_nothing_data();
  void questionnaire_refusals_write_nothing();
  void questionnaire_is_answered_in_the_headset();
  void questionnaire_cut_short_stores_nothing();
  void calibration_measures_how_the_controllers_are_held_data();
  void calibration_measures_how_the_controllers_are_held();
  void restless_patient_fails_the_calibration_and_writes_nothing();
  void hand_tracking_alone_is_calibrated_and_plays();
  void left_arm_affected_plays_with_the_left_hand();
  void calibration_session_stores_the_body_measured_in_the_headset();

 private:
  static Run play(const QStringList& args, const QProcessEnvironment& env, int timeout_ms = 180000);
  QStringList session_args(const QString& game, int trials, int seed = 3) const;
  // The same for another patient of the test database.
  QStringList session_args(std::int64_t patient, const QString& game, int trials) const;
  QProcessEnvironment simulated_runtime(const QString& validation_file = {}) const;
  // The same without a display: a headless session, nothing rendered (the calibration's
  // measurements need no pixels, and its frames then cost little).
  QProcessEnvironment headless_runtime() const;
  std::vector<db::Session> sessions(std::optional<std::int64_t> patient = std::nullopt) const;
  std::vector<db::QuestionnaireResponse> responses() const;
  // The latest session completed with `trials` trials, each a success with its metrics.
  void verify_reached_with_metrics(int trials,
                                   std::optional<std::int64_t> patient = std::nullopt) const;
  std::string db_path() const {
    return dir_.filePath(QStringLiteral("clinic.sqlite")).toStdString();
  }

  QTemporaryDir dir_;
  std::int64_t patient_ = 0;
};

Run TestPlayModes::play(const QStringList& args, const QProcessEnvironment& env, int timeout_ms) {
  QProcess p;
  p.setProcessEnvironment(env);
  p.start(QStringLiteral(EGOREACH_BIN_DIR "/egoreach-play"), args);
  Run r;
  if (!p.waitForFinished(timeout_ms)) {
    p.kill();
    p.waitForFinished();
    r.err = QStringLiteral("egoreach-play did not end within %1 s").arg(timeout_ms / 1000);
    return r;
  }
  r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = QString::fromUtf8(p.readAllStandardOutput());
  r.err = QString::fromUtf8(p.readAllStandardError());
  return r;
}

QStringList TestPlayModes::session_args(const QString& game, int trials, int seed) const {
  return {QStringLiteral("--game"),    game,
          QStringLiteral("--db"),      QString::fromStdString(db_path()),
          QStringLiteral("--patient"), QString::number(patient_),
          QStringLiteral("--trials"),  QString::number(trials),
          QStringLiteral("--seed"),    QString::number(seed)};
}

QStringList TestPlayModes::session_args(std::int64_t patient, const QString& game,
                                        int trials) const {
  QStringList args = session_args(game, trials);
  args[args.indexOf(QStringLiteral("--patient")) + 1] = QString::number(patient);
  return args;
}

QProcessEnvironment TestPlayModes::simulated_runtime(const QString& validation_file) const {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
#ifdef EGOREACH_XR_RUNTIME_MANIFEST
  env.insert(QStringLiteral("XR_RUNTIME_JSON"), QStringLiteral(EGOREACH_XR_RUNTIME_MANIFEST));
#endif
  env.insert(QStringLiteral("EGOREACH_SIMXR_EYE_SIZE"), QString::fromLatin1(kEyeSize));
  // Frames as fast as the game takes them, on the runtime's virtual clock: the calibration's
  // 24 s take a fraction of that.
  env.insert(QStringLiteral("EGOREACH_SIMXR_PACING"), QStringLiteral("free"));
  if (!validation_file.isEmpty()) {
    env.insert(QStringLiteral("XR_ENABLE_API_LAYERS"),
               QStringLiteral("XR_APILAYER_LUNARG_core_validation"));
    env.insert(QStringLiteral("XR_CORE_VALIDATION_FILE_NAME"), validation_file);
  }
  return env;
}

QProcessEnvironment TestPlayModes::headless_runtime() const {
  QProcessEnvironment env = simulated_runtime();
  env.remove(QStringLiteral("DISPLAY"));
  return env;
}

std::vector<db::Session> TestPlayModes::sessions(std::optional<std::int64_t> patient) const {
  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  if (!database)
    return {};
  auto list = db::SessionRepository(database.value())
                  .list_for_patient(db::Principal::local_operator(), patient.value_or(patient_));
  return list ? list.value() : std::vector<db::Session>{};
}

std::vector<db::QuestionnaireResponse> TestPlayModes::responses() const {
  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  if (!database)
    return {};
  auto list = db::QuestionnaireRepository(database.value())
                  .list_for_patient(db::Principal::local_operator(), patient_);
  return list ? list.value() : std::vector<db::QuestionnaireResponse>{};
}

void TestPlayModes::initTestCase() {
  QVERIFY(dir_.isValid());
  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  QVERIFY2(database.ok(), database.ok() ? "" : database.error().c_str());
  auto id = test::create_played_patient(database.value(), "X001");
  QVERIFY2(id.ok(), id.ok() ? "" : id.error().c_str());
  patient_ = id.value();
}

void TestPlayModes::no_runtime_writes_nothing_data() {
  QTest::addColumn<bool>("display");
  QTest::newRow("with the spectator window") << true;
  QTest::newRow("headless, no display") << false;
}

void TestPlayModes::no_runtime_writes_nothing() {
  QFETCH(bool, display);
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert(QStringLiteral("XR_RUNTIME_JSON"), dir_.filePath(QStringLiteral("absent.json")));
  if (!display)
    env.remove(QStringLiteral("DISPLAY"));
  const std::size_t before = sessions().size();
  const Run r = play(session_args(QStringLiteral("reaching"), 2) + QStringList{"--xr"}, env);
  QVERIFY2(r.code != 0 && r.code != -1, qPrintable(r.err));
  QVERIFY2(r.err.contains(QStringLiteral("no OpenXR runtime could be started")), qPrintable(r.err));
  QVERIFY2(r.err.contains(QStringLiteral("XR_RUNTIME_JSON")), qPrintable(r.err));
  QVERIFY(r.out.isEmpty());
  QCOMPARE(sessions().size(), before);
}

void TestPlayModes::desktop_without_display_writes_nothing() {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
    env.remove(QString::fromLatin1(name));
  const std::size_t before = sessions().size();
  const Run r = play(session_args(QStringLiteral("reaching"), 2) + QStringList{"--desktop"}, env);
  QCOMPARE(r.code, 1);
  QVERIFY2(r.err.contains(QStringLiteral("--desktop needs a display")), qPrintable(r.err));
  QCOMPARE(sessions().size(), before);
}

void TestPlayModes::every_game_plays_on_the_simulated_runtime_data() {
  QTest::addColumn<QString>("game");
  // The runtime's optional devices: a setting and its value, and what the session's
  // description then names.
  QTest::addColumn<QString>("setting");
  QTest::addColumn<QString>("value");
  QTest::addColumn<QString>("described");
  QTest::newRow("reaching") << QStringLiteral("reaching") << QString() << QString() << QString();
  QTest::newRow("self-touch") << QStringLiteral("self-touch") << QString() << QString()
                              << QString();
  QTest::newRow("calibration") << QStringLiteral("calibration") << QString() << QString()
                               << QString();
  QTest::newRow("reaching with elbow, chest and waist trackers")
      << QStringLiteral("reaching") << QStringLiteral("EGOREACH_SIMXR_TRACKERS")
      << QStringLiteral("left_elbow,right_elbow,chest,waist") << QStringLiteral(", Vive trackers");
  QTest::newRow("calibration with hand tracking")
      << QStringLiteral("calibration") << QStringLiteral("EGOREACH_SIMXR_HAND_TRACKING")
      << QStringLiteral("1") << QStringLiteral(", hand tracking");
}

void TestPlayModes::every_game_plays_on_the_simulated_runtime() {
  SKIP_WITHOUT_RUNTIME();
  QFETCH(QString, game);
  QFETCH(QString, setting);
  QFETCH(QString, value);
  QFETCH(QString, described);
  const QString row = QString::fromLatin1(QTest::currentDataTag()).replace(QLatin1Char(' '), '-');
  const QString validation = dir_.filePath(QStringLiteral("validation-%1.txt").arg(row));
  const QString haptics = dir_.filePath(QStringLiteral("haptics-%1.log").arg(row));
  QProcessEnvironment env = simulated_runtime(validation);
  env.insert(QStringLiteral("XR_LOADER_DEBUG"), QStringLiteral("info"));  // says the layer loaded
  env.insert(QStringLiteral("EGOREACH_SIMXR_HAPTICS_LOG"), haptics);
  if (!setting.isEmpty())
    env.insert(setting, value);
  // Every calibration trial ends with the detection question, answered on the headset's
  // panel (pointing at Yes or No and pressing select).
  const bool calibration = game == QStringLiteral("calibration");
  const int trials = 3;
  const Run r = play(session_args(game, trials) + QStringList{"--xr"}, env);
  QVERIFY2(r.code == 0, qPrintable(r.err.right(3000)));
  // Standard output, without the loader's own lines (XR_LOADER_DEBUG).
  QStringList lines;
  for (const QString& line : r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts))
    if (!line.contains(QStringLiteral("| OpenXR-Loader]")))
      lines << line;
  QVERIFY2(lines.size() > trials, qPrintable(r.out));
  for (int n = 1; n <= trials; ++n)
    QCOMPARE(lines[n - 1], QStringLiteral("committed trial %1").arg(n));
  QVERIFY2(
      (r.out + r.err)
          .contains(QStringLiteral("succeeded loading layer XR_APILAYER_LUNARG_core_validation")),
      qPrintable(r.out.left(3000)));
  QVERIFY2(r.err.contains(QStringLiteral("eyes 240x264")), qPrintable(r.err.left(3000)));
  for (const char* device : {", Vive trackers", ", hand tracking"})
    QVERIFY2(r.err.contains(QString::fromLatin1(device)) == (described == QLatin1String(device)),
             qPrintable(r.err.left(3000)));
  QFile log(validation);
  const QString messages =
      log.open(QIODevice::ReadOnly) ? QString::fromLocal8Bit(log.readAll()).trimmed() : QString();
  QVERIFY2(messages.isEmpty(), qPrintable(messages.left(3000)));

  const std::vector<db::Session> all = sessions();
  QVERIFY(!all.empty());
  const db::Session& session = all.back();
  QCOMPARE(session.game, game.toStdString());
  QCOMPARE(session.status, db::SessionStatus::kCompleted);
  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  QVERIFY(database.ok());
  auto stored = db::TrialRepository(database.value())
                    .list_for_session(db::Principal::local_operator(), session.id);
  QVERIFY(stored.ok());
  QCOMPARE(stored.value().size(), static_cast<std::size_t>(trials));
  int successes = 0, answered = 0;
  std::vector<double> reached_s;  // when each target was reached, in order (session clock)
  for (const db::Trial& t : stored.value()) {
    QVERIFY(t.record.details_json.has_value());
    const QJsonArray targets =
        QJsonDocument::fromJson(QByteArray::fromStdString(*t.record.details_json))
            .object()[QStringLiteral("targets")]
            .toArray();
    QVERIFY(!targets.isEmpty());
    // A sequence's record starts with the point the hand started from, activated as it
    // is shown: not a target to reach.
    for (const QJsonValue& target : targets)
      if (target[QStringLiteral("activated_s")].isDouble() &&
          target[QStringLiteral("activated_s")] != target[QStringLiteral("shown_s")])
        reached_s.push_back(target[QStringLiteral("activated_s")].toDouble());
    QVERIFY(t.record.ended_at_ms > t.record.started_at_ms);
    QVERIFY(t.record.gain_db >= -1.0 && t.record.gain_db <= 2.0);
    answered += t.record.detected.has_value() ? 1 : 0;
    if (t.record.success) {
      ++successes;
      // A machine that stalls the frame loop leaves a tracking gap in the reach, and a reach
      // with a gap has no metrics by the dropout rule; any other reason is a defect.
      if (!t.record.movement_time_s) {
        const QString why = reach_error(*t.record.details_json);
        QVERIFY2(why.startsWith(QStringLiteral("tracking gap")), qPrintable(why));
      } else {
        QVERIFY(*t.record.movement_time_s > 0.0);
        QVERIFY(t.record.peak_speed_m_s && *t.record.peak_speed_m_s > 0.0);
        QVERIFY(t.record.path_length_ratio && *t.record.path_length_ratio >= 1.0);
        QVERIFY(t.record.sparc && *t.record.sparc < 0.0);
      }
    }
    auto motion =
        db::TrialRepository(database.value()).motion(db::Principal::local_operator(), t.id);
    QVERIFY(motion.ok() && motion.value().has_value());
  }
  // The scripted patient reaches the targets the headset shows it, and answers what it asks.
  QVERIFY2(successes >= 2, qPrintable(QString::number(successes)));
  QCOMPARE(answered, calibration ? trials : 0);
  // One pulse on the playing (right) hand per target reached (a trial's sequence has
  // several), of the documented 40 ms, when it was reached: the runtime records every call
  // (games/simxr/src/haptics_log.h) on its clock, so the pulses are as far apart as the
  // targets' activations (within two frames).
  QFile pulses(haptics);
  QVERIFY(pulses.open(QIODevice::ReadOnly));
  const QStringList applied =
      QString::fromUtf8(pulses.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
  static const QRegularExpression kPulse(QStringLiteral(
      R"(^apply (\d+) target_reached /user/hand/right duration_ns=40000000 frequency_hz=0 amplitude=0.6$)"));
  std::vector<double> pulse_s;
  for (const QString& line : applied) {
    const QRegularExpressionMatch match = kPulse.match(line);
    QVERIFY2(match.hasMatch(), qPrintable(line));
    pulse_s.push_back(match.captured(1).toDouble() * 1e-9);
  }
  QVERIFY2(pulse_s.size() == reached_s.size() && reached_s.size() >= std::size_t(successes),
           qPrintable(QStringLiteral("%1 targets reached, %2 successes:\n")
                          .arg(reached_s.size())
                          .arg(successes) +
                      applied.join('\n')));
  for (std::size_t i = 1; i < pulse_s.size(); ++i) {
    const double apart_s = pulse_s[i] - pulse_s[i - 1];
    const double expected_s = reached_s[i] - reached_s[i - 1];
    QVERIFY2(std::fabs(apart_s - expected_s) < 0.025,
             qPrintable(QStringLiteral("pulses %1 and %2: %3 s apart, targets %4 s")
                            .arg(i - 1)
                            .arg(i)
                            .arg(apart_s)
                            .arg(expected_s)));
  }
}

void TestPlayModes::eye_images_show_the_target_and_the_reaching_hand() {
  SKIP_WITHOUT_RUNTIME();
  QTemporaryDir dump;
  QVERIFY(dump.isValid());
  QProcessEnvironment env = simulated_runtime();
  env.insert(QStringLiteral("EGOREACH_SIMXR_DUMP"), dump.path());
  env.insert(QStringLiteral("EGOREACH_SIMXR_DUMP_EVERY"), QStringLiteral("3"));
  // Seed 4 puts the first target ahead and a little to the right, in the eyes' view (the
  // scripted patient keeps the head still).
  const Run r = play(session_args(QStringLiteral("reaching"), 1, 4) + QStringList{"--xr"}, env);
  QVERIFY2(r.code == 0, qPrintable(r.err.right(3000)));
  const std::vector<db::Session> all = sessions();
  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  QVERIFY(database.ok());
  auto stored = db::TrialRepository(database.value())
                    .list_for_session(db::Principal::local_operator(), all.back().id);
  QVERIFY(stored.ok() && stored.value().size() == 1);
  const db::TrialRecord& trial = stored.value().front().record;
  const glm::vec3 target(trial.target_pos_world_m);

  // The eyes' images are RGBA16F (the runtime lists no sRGB format), so linear colour: the
  // active target's yellow (1, 0.85, 0.05 in sRGB) is (255, 177, 1) there, held green
  // (0.15, 0.95, 0.30) is (5, 227, 23); skin (0.93, 0.69, 0.55) lit is red over green over
  // blue.
  const auto is_active = [](QColor c) {
    return c.red() > 235 && c.green() > 150 && c.green() < 200 && c.blue() < 20;
  };
  const auto is_held = [](QColor c) { return c.red() < 30 && c.green() > 190 && c.blue() < 50; };
  const auto is_skin = [](QColor c) {
    return c.red() > c.green() + 12 && c.green() > c.blue() + 6 && c.red() > 60 &&
           !(c.red() > 235 && c.blue() < 20);
  };
  int frames_with_target = 0, frames_held = 0;
  const std::vector<std::pair<QString, QByteArray>> records = dumped_records(dump.path());
  QVERIFY2(records.size() > kCalibrationFrames / 3 + 20,
           qPrintable(QString::number(records.size())));
  for (const auto& [name, record] : records) {
    if (dumped_frame(name) <= kCalibrationFrames)
      continue;  // the calibration's panel
    const std::vector<EyeImage> eyes = dumped_eyes(dump.path(), record, target);
    QCOMPARE(eyes.size(), std::size_t{2});
    std::array<std::optional<QPointF>, 2> found;
    std::array<QPointF, 2> expected;
    std::array<bool, 2> hand{}, held{};
    for (int v = 0; v < 2; ++v) {
      const QImage& image = eyes[static_cast<std::size_t>(v)].image;
      QVERIFY(!image.isNull() && eyes[static_cast<std::size_t>(v)].in_front);
      expected[v] = eyes[static_cast<std::size_t>(v)].point_px;
      // The target's pixels: their centroid is where it projects.
      double sx = 0, sy = 0;
      int n = 0, n_held = 0;
      for (int row = 0; row < image.height(); ++row)
        for (int col = 0; col < image.width(); ++col) {
          const QColor c = image.pixelColor(col, row);
          const bool h = is_held(c);
          if (h || is_active(c)) {
            sx += col + 0.5;
            sy += row + 0.5;
            ++n;
            n_held += h ? 1 : 0;
          }
        }
      if (n > 30)
        found[v] = QPointF(sx / n, sy / n);
      held[v] = n_held > n / 2;
      // The hand near the target: skin within a hand's reach of it on the image.
      const int reach_px = image.width() / 4;
      for (int row = std::max(0, static_cast<int>(expected[v].y()) - reach_px);
           row < std::min(image.height(), static_cast<int>(expected[v].y()) + reach_px) && !hand[v];
           ++row)
        for (int col = std::max(0, static_cast<int>(expected[v].x()) - reach_px);
             col < std::min(image.width(), static_cast<int>(expected[v].x()) + reach_px); ++col)
          if (is_skin(image.pixelColor(col, row))) {
            hand[v] = true;
            break;
          }
    }
    if (!found[0] || !found[1])
      continue;
    ++frames_with_target;
    for (int v = 0; v < 2; ++v) {
      // The target is partly hidden by the hand at times: its centroid moves by a few pixels.
      QVERIFY2(QLineF(*found[v], expected[v]).length() < 6.0,
               qPrintable(QStringLiteral("%1 eye %2: target at %3,%4, expected %5,%6")
                              .arg(name)
                              .arg(v)
                              .arg(found[v]->x())
                              .arg(found[v]->y())
                              .arg(expected[v].x())
                              .arg(expected[v].y())));
    }
    // The eyes see it from 63 mm apart: in the left eye it lies farther right.
    QVERIFY2(
        found[0]->x() - found[1]->x() > 1.0,
        qPrintable(QStringLiteral("%1: %2 vs %3").arg(name).arg(found[0]->x()).arg(found[1]->x())));
    // While the target is held (green) the displayed palm is on it: the hand shows beside it.
    if (held[0] && held[1]) {
      ++frames_held;
      QVERIFY2(hand[0] && hand[1],
               qPrintable(name + QStringLiteral(": no hand at the held target")));
    }
  }
  QVERIFY2(frames_with_target > 10, qPrintable(QString::number(frames_with_target)));
  QVERIFY2(frames_held >= 1, qPrintable(QString::number(frames_held)));
}

void TestPlayModes::eye_images_are_encoded_for_the_chosen_format_data() {
  QTest::addColumn<QString>("listed");  // EGOREACH_SIMXR_SWAPCHAIN_FORMATS
  QTest::addColumn<QString>("chosen");
  QTest::addColumn<bool>("srgb");
  // The client's preference (xr/swapchain_format.h) decides, not the runtime's order.
  QTest::newRow("sRGB listed last") << QStringLiteral("GL_RGBA8,GL_RGBA16F,GL_SRGB8_ALPHA8")
                                    << QStringLiteral("GL_SRGB8_ALPHA8") << true;
  QTest::newRow("10-bit before 8-bit")
      << QStringLiteral("GL_RGBA8,GL_RGB10_A2") << QStringLiteral("GL_RGB10_A2") << false;
  QTest::newRow("8-bit linear only")
      << QStringLiteral("GL_RGBA8") << QStringLiteral("GL_RGBA8") << false;
}

void TestPlayModes::eye_images_are_encoded_for_the_chosen_format() {
  SKIP_WITHOUT_RUNTIME();
  QFETCH(QString, listed);
  QFETCH(QString, chosen);
  QFETCH(bool, srgb);
  QTemporaryDir dump;
  QVERIFY(dump.isValid());
  QProcessEnvironment env = simulated_runtime();
  env.insert(QStringLiteral("EGOREACH_SIMXR_DUMP"), dump.path());
  env.insert(QStringLiteral("EGOREACH_SIMXR_DUMP_EVERY"), QStringLiteral("3"));
  env.insert(QStringLiteral("EGOREACH_SIMXR_SWAPCHAIN_FORMATS"), listed);
  // Seed 4: the first target ahead, in both eyes' view (eye_images_show_the_target...).
  const Run r = play(session_args(QStringLiteral("reaching"), 1, 4) + QStringList{"--xr"}, env);
  QVERIFY2(r.code == 0, qPrintable(r.err.right(3000)));
  QVERIFY2(r.err.contains(QStringLiteral("eyes 240x264 ") + chosen), qPrintable(r.err.left(3000)));
  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  QVERIFY(database.ok());
  auto stored = db::TrialRepository(database.value())
                    .list_for_session(db::Principal::local_operator(), sessions().back().id);
  QVERIFY(stored.ok() && stored.value().size() == 1);
  const glm::vec3 target(stored.value().front().record.target_pos_world_m);

  // The active target is drawn unlit in the palette's yellow, sRGB (1, 0.85, 0.05)
  // (games/render/palette.h); the renderer writes its linear value. An sRGB image stores
  // the sRGB encoding of what is written (the palette's bytes); a linear image stores the
  // linear value. Encoded twice, or not at all, the bytes would be those of the other
  // rows, or brighter still.
  const std::array<double, 3> palette = {1.0, 0.85, 0.05};
  const auto bytes = [](const std::array<double, 3>& c) {
    return std::array<int, 3>{static_cast<int>(std::lround(c[0] * 255)),
                              static_cast<int>(std::lround(c[1] * 255)),
                              static_cast<int>(std::lround(c[2] * 255))};
  };
  std::array<double, 3> linear{}, twice{};
  for (std::size_t i = 0; i < 3; ++i) {
    linear[i] = srgb_to_linear(palette[i]);
    twice[i] = linear_to_srgb(palette[i]);
  }
  const std::array<int, 3> expected = srgb ? bytes(palette) : bytes(linear);
  const std::array<int, 3> wrong = srgb ? bytes(linear) : bytes(palette);
  const auto near = [](QColor c, const std::array<int, 3>& want) {
    return std::abs(c.red() - want[0]) <= 2 && std::abs(c.green() - want[1]) <= 2 &&
           std::abs(c.blue() - want[2]) <= 2;
  };
  int matched = 0, seen = 0;
  const std::vector<std::pair<QString, QByteArray>> records = dumped_records(dump.path());
  QVERIFY2(records.size() > kCalibrationFrames / 3 + 20,
           qPrintable(QString::number(records.size())));
  for (const auto& [name, record] : records) {
    if (dumped_frame(name) <= kCalibrationFrames)
      continue;  // the calibration's panel
    for (const EyeImage& eye : dumped_eyes(dump.path(), record, target)) {
      QVERIFY(!eye.image.isNull() && eye.in_front);
      const QPoint at = eye.point_px.toPoint();
      if (!eye.image.rect().contains(at))
        continue;
      const QColor c = eye.image.pixelColor(at);
      ++seen;
      matched += near(c, expected) ? 1 : 0;
      // Never the other encodings (the hand or a held target's green may cover the centre).
      QVERIFY2(!near(c, wrong) && !near(c, bytes(twice)),
               qPrintable(QStringLiteral("%1: %2,%3,%4 at the target's centre")
                              .arg(name)
                              .arg(c.red())
                              .arg(c.green())
                              .arg(c.blue())));
    }
  }
  // Until the hand arrives the target's centre shows its colour.
  QVERIFY2(matched >= 10 && matched * 3 >= seen,
           qPrintable(QStringLiteral("%1 of %2 eye images show %3,%4,%5 at the target's centre")
                          .arg(matched)
                          .arg(seen)
                          .arg(expected[0])
                          .arg(expected[1])
                          .arg(expected[2])));
}

void TestPlayModes::failing_runtime_interrupts_the_session() {
  SKIP_WITHOUT_RUNTIME();
  QProcessEnvironment env = simulated_runtime();
  // After the calibration, long enough for a first trial at the scripted patient's pace, far
  // too short for ten.
  env.insert(QStringLiteral("EGOREACH_SIMXR_FAIL_AFTER_FRAMES"),
             QString::number(kCalibrationFrames + 900));
  const Run r = play(session_args(QStringLiteral("reaching"), 10) + QStringList{"--xr"}, env);
  QVERIFY2(r.code == 1, qPrintable(r.err.right(3000)));
  QVERIFY2(r.err.contains(QStringLiteral("interrupted")), qPrintable(r.err.right(3000)));
  const std::vector<db::Session> all = sessions();
  const db::Session& session = all.back();
  QCOMPARE(session.status, db::SessionStatus::kInterrupted);
  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  QVERIFY(database.ok());
  auto stored = db::TrialRepository(database.value())
                    .list_for_session(db::Principal::local_operator(), session.id);
  QVERIFY(stored.ok());
  const int committed = static_cast<int>(r.out.count(QStringLiteral("committed trial")));
  QVERIFY2(committed >= 1 && committed < 10, qPrintable(r.out));
  QCOMPARE(static_cast<int>(stored.value().size()), committed);
}

void TestPlayModes::questionnaire_refusals_write_nothing_data() {
  QTest::addColumn<QStringList>("args");
  QTest::addColumn<QString>("named");
  QTest::addColumn<int>("code");
  QTest::newRow("unknown id") << QStringList{"--xr", "--questionnaire", "veq,nosuch"}
                              << QStringLiteral("'nosuch'") << 2;
  QTest::newRow("a clinical scale")
      << QStringList{"--xr", "--questionnaire", "arat"} << QStringLiteral("'arat'") << 2;
  QTest::newRow("twice") << QStringList{"--desktop", "--questionnaire", "sus,sus"}
                         << QStringLiteral("'sus'") << 2;
  QTest::newRow("headless") << QStringList{"--headless", "--questionnaire", "veq"}
                            << QStringLiteral("--questionnaire") << 2;
  QTest::newRow("a language that is not one")
      << QStringList{"--xr", "--questionnaire", "veq", "--language", "english"}
      << QStringLiteral("'english'") << 2;
}

void TestPlayModes::questionnaire_refusals_write_nothing() {
  QFETCH(QStringList, args);
  QFETCH(QString, named);
  QFETCH(int, code);
  const std::size_t sessions_before = sessions().size();
  const std::size_t responses_before = responses().size();
  const Run r = play(session_args(QStringLiteral("reaching"), 1) + args, simulated_runtime());
  QCOMPARE(r.code, code);
  QVERIFY2(r.err.contains(named), qPrintable(r.err));
  QVERIFY(r.out.isEmpty());
  QCOMPARE(sessions().size(), sessions_before);
  QCOMPARE(responses().size(), responses_before);
}

void TestPlayModes::questionnaire_is_answered_in_the_headset() {
  SKIP_WITHOUT_RUNTIME();
  QTemporaryDir dump;
  QVERIFY(dump.isValid());
  const QString validation = dir_.filePath(QStringLiteral("validation-questionnaire.txt"));
  QProcessEnvironment env = simulated_runtime(validation);
  env.insert(QStringLiteral("EGOREACH_SIMXR_DUMP"), dump.path());
  env.insert(QStringLiteral("EGOREACH_SIMXR_DUMP_EVERY"), QStringLiteral("15"));
  // The point chosen on each item, from the lowest (VEQ: 1..7, so the answer is 1 + point).
  const std::vector<int> points{6, 0, 3, 5, 1, 2, 4, 6, 6, 0, 2, 3};
  QStringList listed;
  for (int p : points)
    listed << QString::number(p);
  env.insert(QStringLiteral("EGOREACH_SIMXR_QUESTIONNAIRE_ANSWERS"), listed.join(','));
  const Run r = play(session_args(QStringLiteral("reaching"), 1, 4) +
                         QStringList{"--xr", "--questionnaire", "veq"},
                     env);
  QVERIFY2(r.code == 0, qPrintable(r.err.right(3000)));
  QFile log(validation);
  const QString messages =
      log.open(QIODevice::ReadOnly) ? QString::fromLocal8Bit(log.readAll()).trimmed() : QString();
  QVERIFY2(messages.isEmpty(), qPrintable(messages.left(3000)));
  const db::Session session = sessions().back();
  QCOMPARE(session.status, db::SessionStatus::kCompleted);
  const std::vector<db::QuestionnaireResponse> all = responses();
  QVERIFY(!all.empty());
  const db::QuestionnaireResponse& response = all.back();
  QVERIFY2(r.out.contains(QStringLiteral("stored questionnaire veq response %1").arg(response.id)),
           qPrintable(r.out));
  QCOMPARE(response.data.session_id, std::optional<std::int64_t>(session.id));
  QCOMPARE(response.data.instrument, std::string("veq"));
  QCOMPARE(response.data.instrument_version, std::string("1.0"));
  // The answers the scripted patient pressed, item by item in the definition's order.
  const std::vector<std::string> items{"ow1", "ow2", "ow3", "ow4", "ag1", "ag2",
                                       "ag3", "ag4", "ch1", "ch2", "ch3", "ch4"};
  QCOMPARE(response.data.answers.size(), items.size());
  for (std::size_t i = 0; i < items.size(); ++i)
    QCOMPARE(response.data.answers.at(items[i]), 1.0 + points[i]);
  // Roth & Latoschik 2020: each factor the mean of its four items, no total.
  const auto mean = [&](std::size_t first) {
    return (4.0 + points[first] + points[first + 1] + points[first + 2] + points[first + 3]) / 4.0;
  };
  QCOMPARE(response.data.scores.size(), std::size_t{3});
  QCOMPARE(response.data.scores.at("ownership"), mean(0));
  QCOMPARE(response.data.scores.at("agency"), mean(4));
  QCOMPARE(response.data.scores.at("change"), mean(8));

  // The panel opens 0.75 m ahead of the head (the middle of the eyes), 12 cm below it,
  // facing it; the patient keeps the head still, so each dumped frame's own eyes place it.
  // Where its centre projects, the board's dark blue shows, and its letters' near-white
  // pixels are around it (RGBA16F images: linear values).
  const auto is_board = [](QColor c) {
    return c.blue() > c.red() + 3 && c.red() < 30 && c.blue() < 60;
  };
  const auto is_letter = [](QColor c) {
    return c.red() > 180 && c.green() > 180 && c.blue() > 180;
  };
  int frames_with_panel = 0;
  for (const auto& [name, record] : dumped_records(dump.path())) {
    if (dumped_frame(name) <= kCalibrationFrames)  // the calibration's own panel
      continue;
    const QJsonArray views =
        QJsonDocument::fromJson(record).object()[QStringLiteral("views")].toArray();
    if (views.size() != 2)
      continue;
    glm::vec3 head(0.0f);
    glm::vec3 ahead(0.0f);
    for (const QJsonValue& v : views) {
      const QJsonObject pose = v.toObject()[QStringLiteral("pose")].toObject();
      const QJsonArray p = pose[QStringLiteral("position")].toArray();
      const QJsonArray q = pose[QStringLiteral("orientation")].toArray();
      head +=
          0.5f * glm::vec3(static_cast<float>(p[0].toDouble()), static_cast<float>(p[1].toDouble()),
                           static_cast<float>(p[2].toDouble()));
      const glm::quat o(static_cast<float>(q[3].toDouble()), static_cast<float>(q[0].toDouble()),
                        static_cast<float>(q[1].toDouble()), static_cast<float>(q[2].toDouble()));
      ahead += 0.5f * (o * glm::vec3(0.0f, 0.0f, -1.0f));
    }
    ahead.y = 0.0f;
    ahead = glm::normalize(ahead);
    const glm::vec3 centre = head + 0.75f * ahead - glm::vec3(0.0f, 0.12f, 0.0f);
    const std::vector<EyeImage> eyes = dumped_eyes(dump.path(), record, centre);
    bool shown = true;
    for (const EyeImage& eye : eyes) {
      if (!eye.in_front || !is_board(eye.image.pixelColor(eye.point_px.toPoint()))) {
        shown = false;
        break;
      }
      // Letters within the panel's half width around the centre (about 25 degrees).
      const int reach_px = eye.image.width() / 5;
      int letters = 0;
      for (int row = std::max(0, eye.point_px.toPoint().y() - reach_px);
           row < std::min(eye.image.height(), eye.point_px.toPoint().y() + reach_px); ++row)
        for (int col = std::max(0, eye.point_px.toPoint().x() - reach_px);
             col < std::min(eye.image.width(), eye.point_px.toPoint().x() + reach_px); ++col)
          letters += is_letter(eye.image.pixelColor(col, row)) ? 1 : 0;
      if (letters < 40)
        shown = false;
    }
    frames_with_panel += shown ? 1 : 0;
  }
  QVERIFY2(frames_with_panel >= 10, qPrintable(QString::number(frames_with_panel)));
}

void TestPlayModes::questionnaire_cut_short_stores_nothing() {
  SKIP_WITHOUT_RUNTIME();
  QProcessEnvironment env = simulated_runtime();
  // The runtime asks the application to exit (the headset taken off) after the trial and
  // during the questionnaire: after the calibration, the trial takes its scripted patient
  // about 2 s, the twelve items about 12 s more; 400 frames are 4.4 s of the runtime's
  // virtual clock (free pacing: no frame is skipped however loaded the machine).
  env.insert(QStringLiteral("EGOREACH_SIMXR_FRAMES"), QStringLiteral("%1").arg(kCutAfterFrames));
  const std::size_t responses_before = responses().size();
  const Run r = play(session_args(QStringLiteral("reaching"), 1, 4) +
                         QStringList{"--xr", "--questionnaire", "veq"},
                     env);
  QVERIFY2(r.code == 1, qPrintable(r.err.right(3000)));
  QVERIFY2(r.out.contains(QStringLiteral("committed trial 1")), qPrintable(r.out));
  QVERIFY2(r.err.contains(QStringLiteral("the questionnaire was not completed (veq: item ")),
           qPrintable(r.err.right(3000)));
  QVERIFY2(!r.out.contains(QStringLiteral("stored questionnaire")), qPrintable(r.out));
  const db::Session session = sessions().back();
  QCOMPARE(session.status, db::SessionStatus::kCompleted);
  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  QVERIFY(database.ok());
  auto stored = db::TrialRepository(database.value())
                    .list_for_session(db::Principal::local_operator(), session.id);
  QVERIFY(stored.ok() && stored.value().size() == 1);
  QCOMPARE(responses().size(), responses_before);
}

void TestPlayModes::calibration_measures_how_the_controllers_are_held_data() {
  QTest::addColumn<QString>("hold");  // EGOREACH_SIMXR_GRIP_OFFSET, empty for the default
  QTest::newRow("the default hold") << QString();
  QTest::newRow("1.5 cm deeper, 1 cm along, turned 15, -10, 20 degrees")
      << QStringLiteral("0.015,-0.01,15,-10,20");
  QTest::newRow("2 cm shallower, turned -20 degrees about the hand")
      << QStringLiteral("-0.02,0,0,0,-20");
}

void TestPlayModes::calibration_measures_how_the_controllers_are_held() {
  SKIP_WITHOUT_RUNTIME();
  QFETCH(QString, hold);
  QProcessEnvironment env = headless_runtime();
  if (!hold.isEmpty())
    env.insert(QStringLiteral("EGOREACH_SIMXR_GRIP_OFFSET"), hold);
  const std::size_t before = sessions().size();
  const int trials = 2;
  const Run r = play(session_args(QStringLiteral("reaching"), trials) + QStringList{"--xr"}, env);
  QVERIFY2(r.code == 0, qPrintable(r.err.right(3000)));
  QVERIFY2(r.err.contains(QStringLiteral("calibrated in 1 attempt(s)")), qPrintable(r.err));
  // Each hand's offset as the patient holds the controller (grip_offset.h's definition of a
  // hold, independent of the measurement): within the core tests' noise-free bound of a
  // tenth of a millimetre and a tenth of a degree, doubled for the printed digits.
  auto parsed = tracking::parse_grip_hold(hold.isEmpty() ? "0,0,0,0,0" : hold.toStdString());
  QVERIFY(parsed.ok());
  for (const int side : {tracking::kLeft, tracking::kRight}) {
    const QString hand = side == tracking::kLeft ? QStringLiteral("left") : QStringLiteral("right");
    const std::optional<tracking::GripOffset> measured = reported_grip(r.err, hand);
    QVERIFY2(measured.has_value(), qPrintable(r.err));
    const tracking::GripOffset truth =
        tracking::held_grip_offset(tracking::nominal_grip_offset({}, side), parsed.value());
    const float wrist_m = glm::distance(measured->wrist_in_grip_m, truth.wrist_in_grip_m);
    float worst_deg = 0.0f;
    for (const auto& [a, b] :
         {std::pair{measured->distal, truth.distal}, std::pair{measured->radial, truth.radial},
          std::pair{measured->palmar, truth.palmar}})
      worst_deg = std::max(worst_deg, glm::degrees(std::acos(std::min(1.0f, glm::dot(a, b)))));
    qInfo("%s hand: the wrist measured %.5f m off, the hand's axes within %.3f degrees",
          qPrintable(hand), double(wrist_m), double(worst_deg));
    QVERIFY2(
        wrist_m < 0.0002f && worst_deg < 0.2f,
        qPrintable(QStringLiteral("%1: %2 m, %3 degrees").arg(hand).arg(wrist_m).arg(worst_deg)));
  }
  // Then the session plays on the calibrated skeleton: its trials land with their metrics.
  QCOMPARE(sessions().size(), before + 1);
  verify_reached_with_metrics(trials);
}

void TestPlayModes::restless_patient_fails_the_calibration_and_writes_nothing() {
  SKIP_WITHOUT_RUNTIME();
  QProcessEnvironment env = headless_runtime();
  env.insert(QStringLiteral("EGOREACH_SIMXR_RESTLESS"), QStringLiteral("1"));
  const std::size_t before = sessions().size();
  const Run r = play(session_args(QStringLiteral("reaching"), 2) + QStringList{"--xr"}, env);
  QVERIFY2(r.code == 1, qPrintable(QString::number(r.code) + ": " + r.err.right(3000)));
  // Each attempt's failure, then the end: what failed and that nothing was written.
  for (int attempt = 1; attempt <= 3; ++attempt) {
    QVERIFY2(r.err.contains(QStringLiteral("egoreach-play: calibration, upright: not held still "
                                           "(under 5 cm/s for 30 frames): hold it until the next "
                                           "instruction (attempt %1 of 3)")
                                .arg(attempt)),
             qPrintable(r.err));
  }
  QVERIFY2(r.err.contains(QStringLiteral("egoreach-play: calibration failed after 3 attempts: "
                                         "calibration, upright: not held still")),
           qPrintable(r.err));
  QVERIFY2(r.err.trimmed().endsWith(QStringLiteral("; nothing was written")), qPrintable(r.err));
  QVERIFY2(r.out.isEmpty(), qPrintable(r.out));
  QCOMPARE(sessions().size(), before);
}

void TestPlayModes::hand_tracking_alone_is_calibrated_and_plays() {
  SKIP_WITHOUT_RUNTIME();
  QProcessEnvironment env = headless_runtime();
  env.insert(QStringLiteral("EGOREACH_SIMXR_CONTROLLERS"), QStringLiteral("0"));
  env.insert(QStringLiteral("EGOREACH_SIMXR_HAND_TRACKING"), QStringLiteral("1"));
  const int trials = 2;
  const Run r = play(session_args(QStringLiteral("reaching"), trials) + QStringList{"--xr"}, env);
  QVERIFY2(r.code == 0, qPrintable(r.err.right(3000)));
  QVERIFY2(r.err.contains(QStringLiteral("calibrated in 1 attempt(s)")), qPrintable(r.err));
  // The wrists come from the hand joints: the grips the calibration reads from them sit as a
  // controller held the default way would.
  for (const int side : {tracking::kLeft, tracking::kRight}) {
    const std::optional<tracking::GripOffset> measured = reported_grip(
        r.err, side == tracking::kLeft ? QStringLiteral("left") : QStringLiteral("right"));
    QVERIFY2(measured.has_value(), qPrintable(r.err));
    QVERIFY(glm::distance(measured->wrist_in_grip_m,
                          tracking::nominal_grip_offset({}, side).wrist_in_grip_m) < 0.0005f);
  }
  verify_reached_with_metrics(trials);
}

void TestPlayModes::left_arm_affected_plays_with_the_left_hand() {
  SKIP_WITHOUT_RUNTIME();
  // Nothing tells the runtime which hand plays but the application's scenes: the scripted
  // patient takes the hand they name, though the calibration came first.
  std::int64_t patient = 0;
  {
    auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
    QVERIFY(database.ok());
    auto id = test::create_played_patient(database.value(), "X002", "left");
    QVERIFY2(id.ok(), id.ok() ? "" : id.error().c_str());
    patient = id.value();
  }
  const QString haptics = dir_.filePath(QStringLiteral("haptics-left.log"));
  QProcessEnvironment env = headless_runtime();
  env.insert(QStringLiteral("EGOREACH_SIMXR_HAPTICS_LOG"), haptics);
  const int trials = 2;
  const Run r = play(session_args(patient, QStringLiteral("reaching"), trials) +
                         QStringList{QStringLiteral("--xr")},
                     env);
  QVERIFY2(r.code == 0, qPrintable(r.err.right(3000)));
  verify_reached_with_metrics(trials, patient);
  // Every target reached pulses the left controller.
  QFile pulses(haptics);
  QVERIFY(pulses.open(QIODevice::ReadOnly));
  const QStringList applied =
      QString::fromUtf8(pulses.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
  QVERIFY(applied.size() >= trials);
  for (const QString& line : applied)
    QVERIFY2(line.contains(QStringLiteral(" target_reached /user/hand/left ")), qPrintable(line));
}

void TestPlayModes::calibration_session_stores_the_body_measured_in_the_headset() {
  SKIP_WITHOUT_RUNTIME();
  // The record says 1.7 m; the patient in the headset is the default humanoid at 1.9 m.
  std::int64_t patient = 0;
  {
    auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
    QVERIFY(database.ok());
    auto id = test::create_played_patient(database.value(), "X003");
    QVERIFY2(id.ok(), id.ok() ? "" : id.error().c_str());
    patient = id.value();
  }
  constexpr double kHeightM = 1.9;
  QProcessEnvironment env = headless_runtime();
  env.insert(QStringLiteral("EGOREACH_SIMXR_PATIENT_HEIGHT_M"), QString::number(kHeightM));
  // Past the familiarisation trials, so that the staircase has answers and a JND is stored.
  const Run r = play(session_args(patient, QStringLiteral("calibration"), 12) +
                         QStringList{QStringLiteral("--xr")},
                     env);
  QVERIFY2(r.code == 0, qPrintable(r.err.right(3000)));
  QVERIFY2(r.out.contains(QStringLiteral("stored calibration ")), qPrintable(r.out));
  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  QVERIFY(database.ok());
  auto latest =
      db::CalibrationRepository(database.value()).latest(db::Principal::local_operator(), patient);
  QVERIFY(latest.ok() && latest.value().has_value());
  const db::CalibrationData& stored = latest.value()->data;
  QVERIFY(stored.jnd_db.has_value());
  // The humanoid's Drillis & Contini fractions of its height: shoulder joints 0.259 apart,
  // shoulder to wrist 0.332, eyes standing 0.936; measured within 1.5 cm a length (the palm
  // on the shoulder), the stature within 1.5 cm over 0.332. The record's body would be 5 cm
  // narrower and 7 cm shorter in the arm.
  const auto near = [](double value, double expected, double within) {
    return std::abs(value - expected) < within;
  };
  const QString got = QStringLiteral("width %1, arms %2 %3, eyes %4")
                          .arg(stored.shoulder_width_m)
                          .arg(stored.left_arm_length_m)
                          .arg(stored.right_arm_length_m)
                          .arg(stored.eye_height_m);
  QVERIFY2(near(stored.shoulder_width_m, 0.259 * kHeightM, 0.015), qPrintable(got));
  QVERIFY2(near(stored.left_arm_length_m, 0.332 * kHeightM, 0.015), qPrintable(got));
  QVERIFY2(near(stored.right_arm_length_m, 0.332 * kHeightM, 0.015), qPrintable(got));
  QVERIFY2(near(stored.eye_height_m, 0.936 * kHeightM, 0.936 * 0.015 / 0.332), qPrintable(got));
}

void TestPlayModes::verify_reached_with_metrics(int trials,
                                                std::optional<std::int64_t> patient) const {
  const std::vector<db::Session> all = sessions(patient);
  QVERIFY(!all.empty());
  QCOMPARE(all.back().status, db::SessionStatus::kCompleted);
  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  QVERIFY(database.ok());
  auto stored = db::TrialRepository(database.value())
                    .list_for_session(db::Principal::local_operator(), all.back().id);
  QVERIFY(stored.ok());
  QCOMPARE(stored.value().size(), static_cast<std::size_t>(trials));
  for (const db::Trial& t : stored.value()) {
    QVERIFY(t.record.success);
    QVERIFY2(t.record.movement_time_s && *t.record.movement_time_s > 0.0,
             qPrintable(reach_error(t.record.details_json.value_or(""))));
    QVERIFY(t.record.peak_speed_m_s && *t.record.peak_speed_m_s > 0.0);
  }
}

QTEST_GUILESS_MAIN(TestPlayModes)
#include "test_play_modes.moc"
