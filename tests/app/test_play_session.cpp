// egoreach-play --session (SPEC section 8) as real processes on a real database: a session
// the dashboard planned is refused, in every mode and before anything is written, when it
// is unknown, of another patient or game, or not planned (played, running, cancelled);
// otherwise it is claimed and played with its trials and gain, its JSON progress lines
// (targets shown, trials committed, the end) match the committed trials one for one; and
// SIGTERM or SIGINT mid-session stops it, headless and in the headset (the simulated
// runtime): the committed trials kept, the session 'stopped', exit status 3. In the headset
// the calibration's progress line comes before the session's; a calibration that fails
// (a patient who never holds still) or is stopped leaves the planned session planned, with
// nothing written.
#include <QtTest>

#include <cmath>
#include <csignal>

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include "egoreach/db/database.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"
#include "played_patient.h"

using namespace egoreach;

namespace {

struct Run {
  int code = -1;
  QString out, err;
};

const db::Principal kOperator = db::Principal::local_operator();

Run finished(QProcess& p, int timeout_ms) {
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

// The JSON progress lines of an output (the summary lines after them are not JSON).
std::vector<QJsonObject> progress_lines(const QString& out) {
  std::vector<QJsonObject> lines;
  for (const QString& line : out.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
    if (!line.startsWith(QLatin1Char('{')))
      continue;
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(line.toUtf8(), &error);
    if (error.error == QJsonParseError::NoError && doc.isObject())
      lines.push_back(doc.object());
    else
      lines.push_back({{QStringLiteral("event"), QStringLiteral("unparsable: ") + line}});
  }
  return lines;
}

std::vector<QJsonObject> events(const std::vector<QJsonObject>& lines, const char* event) {
  std::vector<QJsonObject> out;
  for (const QJsonObject& line : lines)
    if (line.value(QStringLiteral("event")).toString() == QLatin1String(event))
      out.push_back(line);
  return out;
}

}  // namespace

class TestPlaySession : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void refuses_what_it_may_not_play_data();
  void refuses_what_it_may_not_play();
  void plays_the_planned_session_with_progress_lines();
  void a_stop_request_ends_the_session_stopped_data();
  void a_stop_request_ends_the_session_stopped();
  void the_headset_plays_a_planned_session_and_stops_on_request();
  void a_failed_calibration_leaves_the_session_planned();
  void a_stop_during_the_calibration_leaves_the_session_planned();

 private:
  std::int64_t plan(const std::string& game, int trials, double gain_db,
                    std::optional<std::int64_t> patient = std::nullopt) const;
  QStringList args(const QString& game, std::int64_t session, const QString& mode,
                   std::optional<std::int64_t> patient = std::nullopt) const;
  static QProcessEnvironment environment();
  // The simulated runtime for --xr, its frames as fast as the game takes them (`pacing`
  // "free") or in real time ("real").
  static QProcessEnvironment headset_environment(const QString& pacing);
  db::Session session(std::int64_t id) const;
  std::vector<db::Trial> trials(std::int64_t session) const;
  std::size_t session_count() const;
  // Plays a planned session of 1000 trials in `mode`, sends `signal` after `before_stop`
  // commits, and checks the stop: exit status 3, the session 'stopped', its trials kept.
  void stop_mid_session(const QString& mode, const QProcessEnvironment& env, int signal,
                        int before_stop);
  std::string db_path() const {
    return dir_.filePath(QStringLiteral("clinic.sqlite")).toStdString();
  }

  QTemporaryDir dir_;
  std::int64_t patient_ = 0;
  std::int64_t other_patient_ = 0;
};

void TestPlaySession::initTestCase() {
  QVERIFY(dir_.isValid());
  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  QVERIFY2(database.ok(), database.ok() ? "" : database.error().c_str());
  auto id = test::create_played_patient(database.value(), "S001");
  QVERIFY2(id.ok(), id.ok() ? "" : id.error().c_str());
  patient_ = id.value();
  auto other = test::create_played_patient(database.value(), "S002");
  QVERIFY(other.ok());
  other_patient_ = other.value();
}

std::int64_t TestPlaySession::plan(const std::string& game, int trials, double gain_db,
                                   std::optional<std::int64_t> patient) const {
  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  if (!database)
    return 0;
  db::SessionPlanRequest r;
  r.patient_id = patient.value_or(patient_);
  r.game = game;
  r.trials = trials;
  r.gain_db = gain_db;
  r.gain_policy = "fixed";
  r.gain_reason = "planned for the test";
  auto id = db::SessionRepository(database.value()).plan(kOperator, r);
  return id ? id.value() : 0;
}

QStringList TestPlaySession::args(const QString& game, std::int64_t session, const QString& mode,
                                  std::optional<std::int64_t> patient) const {
  return {QStringLiteral("--game"),
          game,
          QStringLiteral("--db"),
          QString::fromStdString(db_path()),
          QStringLiteral("--patient"),
          QString::number(patient.value_or(patient_)),
          QStringLiteral("--session"),
          QString::number(session),
          mode};
}

QProcessEnvironment TestPlaySession::environment() {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  // No runtime: a refusal must come before the headset is even looked for.
  env.insert(QStringLiteral("XR_RUNTIME_JSON"), QStringLiteral("/nonexistent/runtime.json"));
  return env;
}

db::Session TestPlaySession::session(std::int64_t id) const {
  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  if (!database)
    return {};
  auto s = db::SessionRepository(database.value()).get(kOperator, id);
  return s ? s.value() : db::Session{};
}

std::vector<db::Trial> TestPlaySession::trials(std::int64_t session) const {
  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  if (!database)
    return {};
  auto t = db::TrialRepository(database.value()).list_for_session(kOperator, session);
  return t ? t.value() : std::vector<db::Trial>{};
}

std::size_t TestPlaySession::session_count() const {
  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  if (!database)
    return 0;
  std::size_t n = 0;
  for (const std::int64_t p : {patient_, other_patient_})
    n += db::SessionRepository(database.value()).list_for_patient(kOperator, p).value().size();
  return n;
}

void TestPlaySession::refuses_what_it_may_not_play_data() {
  QTest::addColumn<QString>("mode");
  QTest::newRow("headless") << QStringLiteral("--headless");
  QTest::newRow("desktop") << QStringLiteral("--desktop");
  QTest::newRow("xr") << QStringLiteral("--xr");
}

void TestPlaySession::refuses_what_it_may_not_play() {
  QFETCH(QString, mode);
  const std::int64_t planned = plan("reaching", 3, 1.0);
  QVERIFY(planned > 0);
  const std::int64_t theirs = plan("reaching", 3, 1.0, other_patient_);
  QVERIFY(theirs > 0);
  const std::int64_t cancelled = plan("reaching", 3, 1.0);
  const std::int64_t played = plan("reaching", 2, 1.0);
  {
    auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
    QVERIFY(database.ok());
    db::SessionRepository sessions(database.value());
    QVERIFY(sessions.cancel(kOperator, cancelled).ok());
    auto running = sessions.claim(kOperator, played);
    QVERIFY(running.ok());
    QVERIFY(sessions.finish(kOperator, running.value(), db::SessionStatus::kCompleted).ok());
  }
  struct Case {
    QStringList arguments;
    QString words;
  };
  const QString reaching = QStringLiteral("reaching");
  const std::vector<Case> cases = {
      {args(reaching, planned + 1000, mode),
       QStringLiteral("session %1: table sessions: no session").arg(planned + 1000)},
      {args(reaching, theirs, mode),
       QStringLiteral("session %1 is a session of patient %2, not of patient %3 (--patient)")
           .arg(theirs)
           .arg(other_patient_)
           .arg(patient_)},
      {args(QStringLiteral("self-touch"), planned, mode),
       QStringLiteral("session %1 is a session of game 'reaching', not of 'self-touch' (--game)")
           .arg(planned)},
      {args(reaching, cancelled, mode),
       QStringLiteral("session %1 is not planned (it is cancelled)").arg(cancelled)},
      {args(reaching, played, mode),
       QStringLiteral("session %1 is not planned (it is completed)").arg(played)},
      {args(reaching, planned, mode) + QStringList{QStringLiteral("--trials"), "5"},
       QStringLiteral("--trials: a planned session's trials are fixed")},
  };
  const std::size_t before = session_count();
  for (const Case& c : cases) {
    QProcess p;
    p.setProcessEnvironment(environment());
    p.start(QStringLiteral(EGOREACH_BIN_DIR "/egoreach-play"), c.arguments);
    const Run r = finished(p, 120000);
    QVERIFY2(r.code == 1 || r.code == 2, qPrintable(c.arguments.join(' ') + ": " + r.err));
    QVERIFY2(r.err.contains(c.words), qPrintable(r.err + " / expected: " + c.words));
    QVERIFY2(r.out.isEmpty(), qPrintable(r.out));
  }
  // Nothing written: no new session, the planned ones still planned.
  QCOMPARE(session_count(), before);
  QCOMPARE(session(planned).status, db::SessionStatus::kPlanned);
  QCOMPARE(session(theirs).status, db::SessionStatus::kPlanned);

  // A session running elsewhere is refused too: claim it here, then ask the game to play it.
  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  QVERIFY(database.ok());
  auto running = db::SessionRepository(database.value()).claim(kOperator, planned);
  QVERIFY(running.ok());
  QProcess p;
  p.setProcessEnvironment(environment());
  p.start(QStringLiteral(EGOREACH_BIN_DIR "/egoreach-play"), args(reaching, planned, mode));
  const Run r = finished(p, 120000);
  QCOMPARE(r.code, 1);
  QVERIFY2(r.err.contains(QStringLiteral("session %1 is not planned (it is active)").arg(planned)),
           qPrintable(r.err));
  QVERIFY(db::SessionRepository(database.value())
              .finish(kOperator, running.value(), db::SessionStatus::kCompleted)
              .ok());
}

void TestPlaySession::plays_the_planned_session_with_progress_lines() {
  // +0.5 dB: not the program's gain (+1.5 dB, +1 dB after its change limit), so a trial at
  // +0.5 dB was played at the session's gain.
  const int planned_trials = 4;
  const std::int64_t id = plan("reaching", planned_trials, 0.5);
  QVERIFY(id > 0);
  QProcess p;
  p.start(QStringLiteral(EGOREACH_BIN_DIR "/egoreach-play"),
          args(QStringLiteral("reaching"), id, QStringLiteral("--headless")));
  const Run r = finished(p, 180000);
  QVERIFY2(r.code == 0, qPrintable(r.err));
  const std::vector<QJsonObject> lines = progress_lines(r.out);
  QVERIFY2(!lines.empty(), qPrintable(r.out));
  QCOMPARE(lines.front().value("event").toString(), QStringLiteral("session"));
  QCOMPARE(lines.front().value("session").toInteger(), id);
  QCOMPARE(lines.front().value("trials").toInt(), planned_trials);
  QCOMPARE(lines.front().value("gain_db").toDouble(), 0.5);
  QCOMPARE(lines.front().value("reason").toString(), QStringLiteral("planned for the test"));
  QCOMPARE(lines.back().value("event").toString(), QStringLiteral("end"));
  QCOMPARE(lines.back().value("status").toString(), QStringLiteral("completed"));
  QCOMPARE(lines.back().value("committed").toInt(), planned_trials);

  const std::vector<db::Trial> stored = trials(id);
  QCOMPARE(static_cast<int>(stored.size()), planned_trials);
  const std::vector<QJsonObject> committed = events(lines, "trial");
  QCOMPARE(committed.size(), stored.size());
  for (std::size_t i = 0; i < stored.size(); ++i) {
    const db::TrialRecord& t = stored[i].record;
    const QJsonObject& line = committed[i];
    QCOMPARE(line.value("session").toInteger(), id);
    QCOMPARE(line.value("trial").toInt(), t.trial_index + 1);
    QCOMPARE(line.value("trial").toInt(), static_cast<int>(i) + 1);
    QCOMPARE(line.value("trials").toInt(), planned_trials);
    QCOMPARE(line.value("committed").toInt(), static_cast<int>(i) + 1);
    QCOMPARE(line.value("success").toBool(), t.success);
    QCOMPARE(line.value("gain_db").toDouble(), t.gain_db);
    QCOMPARE(t.gain_db, 0.5);
    QCOMPARE(line.contains("peak_speed_m_s"), t.peak_speed_m_s.has_value());
    if (t.peak_speed_m_s)
      QCOMPARE(line.value("peak_speed_m_s").toDouble(), *t.peak_speed_m_s);
    if (t.movement_time_s)
      QCOMPARE(line.value("movement_time_s").toDouble(), *t.movement_time_s);
  }
  // Each trial's target was announced before its commit (the commit runs on its own thread,
  // so the next trial's target may come before it), trial numbers never going back.
  int announced = 0;
  int latest_target_trial = 0;
  for (const QJsonObject& line : lines) {
    const QString event = line.value("event").toString();
    if (event == QStringLiteral("target")) {
      const int trial = line.value("trial").toInt();
      QVERIFY(trial >= latest_target_trial && trial <= planned_trials);
      QVERIFY(!line.value("target").toString().isEmpty());
      latest_target_trial = trial;
      ++announced;
    } else if (event == QStringLiteral("trial")) {
      QVERIFY2(line.value("trial").toInt() <= latest_target_trial,
               "a trial committed before its target was shown");
    }
  }
  QVERIFY(announced >= planned_trials);
  const db::Session s = session(id);
  QCOMPARE(s.status, db::SessionStatus::kCompleted);
  QCOMPARE(s.started_by, kOperator.describe());
  QVERIFY(s.ended_at_ms.has_value());
  // Played once: the same session again is refused.
  QProcess again;
  again.start(QStringLiteral(EGOREACH_BIN_DIR "/egoreach-play"),
              args(QStringLiteral("reaching"), id, QStringLiteral("--headless")));
  const Run second = finished(again, 120000);
  QCOMPARE(second.code, 1);
  QVERIFY2(second.err.contains(QStringLiteral("is not planned (it is completed)")),
           qPrintable(second.err));
  QCOMPARE(trials(id).size(), stored.size());
}

void TestPlaySession::a_stop_request_ends_the_session_stopped_data() {
  QTest::addColumn<int>("signal");
  QTest::newRow("SIGTERM") << SIGTERM;
  QTest::newRow("SIGINT") << SIGINT;
}

void TestPlaySession::a_stop_request_ends_the_session_stopped() {
  QFETCH(int, signal);
  stop_mid_session(QStringLiteral("--headless"), QProcessEnvironment::systemEnvironment(), signal,
                   3);
}

void TestPlaySession::the_headset_plays_a_planned_session_and_stops_on_request() {
#ifndef EGOREACH_XR_RUNTIME_MANIFEST
  QSKIP(
      "no OpenXR runtime to play on: the simulated runtime (games/simxr) is not part of this "
      "build and EGOREACH_XR_TEST_RUNTIME is not set");
#else
  stop_mid_session(QStringLiteral("--xr"), headset_environment(QStringLiteral("free")), SIGTERM, 2);
#endif
}

QProcessEnvironment TestPlaySession::headset_environment(const QString& pacing) {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
#ifdef EGOREACH_XR_RUNTIME_MANIFEST
  env.insert(QStringLiteral("XR_RUNTIME_JSON"), QStringLiteral(EGOREACH_XR_RUNTIME_MANIFEST));
#endif
  env.insert(QStringLiteral("EGOREACH_SIMXR_EYE_SIZE"), QStringLiteral("240x264"));
  env.insert(QStringLiteral("EGOREACH_SIMXR_PACING"), pacing);
  return env;
}

void TestPlaySession::a_failed_calibration_leaves_the_session_planned() {
#ifndef EGOREACH_XR_RUNTIME_MANIFEST
  QSKIP("no OpenXR runtime to play on (see the_headset_plays_a_planned_session...)");
#else
  const std::int64_t id = plan("reaching", 3, 1.0);
  QVERIFY(id > 0);
  QProcessEnvironment env = headset_environment(QStringLiteral("free"));
  env.insert(QStringLiteral("EGOREACH_SIMXR_RESTLESS"), QStringLiteral("1"));
  QProcess p;
  p.setProcessEnvironment(env);
  p.start(QStringLiteral(EGOREACH_BIN_DIR "/egoreach-play"),
          args(QStringLiteral("reaching"), id, QStringLiteral("--xr")));
  const Run r = finished(p, 180000);
  QVERIFY2(r.code == 1, qPrintable(QString::number(r.code) + ": " + r.err.right(3000)));
  // One progress line: the calibration failed, and why.
  const std::vector<QJsonObject> lines = progress_lines(r.out);
  QCOMPARE(lines.size(), std::size_t{1});
  QCOMPARE(lines[0].value("event").toString(), QStringLiteral("calibration"));
  QCOMPARE(lines[0].value("session").toInteger(), id);
  QCOMPARE(lines[0].value("status").toString(), QStringLiteral("failed"));
  QVERIFY2(lines[0].value("reason").toString().startsWith(
               QStringLiteral("calibration failed after 3 attempts: calibration, upright: not "
                              "held still")),
           qPrintable(lines[0].value("reason").toString()));
  QVERIFY2(r.err.contains(QStringLiteral("nothing was written")), qPrintable(r.err));
  QCOMPARE(session(id).status, db::SessionStatus::kPlanned);
  QVERIFY(trials(id).empty());
#endif
}

void TestPlaySession::a_stop_during_the_calibration_leaves_the_session_planned() {
#ifndef EGOREACH_XR_RUNTIME_MANIFEST
  QSKIP("no OpenXR runtime to play on (see the_headset_plays_a_planned_session...)");
#else
  const std::int64_t id = plan("reaching", 3, 1.0);
  QVERIFY(id > 0);
  // In real time, so that the calibration's 24 s are still under way when the stop comes.
  QProcess p;
  p.setProcessEnvironment(headset_environment(QStringLiteral("real")));
  p.start(QStringLiteral(EGOREACH_BIN_DIR "/egoreach-play"),
          args(QStringLiteral("reaching"), id, QStringLiteral("--xr")));
  QVERIFY(p.waitForStarted(30000));
  // The runtime's description comes just before the calibration starts.
  QString err;
  QElapsedTimer waited;
  waited.start();
  while (!err.contains(QStringLiteral("egoreach-play: OpenXR runtime")) &&
         waited.elapsed() < 60000 && p.state() == QProcess::Running) {
    p.waitForReadyRead(200);
    err += QString::fromUtf8(p.readAllStandardError());
  }
  QVERIFY2(err.contains(QStringLiteral("egoreach-play: OpenXR runtime")), qPrintable(err));
  QTest::qWait(1000);
  QVERIFY(p.state() == QProcess::Running);
  ::kill(static_cast<pid_t>(p.processId()), SIGTERM);
  Run r = finished(p, 60000);
  r.err = err + r.err;
  QVERIFY2(r.code == 3, qPrintable(QString::number(r.code) + ": " + r.err.right(3000)));
  QVERIFY2(r.err.contains(QStringLiteral("stopped on request during the calibration; nothing was "
                                         "written")),
           qPrintable(r.err));
  const std::vector<QJsonObject> lines = progress_lines(r.out);
  QCOMPARE(lines.size(), std::size_t{1});
  QCOMPARE(lines[0].value("status").toString(), QStringLiteral("failed"));
  QCOMPARE(session(id).status, db::SessionStatus::kPlanned);
  QVERIFY(trials(id).empty());
#endif
}

void TestPlaySession::stop_mid_session(const QString& mode, const QProcessEnvironment& env,
                                       int signal, int before_stop) {
  const std::int64_t id = plan("reaching", 1000, 1.0);
  QVERIFY(id > 0);
  QProcess p;
  p.setProcessEnvironment(env);
  p.start(QStringLiteral(EGOREACH_BIN_DIR "/egoreach-play"),
          args(QStringLiteral("reaching"), id, mode));
  QVERIFY(p.waitForStarted(30000));
  QString out;
  // Generous: the machine may be loaded. A few commits seen, then the stop.
  const QString trial_event = QStringLiteral("\"event\": \"trial\"");
  QElapsedTimer waited;
  waited.start();
  while (out.count(trial_event) < before_stop && waited.elapsed() < 180000 &&
         p.state() == QProcess::Running) {
    p.waitForReadyRead(1000);
    out += QString::fromUtf8(p.readAllStandardOutput());
  }
  QVERIFY2(out.count(trial_event) >= before_stop,
           qPrintable(out.right(2000) + p.readAllStandardError().right(2000)));
  QVERIFY(p.state() == QProcess::Running);
  ::kill(static_cast<pid_t>(p.processId()), signal);
  Run r = finished(p, 60000);
  r.out = out + r.out;
  QVERIFY2(r.code == 3, qPrintable(QString::number(r.code) + ": " + r.err.right(3000)));
  const std::vector<QJsonObject> lines = progress_lines(r.out);
  const std::vector<QJsonObject> committed = events(lines, "trial");
  if (mode == QStringLiteral("--xr")) {
    // The calibration's outcome first, then the session's line.
    QVERIFY(lines.size() >= 2);
    QCOMPARE(lines[0].value("event").toString(), QStringLiteral("calibration"));
    QCOMPARE(lines[0].value("session").toInteger(), id);
    QCOMPARE(lines[0].value("status").toString(), QStringLiteral("calibrated"));
    QCOMPARE(lines[0].value("attempts").toInt(), 1);
    // The simulated runtime's scripted patient is 1.70 m tall.
    QVERIFY2(std::abs(lines[0].value("stature_m").toDouble() - 1.70) < 0.03,
             qPrintable(QJsonDocument(lines[0]).toJson(QJsonDocument::Compact)));
    const QJsonObject wrist = lines[0]["grips"]["right"]["wrist_in_grip_m"].toObject();
    QVERIFY2(std::abs(wrist["x"].toDouble() - 0.025) < 0.001 &&
                 std::abs(wrist["y"].toDouble() - 0.06) < 0.001 &&
                 std::abs(wrist["z"].toDouble()) < 0.001,
             qPrintable(QJsonDocument(lines[0]).toJson(QJsonDocument::Compact)));
    QCOMPARE(lines[1].value("event").toString(), QStringLiteral("session"));
  }
  QCOMPARE(lines.back().value("event").toString(), QStringLiteral("end"));
  QCOMPARE(lines.back().value("status").toString(), QStringLiteral("stopped"));
  QCOMPARE(lines.back().value("committed").toInt(), static_cast<int>(committed.size()));
  QVERIFY2(
      r.out.contains(
          QStringLiteral("stopped on request after %1 committed trial(s)").arg(committed.size())),
      qPrintable(r.out.right(500)));
  const db::Session s = session(id);
  QCOMPARE(s.status, db::SessionStatus::kStopped);
  QVERIFY(s.ended_at_ms.has_value());
  const std::vector<db::Trial> kept = trials(id);
  QCOMPARE(kept.size(), committed.size());
  QVERIFY(static_cast<int>(kept.size()) >= before_stop && kept.size() < 1000);
  for (std::size_t i = 0; i < kept.size(); ++i)
    QCOMPARE(kept[i].record.trial_index, static_cast<int>(i));  // none lost, none half-written
  // The lease was released: nothing is left for the recovery at the next open.
  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  QVERIFY(database.ok());
  QVERIFY(!db::SessionLease::is_held(database.value(), id).value());
  QCOMPARE(session(id).status, db::SessionStatus::kStopped);
}

QTEST_GUILESS_MAIN(TestPlaySession)
#include "test_play_session.moc"
