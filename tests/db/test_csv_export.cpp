// CSV export: parsed back by an independent RFC 4180 reader, every value equals what was
// stored; quoting survives commas, quotes and line breaks; pseudonymised by default.
#include <QtTest>

#include "db_test_support.h"
#include "egoreach/db/assessments.h"
#include "egoreach/db/csv_export.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/questionnaires.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/staircase_runs.h"
#include "egoreach/db/trials.h"

using namespace egoreach;
using namespace egoreach::db;
using namespace egoreach::db::testing;

class TestCsvExport : public QObject {
  Q_OBJECT
 private slots:
  void field_quoting_follows_rfc4180();
  void export_round_trips_through_a_parser();
  void kiosk_cannot_export();
};

namespace {

using Rows = std::vector<std::vector<std::string>>;

// A reader written from RFC 4180 section 2, independent of the writer.
Rows parse_csv(const std::string& text) {
  Rows rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, field_started = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"' && !field_started) {
      quoted = field_started = true;
    } else if (c == ',') {
      row.push_back(field);
      field.clear();
      field_started = false;
    } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
      row.push_back(field);
      rows.push_back(row);
      row.clear();
      field.clear();
      field_started = false;
      ++i;
    } else {
      field += c;
      field_started = true;
    }
  }
  if (!row.empty() || !field.empty()) {
    row.push_back(field);
    rows.push_back(row);
  }
  return rows;
}

std::map<std::string, std::string> as_map(const Rows& rows, std::size_t r) {
  std::map<std::string, std::string> m;
  for (std::size_t c = 0; c < rows[0].size(); ++c)
    m[rows[0][c]] = rows[r].at(c);
  return m;
}

}  // namespace

void TestCsvExport::field_quoting_follows_rfc4180() {
  QCOMPARE(csv_field("plain"), std::string("plain"));
  QCOMPARE(csv_field("a,b"), std::string("\"a,b\""));
  QCOMPARE(csv_field("say \"hi\""), std::string("\"say \"\"hi\"\"\""));
  QCOMPARE(csv_field("two\nlines"), std::string("\"two\nlines\""));
  QCOMPARE(csv_field(""), std::string(""));
}

void TestCsvExport::export_round_trips_through_a_parser() {
  ScratchDatabase scratch(Backend::kSqlite);
  auto opened = Database::open(scratch.location());
  QVERIFY(opened.ok());
  const Database& db = opened.value();
  PatientData pd;
  pd.pseudonym = "Doe, \"J\"\nsecond line";
  pd.full_name = "Jane Doe";
  const std::int64_t p = PatientRepository(db).create(therapist(), pd).value();
  SessionRepository sessions(db);
  auto s = sessions.start(therapist(), p, std::nullopt, "reach, targets", 1'700'000'000'000);
  QVERIFY(s.ok());
  TrialRecord t;
  t.session_id = s.value().id;
  t.trial_index = 0;
  t.started_at_ms = 1'700'000'001'000;
  t.ended_at_ms = 1'700'000'002'500;
  t.target_pos_world_m = {0.1, 1.25, -0.3};
  t.gain_db = 2.75;
  t.success = true;
  t.movement_time_s = 1.5;
  t.peak_speed_m_s = 0.8125;
  t.sparc = -1.625;
  // JSON is full of commas and quotes; this one also ends with a line break.
  const std::string details = R"({"rule": "speed >= 5%, \"onset\"", "xs": [1, 2]})"
                              "\n";
  t.details_json = details;
  QVERIFY(TrialRepository(db).commit(therapist(), t).ok());
  t.details_json.reset();
  t.trial_index = 1;
  t.success = false;
  t.peak_speed_m_s.reset();
  t.detected = true;
  QVERIFY(TrialRepository(db).commit(therapist(), t).ok());
  QVERIFY(
      sessions.finish(therapist(), s.value(), SessionStatus::kCompleted, 1'700'000'100'000).ok());
  QuestionnaireResponseData q;
  q.patient_id = p;
  q.instrument = "sus";
  q.instrument_version = "1.0";
  // SUS: odd items 5 (4 each), even 1, 1, 4, 5, 5 (4, 4, 1, 0, 0): 2.5 x 29 = 72.5.
  const int sus[] = {5, 1, 5, 1, 5, 4, 5, 5, 5, 5};
  for (int i = 0; i < 10; ++i)
    q.answers["q" + std::to_string(i + 1)] = sus[i];
  q.scores = {{"total", 72.5}};
  QVERIFY(QuestionnaireRepository(db).create(therapist(), q).ok());
  QVERIFY(AssessmentRepository(db)
              .create(therapist(), {p, "box_and_block", "right", 31, "blocks_right=31", "1.0"})
              .ok());
  StaircaseRunData sr;
  sr.patient_id = p;
  sr.jnd_db = 4.25;
  QVERIFY(StaircaseRunRepository(db).create(therapist(), sr).ok());

  auto csv = export_patient_csv(db, therapist(), p);
  QVERIFY2(csv.ok(), csv.ok() ? "" : csv.error().c_str());
  const Rows sess = parse_csv(csv.value().sessions);
  QCOMPARE(sess.size(), std::size_t{2});
  auto s0 = as_map(sess, 1);
  QCOMPARE(s0["pseudonym"], pd.pseudonym);
  QCOMPARE(s0["game"], std::string("reach, targets"));
  QCOMPARE(s0["status"], std::string("completed"));
  // 1,700,000,000,000 ms after the epoch is 2023-11-14 22:13:20 UTC.
  QCOMPARE(s0["started_at"], std::string("2023-11-14T22:13:20.000Z"));
  QCOMPARE(s0.count("full_name"), std::size_t{0});  // pseudonymised by default
  QVERIFY(csv.value().sessions.find("Jane") == std::string::npos);

  const Rows trials = parse_csv(csv.value().trials);
  QCOMPARE(trials.size(), std::size_t{3});
  for (const auto& row : trials)
    QCOMPARE(row.size(), trials[0].size());
  auto t0 = as_map(trials, 1), t1 = as_map(trials, 2);
  QCOMPARE(std::stod(t0["gain_db"]), 2.75);
  QCOMPARE(std::stod(t0["target_y_m"]), 1.25);
  QCOMPARE(std::stod(t0["peak_speed_m_s"]), 0.8125);
  QCOMPARE(std::stod(t0["sparc"]), -1.625);
  QCOMPARE(t0["success"], std::string("1"));
  QCOMPARE(t0["detected"], std::string(""));
  QCOMPARE(t1["success"], std::string("0"));
  QCOMPARE(t1["peak_speed_m_s"], std::string(""));
  QCOMPARE(t1["detected"], std::string("1"));
  QCOMPARE(t1["ldlj"], std::string(""));
  QCOMPARE(t0["details"], details);  // the exact JSON text back through the CSV parser
  QCOMPARE(t1["details"], std::string(""));

  const Rows scores = parse_csv(csv.value().scores);
  QCOMPARE(scores.size(), std::size_t{4});
  std::map<std::string, std::map<std::string, std::string>> by_kind;
  for (std::size_t r = 1; r < scores.size(); ++r)
    by_kind[scores[r][1]] = as_map(scores, r);
  QCOMPARE(std::stod(by_kind["questionnaire"]["score"]), 72.5);
  QCOMPARE(by_kind["clinical_assessment"]["unit"], std::string("blocks/min"));
  QCOMPARE(std::stod(by_kind["jnd"]["score"]), 4.25);
  QCOMPARE(by_kind["jnd"]["unit"], std::string("dB"));
  QCOMPARE(by_kind["jnd"]["scale"], std::string("jnd"));
  // A JND the answers only bound says so in its scale: the score is a bound.
  sr.jnd_db = 9.0;
  sr.jnd_censoring = calibration::Censoring::above;
  QVERIFY(StaircaseRunRepository(db).create(therapist(), sr).ok());
  const Rows with_bound = parse_csv(export_patient_csv(db, therapist(), p).value().scores);
  QCOMPARE(with_bound.size(), std::size_t{5});
  auto bound = as_map(with_bound, 4);
  QCOMPARE(bound["scale"], std::string("jnd_censored_above"));
  QCOMPARE(std::stod(bound["score"]), 9.0);

  auto identified = export_patient_csv(db, therapist(), p, true);
  QVERIFY(identified.ok());
  QCOMPARE(as_map(parse_csv(identified.value().trials), 1)["full_name"], std::string("Jane Doe"));

  // A cosine program's session carries its distortion; the measured body is a score of
  // kind body; an archived patient is still exported.
  ProgramData cosine;
  cosine.patient_id = p;
  cosine.name = "cosine";
  cosine.games = {"reaching"};
  cosine.distortion = "cosine";
  cosine.strength = 0.0625;
  cosine.action_range_m = 0.375;
  const std::int64_t prog = ProgramRepository(db).create(therapist(), cosine).value();
  auto s2 = sessions.start(therapist(), p, prog, "reaching", 1'700'000'200'000);
  QVERIFY2(s2.ok(), s2.ok() ? "" : s2.error().c_str());
  QVERIFY(
      sessions.finish(therapist(), s2.value(), SessionStatus::kCompleted, 1'700'000'300'000).ok());
  PatientData measured = pd;
  measured.height_m = 1.64;
  measured.body_source = "tape";
  measured.shoulder_width_m = 0.375;
  measured.upper_arm_m = 0.3125;
  measured.forearm_m = 0.25;
  QVERIFY(PatientRepository(db).update(therapist(), p, measured).ok());
  QVERIFY(PatientRepository(db).set_archived(therapist(), p, true).ok());
  auto archived = export_patient_csv(db, therapist(), p);
  QVERIFY2(archived.ok(), archived.ok() ? "" : archived.error().c_str());
  const Rows shaped = parse_csv(archived.value().sessions);
  QCOMPARE(shaped.size(), std::size_t{3});
  auto first = as_map(shaped, 1), second = as_map(shaped, 2);
  QCOMPARE(first["distortion"], std::string(""));  // no program
  QCOMPARE(second["distortion"], std::string("cosine"));
  QCOMPARE(std::stod(second["strength"]), 0.0625);
  QCOMPARE(std::stod(second["action_range_m"]), 0.375);
  const Rows body_scores = parse_csv(archived.value().scores);
  std::map<std::string, std::map<std::string, std::string>> body;
  for (std::size_t r = 1; r < body_scores.size(); ++r) {
    auto row = as_map(body_scores, r);
    if (row["kind"] == "body")
      body[row["scale"]] = row;
  }
  QCOMPARE(body.size(), std::size_t{4});
  QCOMPARE(std::stod(body["stature"]["score"]), 1.64);
  QCOMPARE(std::stod(body["shoulder_width"]["score"]), 0.375);
  QCOMPARE(std::stod(body["upper_arm"]["score"]), 0.3125);
  QCOMPARE(std::stod(body["forearm"]["score"]), 0.25);
  QCOMPARE(body["forearm"]["unit"], std::string("m"));
  QCOMPARE(body["forearm"]["instrument"], std::string("tape"));
}

void TestCsvExport::kiosk_cannot_export() {
  ScratchDatabase scratch(Backend::kSqlite);
  auto db = Database::open(scratch.location());
  QVERIFY(db.ok());
  const std::int64_t p =
      PatientRepository(db.value()).create(therapist(), patient_named("K")).value();
  auto r = export_patient_csv(db.value(), kiosk(p), p);
  QVERIFY(!r.ok());
  QVERIFY(r.error().find("permission denied") != std::string::npos);
  QVERIFY(!export_patient_csv(db.value(), therapist(), p + 1).ok());
}

QTEST_GUILESS_MAIN(TestCsvExport)
#include "test_csv_export.moc"
