#include "egoreach/db/demo_clinic.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <random>

#include <glm/gtc/quaternion.hpp>

#include "egoreach/core/instruments/catalogue.h"
#include "egoreach/core/instruments/scoring.h"

#include "egoreach/db/accounts.h"
#include "egoreach/db/assessments.h"
#include "egoreach/db/calibrations.h"
#include "egoreach/db/motion_format.h"
#include "egoreach/db/patients.h"
#include "egoreach/db/programs.h"
#include "egoreach/db/questionnaires.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/staircase_runs.h"
#include "egoreach/db/trials.h"
#include "sql.h"

namespace egoreach::db {

namespace {

constexpr std::int64_t kDayMs = 24LL * 3600 * 1000;
constexpr std::uint16_t kDemoJoints = 20;

// A short synthetic reach (minimum-jerk hand path) for the first trial of each session,
// so the demo has motion to replay.
MotionBlob demo_motion(const glm::dvec3& target, double duration_s) {
  MotionEncoder encoder(kDemoJoints);
  std::vector<JointSample> joints(kDemoJoints);
  const int frames = static_cast<int>(duration_s * 90.0);
  for (int f = 0; f <= frames; ++f) {
    const double tau = static_cast<double>(f) / frames;
    const double s = 10 * std::pow(tau, 3) - 15 * std::pow(tau, 4) + 6 * std::pow(tau, 5);
    for (std::uint16_t j = 0; j < kDemoJoints; ++j) {
      joints[j].position_world_m = glm::vec3(0.0f, 0.9f + 0.04f * static_cast<float>(j), 0.0f);
      joints[j].rotation_world = glm::angleAxis(static_cast<float>(0.3 * s), glm::vec3(0, 1, 0));
    }
    joints[kDemoJoints - 1].position_world_m =
        glm::vec3(glm::dvec3(0.2, 1.0, 0.1) * (1 - s) + target * s);
    encoder.add(f / 90.0, joints);
  }
  MotionBlob blob;
  blob.joint_count = kDemoJoints;
  blob.frame_count = static_cast<int>(encoder.frame_count());
  blob.bytes = encoder.take();
  return blob;
}

// What a patient of `ability` (0 most impaired .. 1 unimpaired) answers on `in`: each item
// near its range's `ability` fraction (reversed items mirrored, as a consistent patient
// answers them), then what the instrument's credit rules leave untested removed (ARAT: a
// 3 on a subtest's first item ends the subtest), so the scorer credits it.
instruments::Answers demo_answers(const instruments::Instrument& in, double ability,
                                  std::mt19937& rng, double spread = 0.12) {
  std::normal_distribution<double> noise(0.0, spread);
  instruments::Answers out;
  for (const instruments::Item& item : in.items) {
    const double level = std::clamp(ability + noise(rng), 0.0, 1.0);
    const double value = std::round(item.min + level * (item.max - item.min));
    out[item.id] = item.reversed ? item.min + item.max - value : value;
  }
  for (const instruments::CreditRule& rule : in.credits) {
    const auto when = out.find(rule.when_item);
    if (when == out.end() || when->second != rule.value)
      continue;
    for (const std::string& credited : rule.items)
      out.erase(credited);
  }
  return out;
}

// Scores `answers` with the instrument's definition (the demo stores no invented score).
Result<std::map<std::string, double>> demo_scores(const instruments::Instrument& in,
                                                  const instruments::Answers& answers) {
  auto scored = instruments::score_answers(in, answers);
  if (!scored)
    return make_error("demonstration clinic: " + scored.error());
  std::map<std::string, double> out;
  for (const instruments::NamedScore& s : scored.value().scores)
    out[s.id] = s.value;
  return out;
}

std::string item_list(const instruments::Answers& answers) {
  std::string out;
  for (const auto& [item, value] : answers)
    out += (out.empty() ? "" : ";") + item + "=" + std::to_string(static_cast<int>(value));
  return out;
}

// A patient's questionnaires and clinical scales over the four weeks before `now`: the
// characterisation and the baseline scales first, embodiment (VEQ) and motivation (IMI)
// weekly, the scales again at mid-program and at the end, usability (SUS) and the avatar
// embodiment questionnaire (AEQ) at the end; the patient improves from `baseline`.
Status add_demo_instruments(const Database& db, const Principal& t,
                            const instruments::Catalogue& catalogue, const PatientData& patient,
                            std::int64_t patient_id, double baseline, std::int64_t now,
                            std::mt19937& rng) {
  std::uniform_int_distribution<int> experience(0, 3);
  const auto record = [&](const std::string& id, double ability, std::int64_t at_ms,
                          std::optional<instruments::Answers> given = std::nullopt) -> Status {
    auto in = catalogue.lookup(id);
    if (!in)
      return make_error(in.error());
    QuestionnaireResponseData r;
    r.patient_id = patient_id;
    r.instrument = id;
    r.instrument_version = in.value()->version;
    r.answers = given ? *given : demo_answers(*in.value(), ability, rng);
    auto scores = demo_scores(*in.value(), r.answers);
    if (!scores)
      return make_error(scores.error());
    r.scores = std::move(scores).value();
    if (auto created = QuestionnaireRepository(db).create(t, r, at_ms); !created)
      return make_error(created.error());
    return {};
  };
  // Box and Block: one row per hand, its own count (the other hand is scored in its row).
  const auto assess = [&](const std::string& id, const std::string& side, double ability,
                          std::int64_t at_ms) -> Status {
    auto in = catalogue.lookup(id);
    if (!in)
      return make_error(in.error());
    const bool per_hand = id == "box_and_block";
    // A count of 150 blocks varies less from one test to the next than a 0-2 item.
    instruments::Answers answers = demo_answers(*in.value(), ability, rng, per_hand ? 0.02 : 0.12);
    auto scores = demo_scores(*in.value(), answers);
    if (!scores)
      return make_error(scores.error());
    AssessmentData a;
    a.patient_id = patient_id;
    a.instrument = id;
    a.instrument_version = in.value()->version;
    a.side = side;
    a.score = scores.value().at(per_hand ? side : "total");
    a.items = per_hand ? item_list({{"blocks_" + side, answers.at("blocks_" + side)}})
                       : item_list(answers);
    if (auto created = AssessmentRepository(db).create(t, a, at_ms); !created)
      return make_error(created.error());
    return {};
  };

  const std::int64_t begin = now - 28 * kDayMs;
  const auto ability_at = [&](std::int64_t at_ms) {
    return std::min(0.95, baseline + 0.25 * static_cast<double>(at_ms - begin) / (28.0 * kDayMs));
  };
  const int year = 1970 + static_cast<int>(static_cast<double>(now) / (365.2425 * kDayMs));
  const instruments::Answers characterisation = {
      {"age", std::clamp(year - patient.birth_year.value_or(year - 60), 18, 110) * 1.0},
      {"sex", patient.sex == "female" ? 1.0
              : patient.sex == "male" ? 2.0
                                      : 3.0},
      {"handedness", patient.handedness == "left" ? 2.0 : 1.0},
      {"vr_experience", experience(rng) * 1.0},
      {"headset_experience", experience(rng) * 1.0}};
  if (Status s = record("characterisation", 0, begin, characterisation); !s)
    return s;
  const std::string affected = patient.affected_side;
  const std::string other = affected == "left" ? "right" : "left";
  for (const std::int64_t at : {begin, now - 14 * kDayMs, now - kDayMs}) {
    const double ability = ability_at(at);
    for (const char* scale : {"fugl_meyer_ue", "arat"}) {
      if (Status s = assess(scale, affected, ability, at); !s)
        return s;
    }
    // Blocks per minute: about 5-40 with the affected hand, 60-70 with the other.
    if (Status s = assess("box_and_block", affected, 0.03 + 0.25 * ability, at); !s)
      return s;
    if (Status s = assess("box_and_block", other, 0.43, at); !s)
      return s;
  }
  const std::int64_t end = now - kDayMs + 3600 * 1000;
  for (const std::int64_t at : {now - 21 * kDayMs, now - 14 * kDayMs, now - 7 * kDayMs, end}) {
    for (const char* questionnaire : {"veq", "imi"}) {
      if (Status s = record(questionnaire, 0.4 + 0.5 * ability_at(at), at); !s)
        return s;
    }
  }
  for (const char* questionnaire : {"sus", "aeq"}) {
    if (Status s = record(questionnaire, 0.75, end); !s)
      return s;
  }
  return {};
}

}  // namespace

Result<DemoSummary> create_demo_clinic(const Database& db, const DemoOptions& o) {
  const Principal op = Principal::local_operator();
  auto existing = PatientRepository(db).list(op);
  if (!existing)
    return make_error(existing.error());
  if (!existing.value().empty()) {
    return make_error(db.location().describe() + " already has " +
                      std::to_string(existing.value().size()) +
                      " patients: the demonstration clinic goes into an empty database");
  }
  auto catalogue = instruments::load_default_catalogue();
  if (!catalogue)
    return make_error("demonstration clinic: " + catalogue.error());
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  DemoSummary summary;
  AccountRepository accounts(db, o.password_cost);
  summary.accounts.push_back({"admin", "demo-admin-pass", "administrator"});
  summary.accounts.push_back({"therapist", "demo-therapist-pass", "therapist"});
  if (auto r = accounts.create(op, {"admin", "Demo Administrator", Role::kAdministrator,
                                    "demo-admin-pass", std::nullopt});
      !r) {
    return make_error(r.error());
  }
  if (auto r = accounts.create(op, {"therapist", "Demo Therapist", Role::kTherapist,
                                    "demo-therapist-pass", std::nullopt});
      !r) {
    return make_error(r.error());
  }
  auto therapist = accounts.authenticate("therapist", "demo-therapist-pass");
  if (!therapist)
    return make_error(therapist.error());
  const Principal& t = therapist.value();

  const std::int64_t now = detail::now_ms();
  const char* sides[] = {"left", "right"};
  const char* games[] = {"reach-targets", "fruit-picking"};
  for (int i = 0; i < o.patient_count; ++i) {
    char pseudonym[16];
    std::snprintf(pseudonym, sizeof pseudonym, "P%03d", i + 1);
    PatientData pd;
    pd.pseudonym = pseudonym;
    pd.birth_year = 1940 + static_cast<int>(unit(rng) * 40);
    pd.sex = i % 2 == 0 ? "female" : "male";
    pd.handedness = i % 5 == 4 ? "left" : "right";
    pd.affected_side = sides[i % 2];
    pd.height_m = 1.55 + 0.3 * unit(rng);
    pd.notes = "demonstration patient";
    auto pid = PatientRepository(db).create(t, pd);
    if (!pid)
      return make_error(pid.error());
    summary.patient_ids.push_back(pid.value());

    char kiosk[32];
    std::snprintf(kiosk, sizeof kiosk, "kiosk-p%03d", i + 1);
    const std::string kiosk_pass = std::string("demo-") + kiosk;
    if (auto r = accounts.create(op, {kiosk, std::string("Kiosk of ") + pseudonym,
                                      Role::kPatientKiosk, kiosk_pass, pid.value()});
        !r) {
      return make_error(r.error());
    }
    summary.accounts.push_back({kiosk, kiosk_pass, "patient_kiosk"});

    const double jnd = 3.0 + 3.0 * unit(rng);  // dB, within the thesis' range of thresholds
    const std::int64_t start =
        now - static_cast<std::int64_t>(o.sessions_per_patient + 2) * 2 * kDayMs;
    CalibrationData cal{pid.value(), 0.36 + 0.06 * unit(rng), 0.55 + 0.1 * unit(rng),
                        0.0,         *pd.height_m * 0.93,     jnd,
                        ""};
    cal.right_arm_length_m = cal.left_arm_length_m + 0.01 * noise(rng);
    if (auto r = CalibrationRepository(db).create(t, cal, start); !r)
      return make_error(r.error());

    StaircaseRunData sr;
    sr.patient_id = pid.value();
    sr.method = "updown";
    double level = 9.0;
    for (int k = 0; k < 20; ++k) {
      const bool yes = level > jnd + 0.5 * noise(rng);
      sr.steps.push_back({level, yes});
      level = std::max(0.0, level + (yes ? -0.5 : 0.5));
    }
    sr.jnd_db = jnd + 0.3 * noise(rng);
    sr.se_db = 0.4;
    if (auto r = StaircaseRunRepository(db).create(t, sr, start); !r)
      return make_error(r.error());

    ProgramData prog;
    prog.patient_id = pid.value();
    prog.name = "Upper-limb reaching, 4 weeks";
    prog.games = {games[0], games[1]};
    prog.trials_per_session = o.trials_per_session;
    prog.gain_policy = "below_jnd";
    prog.gain_db = std::round(jnd * 0.8 * 4) / 4;  // a quarter dB below 80 % of the JND
    prog.min_gain_db = 0.0;
    prog.max_gain_db = std::round(jnd * 4) / 4;
    auto program = ProgramRepository(db).create(t, prog);
    if (!program)
      return make_error(program.error());

    if (Status st = add_demo_instruments(db, t, catalogue.value(), pd, pid.value(),
                                         0.3 + 0.3 * unit(rng), now, rng);
        !st) {
      return make_error(st.error());
    }

    SessionRepository sessions(db);
    TrialRepository trials(db);
    for (int s = 0; s < o.sessions_per_patient; ++s) {
      const std::int64_t t0 = start + static_cast<std::int64_t>(s + 1) * 2 * kDayMs;
      auto running = sessions.start(t, pid.value(), program.value(), games[s % 2], t0);
      if (!running)
        return make_error(running.error());
      const double skill = 0.5 + 0.15 * s;  // patients improve over the sessions
      for (int k = 0; k < o.trials_per_session; ++k) {
        TrialRecord tr;
        tr.session_id = running.value().id;
        tr.trial_index = k;
        tr.started_at_ms = t0 + k * 8000;
        const double mt = std::max(0.6, 2.2 - skill + 0.2 * noise(rng));
        tr.ended_at_ms = tr.started_at_ms + static_cast<std::int64_t>(mt * 1000);
        tr.target_pos_world_m = {0.1 * noise(rng), 1.1 + 0.1 * noise(rng), 0.35 + 0.05 * unit(rng)};
        tr.gain_db = prog.gain_db;
        tr.success = unit(rng) < skill + 0.2;
        tr.movement_time_s = mt;
        tr.peak_speed_m_s = std::max(0.1, 0.35 + 0.3 * skill + 0.05 * noise(rng));
        tr.path_length_ratio = 1.0 + std::abs(0.3 - 0.2 * skill + 0.05 * noise(rng));
        tr.sparc = -1.6 - 0.8 * (1 - skill) + 0.1 * noise(rng);
        tr.ldlj = -6.0 - 2.0 * (1 - skill) + 0.3 * noise(rng);
        std::optional<MotionBlob> motion;
        if (k == 0)
          motion = demo_motion(tr.target_pos_world_m, mt);
        auto committed = trials.commit(t, tr, motion);
        if (!committed)
          return make_error(committed.error());
        ++summary.trials;
      }
      if (Status st = sessions.finish(t, running.value(), SessionStatus::kCompleted,
                                      t0 + o.trials_per_session * 8000);
          !st) {
        return make_error(st.error());
      }
      ++summary.sessions;
    }
  }
  return summary;
}

}  // namespace egoreach::db
