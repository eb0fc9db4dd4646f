// egoreach-cli simulate-session and egoreach-play --headless (SPEC section 8) as real
// processes on a real database: every trial of each game committed with its metrics and
// motion as "committed trial <n>" is printed, the session completed; a game killed with
// SIGKILL mid-session keeps its committed trials and is found interrupted; unknown games and
// patients are refused (the --xr and --desktop modes: test_play_modes). Every committed trial
// carries its complete record (trials.details): targets, both hands' metrics per reach with the
// rules, the displayed hand.
#include <QtTest>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include "egoreach/db/database.h"
#include "egoreach/db/motion_format.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"
#include "played_patient.h"

using namespace egoreach;

class TestCliSimulateSession : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void each_game_commits_every_trial_data();
  void each_game_commits_every_trial();
  void killed_game_keeps_committed_trials_and_is_interrupted();
  void list_games_and_refused_sessions();

 private:
  struct Run {
    int code = -1;
    QString out, err;
  };
  static Run run(const QString& program, const QStringList& args);
  std::string db_path() const {
    return dir_.filePath(QStringLiteral("clinic.sqlite")).toStdString();
  }
  QTemporaryDir dir_;
  std::int64_t patient_ = 0;
};

TestCliSimulateSession::Run TestCliSimulateSession::run(const QString& program,
                                                        const QStringList& args) {
  QProcess p;
  p.start(QStringLiteral(EGOREACH_BIN_DIR "/") + program, args);
  Run r;
  if (!p.waitForFinished(60000))
    return r;
  r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = QString::fromUtf8(p.readAllStandardOutput());
  r.err = QString::fromUtf8(p.readAllStandardError());
  return r;
}

void TestCliSimulateSession::initTestCase() {
  QVERIFY(dir_.isValid());
  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  QVERIFY2(database.ok(), database.ok() ? "" : database.error().c_str());
  auto id = test::create_played_patient(database.value(), "S001");
  QVERIFY2(id.ok(), id.ok() ? "" : id.error().c_str());
  patient_ = id.value();
}

void TestCliSimulateSession::each_game_commits_every_trial_data() {
  QTest::addColumn<QString>("game");
  QTest::addColumn<bool>("via_play");
  QTest::newRow("reaching (cli)") << QStringLiteral("reaching") << false;
  QTest::newRow("self-touch (cli)") << QStringLiteral("self-touch") << false;
  QTest::newRow("calibration (cli)") << QStringLiteral("calibration") << false;
  QTest::newRow("reaching (egoreach-play)") << QStringLiteral("reaching") << true;
}

void TestCliSimulateSession::each_game_commits_every_trial() {
  QFETCH(QString, game);
  QFETCH(bool, via_play);
  const QString db = QString::fromStdString(db_path());
  const QString patient = QString::number(patient_);
  const Run r = via_play ? run(QStringLiteral("egoreach-play"),
                               {QStringLiteral("--game"), game, QStringLiteral("--db"), db,
                                QStringLiteral("--patient"), patient, QStringLiteral("--headless"),
                                QStringLiteral("--trials"), QStringLiteral("4"),
                                QStringLiteral("--seed"), QStringLiteral("5")})
                         : run(QStringLiteral("egoreach-cli"),
                               {QStringLiteral("simulate-session"), QStringLiteral("--db"), db,
                                QStringLiteral("--patient"), patient, QStringLiteral("--game"),
                                game, QStringLiteral("--trials"), QStringLiteral("4"),
                                QStringLiteral("--seed"), QStringLiteral("5")});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  const QStringList lines = r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
  QVERIFY(lines.size() >= 5);
  for (int n = 1; n <= 4; ++n)
    QCOMPARE(lines[n - 1], QStringLiteral("committed trial %1").arg(n));
  QVERIFY2(lines[4].startsWith(QStringLiteral("session ")), qPrintable(lines[4]));

  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  QVERIFY(database.ok());
  const db::Principal op = db::Principal::local_operator();
  auto sessions = db::SessionRepository(database.value()).list_for_patient(op, patient_);
  QVERIFY(sessions.ok());
  const db::Session* session = nullptr;
  for (const db::Session& s : sessions.value())
    if (!session || s.id > session->id)
      session = &s;
  QVERIFY(session != nullptr);
  QCOMPARE(session->game, game.toStdString());
  QCOMPARE(session->status, db::SessionStatus::kCompleted);
  QVERIFY(session->program_id.has_value());
  auto trials = db::TrialRepository(database.value()).list_for_session(op, session->id);
  QVERIFY(trials.ok());
  QCOMPARE(trials.value().size(), std::size_t{4});
  int successes = 0;
  bool displayed_differs = false;
  for (std::size_t i = 0; i < trials.value().size(); ++i) {
    const db::Trial& t = trials.value()[i];
    QCOMPARE(t.record.trial_index, static_cast<int>(i));
    QVERIFY(t.record.ended_at_ms > t.record.started_at_ms);
    // Inside the limits; the calibration's levels are clamped to them too.
    QVERIFY(t.record.gain_db >= -1.0 && t.record.gain_db <= 2.0);
    // The policy's gain for the whole session: +1 dB in the patient's first session, then
    // +1.5 dB (1 dB of change allowed from +1 dB, the fixed 1.5 dB inside the limits).
    if (game != QStringLiteral("calibration")) {
      QCOMPARE(t.record.gain_db, trials.value().front().record.gain_db);
      QVERIFY(t.record.gain_db == 1.0 || t.record.gain_db == 1.5);
    } else {
      QVERIFY(t.record.detected.has_value());
    }
    if (t.record.success) {
      ++successes;
      QVERIFY(t.record.movement_time_s && *t.record.movement_time_s > 0.0);
      QVERIFY(t.record.peak_speed_m_s && *t.record.peak_speed_m_s > 0.0);
      QVERIFY(t.record.path_length_ratio && *t.record.path_length_ratio >= 1.0);
      QVERIFY(t.record.sparc && *t.record.sparc < 0.0);
      QVERIFY(t.record.ldlj.has_value());
    }
    auto motion = db::TrialRepository(database.value()).motion(op, t.id);
    QVERIFY(motion.ok() && motion.value().has_value());
    QVERIFY(motion.value()->joint_count >= 19);
    QVERIFY(motion.value()->frame_count > 90);  // more than a second at 90 Hz
    auto frames = db::decode_motion(motion.value()->bytes);
    QVERIFY(frames.ok());
    QCOMPARE(static_cast<int>(frames.value().size()), motion.value()->frame_count);
    // The tracked skeleton is stored with the motion, under its own joint names.
    auto recording = db::decode_motion_recording(motion.value()->bytes);
    QVERIFY(recording.ok() && !recording.value().skeleton_inferred);
    QVERIFY(recording.value().skeleton.find("RightHand") != kNoJoint);
    // Compact: under 4 kB per second of 90 Hz motion (SPEC section 9).
    const double bytes_per_s =
        static_cast<double>(motion.value()->bytes.size()) / (motion.value()->frame_count / 90.0);
    QVERIFY2(bytes_per_s <= 4000.0, qPrintable(QString::number(bytes_per_s)));

    // The complete record.
    QVERIFY(t.record.details_json.has_value());
    QJsonParseError parse{};
    const QJsonObject d =
        QJsonDocument::fromJson(QByteArray::fromStdString(*t.record.details_json), &parse).object();
    QVERIFY2(parse.error == QJsonParseError::NoError, qPrintable(parse.errorString()));
    QCOMPARE(d[QStringLiteral("format")].toString(), QStringLiteral("egoreach.trial-details"));
    QCOMPARE(d[QStringLiteral("version")].toInt(), 2);
    QCOMPARE(d[QStringLiteral("gain_db")].toDouble(), t.record.gain_db);
    QCOMPARE(d[QStringLiteral("success")].toBool(), t.record.success);
    QVERIFY(d[QStringLiteral("timed_out")].isBool());
    // The calibration (the thesis task) draws its T1 dwell in [200, 300] ms (SPEC section 4).
    const double dwell = d[QStringLiteral("t1_dwell_s")].toDouble(-1.0);
    if (game == QStringLiteral("calibration"))
      QVERIFY2(dwell >= 0.2 && dwell <= 0.3, qPrintable(QString::number(dwell)));
    else
      QVERIFY(dwell >= 0.0);
    // The answer matches the detected column ("no" = the distortion was noticed).
    const QJsonValue answer = d[QStringLiteral("answer")];
    QCOMPARE(answer.isNull(), !t.record.detected.has_value());
    if (t.record.detected)
      QCOMPARE(answer.toString(),
               *t.record.detected ? QStringLiteral("no") : QStringLiteral("yes"));
    // The start (T1) and the targets after it, each with a role, a name and a position.
    const QJsonArray targets = d[QStringLiteral("targets")].toArray();
    QVERIFY(targets.size() >= 2);
    for (const QJsonValue& target : targets) {
      const QJsonObject o = target.toObject();
      QVERIFY(!o[QStringLiteral("role")].toString().isEmpty());
      QVERIFY(!o[QStringLiteral("name")].toString().isEmpty());
      const QJsonArray pos = o[QStringLiteral("position_world_m")].toArray();
      QCOMPARE(pos.size(), qsizetype{3});
      for (const QJsonValue& c : pos)
        QVERIFY(c.isDouble());
    }
    // The target column is T2's position (stored as float, so within float rounding).
    const QJsonArray t2 = targets[1].toObject()[QStringLiteral("position_world_m")].toArray();
    QVERIFY(std::abs(t2[0].toDouble() - t.record.target_pos_world_m.x) < 1e-6);
    QVERIFY(std::abs(t2[1].toDouble() - t.record.target_pos_world_m.y) < 1e-6);
    QVERIFY(std::abs(t2[2].toDouble() - t.record.target_pos_world_m.z) < 1e-6);
    // The displayed hand: one palm per time, times increasing, at most one per tracked frame.
    const QJsonObject hand = d[QStringLiteral("displayed_hand")].toObject();
    const QJsonArray times = hand[QStringLiteral("time_s")].toArray();
    QCOMPARE(hand[QStringLiteral("palm_world_m")].toArray().size(), times.size());
    QVERIFY(times.size() > 90);
    QVERIFY(times.size() <= motion.value()->frame_count);
    for (qsizetype k = 1; k < times.size(); ++k)
      QVERIFY(times[k].toDouble() > times[k - 1].toDouble());
    // Every reach: real and displayed metrics (or why not), each with its rules.
    const QJsonArray reaches = d[QStringLiteral("reaches")].toArray();
    if (t.record.success)  // one reach per activated target after the first
      QCOMPARE(reaches.size(), targets.size() - 1);
    for (const QJsonValue& rv : reaches) {
      const QJsonObject reach = rv.toObject();
      for (const char* hand_name : {"real", "displayed"}) {
        const QString key = QString::fromUtf8(hand_name);
        const QJsonValue m = reach[key];
        if (t.record.success) {
          QVERIFY2(m.isObject(), qPrintable(reach[key + QStringLiteral("_error")].toString()));
        }
        if (!m.isObject()) {
          QVERIFY(!reach[key + QStringLiteral("_error")].toString().isEmpty());
          continue;
        }
        const QJsonObject o = m.toObject();
        QVERIFY(o[QStringLiteral("movement_time_s")].toDouble() > 0.0);
        QVERIFY(o[QStringLiteral("peak_speed_m_per_s")].toDouble() > 0.0);
        QVERIFY(o[QStringLiteral("path_length_ratio")].toDouble() >= 1.0);
        QVERIFY(o[QStringLiteral("sparc")].toDouble() < 0.0);
        QVERIFY(o[QStringLiteral("speed_peaks")].toInt() >= 1);
        QVERIFY(o[QStringLiteral("offset_time_s")].toDouble() >
                o[QStringLiteral("onset_time_s")].toDouble());
        for (const char* field : {"reaction_time_s", "initial_direction_error_rad",
                                  "end_point_error_m", "trunk_displacement_m", "ldlj",
                                  "path_length_m", "dropped_samples", "longest_gap_s"}) {
          QVERIFY2(o.contains(QString::fromUtf8(field)), field);
        }
        const QJsonObject rules = o[QStringLiteral("rules")].toObject();
        const QString onset = rules[QStringLiteral("movement")]
                                  .toObject()[QStringLiteral("onset_offset_rule")]
                                  .toString();
        QVERIFY2(
            onset.contains(QStringLiteral("onset")) && onset.contains(QStringLiteral("offset")),
            qPrintable(onset));
        QVERIFY(
            rules[QStringLiteral("dropouts")].toObject()[QStringLiteral("max_gap_s")].toDouble() >
            0.0);
        const QJsonObject peaks = rules[QStringLiteral("speed_peaks")].toObject();
        QVERIFY(peaks[QStringLiteral("rule")].toString().contains(QStringLiteral("prominence")));
        QVERIFY(peaks[QStringLiteral("min_prominence_fraction")].toDouble() > 0.0);
        // The filter the positions went through before any derivative (SPEC section 4:
        // store the rule with the data).
        const QJsonObject filter = rules[QStringLiteral("filter")].toObject();
        QCOMPARE(filter[QStringLiteral("cutoff_hz")].toDouble(), 6.0);
        QVERIFY2(filter[QStringLiteral("rule")].toString().contains(QStringLiteral("Butterworth")),
                 qPrintable(filter[QStringLiteral("rule")].toString()));
        QVERIFY(rules[QStringLiteral("movement")]
                    .toObject()[QStringLiteral("min_duration_s")]
                    .toDouble() > 0.0);
        // SPARC defaults of SPEC section 4: pad level 4, cut-off 10 Hz, threshold 0.05.
        const QJsonObject sparc = rules[QStringLiteral("sparc")].toObject();
        QCOMPARE(sparc[QStringLiteral("pad_level")].toInt(), 4);
        QCOMPARE(sparc[QStringLiteral("cutoff_hz")].toDouble(), 10.0);
        QCOMPARE(sparc[QStringLiteral("amplitude_threshold")].toDouble(), 0.05);
      }
      // The reach to T2 is the one whose real-hand metrics fill the trial's columns.
      const QJsonObject real = reach[QStringLiteral("real")].toObject();
      if (reach[QStringLiteral("target")].toInt() == 1 && !real.isEmpty()) {
        QCOMPARE(real[QStringLiteral("movement_time_s")].toDouble(),
                 t.record.movement_time_s.value());
        QCOMPARE(real[QStringLiteral("peak_speed_m_per_s")].toDouble(),
                 t.record.peak_speed_m_s.value());
        QCOMPARE(real[QStringLiteral("sparc")].toDouble(), t.record.sparc.value());
      }
      const QJsonObject shown = reach[QStringLiteral("displayed")].toObject();
      if (!real.isEmpty() && !shown.isEmpty() &&
          real[QStringLiteral("path_length_m")].toDouble() !=
              shown[QStringLiteral("path_length_m")].toDouble()) {
        displayed_differs = true;
      }
    }
  }
  // The gain is never 0 dB here (+1 or +1.5 dB, or the calibration's levels), so the
  // displayed trajectory is not the real one: its metrics are computed on their own.
  QVERIFY(displayed_differs);
  // The simulated patient (affected arm) can play; success rates are checked on longer
  // sessions in tests/games/test_games_play.cpp.
  QVERIFY2(successes >= 1, qPrintable(QString::number(successes)));
}

void TestCliSimulateSession::killed_game_keeps_committed_trials_and_is_interrupted() {
  QProcess p;
  p.start(
      QStringLiteral(EGOREACH_BIN_DIR "/egoreach-play"),
      {QStringLiteral("--game"), QStringLiteral("reaching"), QStringLiteral("--db"),
       QString::fromStdString(db_path()), QStringLiteral("--patient"), QString::number(patient_),
       QStringLiteral("--headless"), QStringLiteral("--trials"), QStringLiteral("1000")});
  QVERIFY(p.waitForStarted());
  QString out;
  while (!out.contains(QStringLiteral("committed trial 3\n"))) {
    QVERIFY2(p.waitForReadyRead(30000), "egoreach-play printed no third commit");
    out += QString::fromUtf8(p.readAllStandardOutput());
  }
  p.kill();  // SIGKILL: no destructor, no cleanup
  QVERIFY(p.waitForFinished(10000));
  QCOMPARE(p.exitStatus(), QProcess::CrashExit);
  out += QString::fromUtf8(p.readAllStandardOutput());
  const int printed = static_cast<int>(out.count(QStringLiteral("committed trial")));
  QVERIFY(printed < 1000);

  // The next open finds the session's lease gone and marks it interrupted.
  auto database = db::Database::open(db::DatabaseLocation::sqlite(db_path()));
  QVERIFY(database.ok());
  QCOMPARE(database.value().recovered_sessions().size(), std::size_t{1});
  const std::int64_t id = database.value().recovered_sessions().front();
  const db::Principal op = db::Principal::local_operator();
  auto session = db::SessionRepository(database.value()).get(op, id);
  QVERIFY(session.ok());
  QCOMPARE(session.value().status, db::SessionStatus::kInterrupted);
  auto trials = db::TrialRepository(database.value()).list_for_session(op, id);
  QVERIFY(trials.ok());
  // Every trial reported committed is there, each whole: its motion decodes. More may have
  // committed between the last line read and the kill (a headless trial takes a few
  // milliseconds), never fewer.
  QVERIFY2(static_cast<int>(trials.value().size()) >= printed,
           qPrintable(QStringLiteral("%1 trials stored, %2 reported committed")
                          .arg(trials.value().size())
                          .arg(printed)));
  for (const db::Trial& t : trials.value()) {
    auto motion = db::TrialRepository(database.value()).motion(op, t.id);
    QVERIFY(motion.ok() && motion.value().has_value());
    QVERIFY(db::decode_motion(motion.value()->bytes).ok());
  }
}

void TestCliSimulateSession::list_games_and_refused_sessions() {
  Run r = run(QStringLiteral("egoreach-play"), {QStringLiteral("--list-games")});
  QCOMPARE(r.code, 0);
  QStringList names;
  for (const QString& line : r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts))
    names << line.section(QLatin1Char('\t'), 0, 0);
  QCOMPARE(names, (QStringList{QStringLiteral("calibration"), QStringLiteral("reaching"),
                               QStringLiteral("self-touch")}));
  const QString db = QString::fromStdString(db_path());
  r = run(QStringLiteral("egoreach-cli"),
          {QStringLiteral("simulate-session"), QStringLiteral("--db"), db,
           QStringLiteral("--patient"), QString::number(patient_), QStringLiteral("--game"),
           QStringLiteral("tetris"), QStringLiteral("--trials"), QStringLiteral("2")});
  QVERIFY(r.code != 0);
  QVERIFY2(r.err.contains(QStringLiteral("unknown game 'tetris'")), qPrintable(r.err));
  r = run(QStringLiteral("egoreach-cli"),
          {QStringLiteral("simulate-session"), QStringLiteral("--db"), db,
           QStringLiteral("--patient"), QStringLiteral("999"), QStringLiteral("--game"),
           QStringLiteral("reaching"), QStringLiteral("--trials"), QStringLiteral("2")});
  QVERIFY(r.code != 0);
  QVERIFY(!r.err.isEmpty());
  r = run(QStringLiteral("egoreach-cli"),
          {QStringLiteral("simulate-session"), QStringLiteral("--db"), db});
  QCOMPARE(r.code, 2);
}

QTEST_APPLESS_MAIN(TestCliSimulateSession)
#include "test_cli_simulate_session.moc"
