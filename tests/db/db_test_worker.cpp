// Helper process of the crash-safety and two-process tests. Modes:
//   crash-writer DB PATIENT        start a session, then record trials (30 frames of 20
//                                  joints each) forever through the background writer,
//                                  printing "session S" then "committed trial N" (flushed)
//                                  after each commit; the test kills it with SIGKILL.
//   game DB PATIENT SECONDS        commit trials for SECONDS (and at least kMinimumRounds),
//                                  print "done trials N".
//   dashboard DB PATIENT SECONDS   read the patient list and progress and change the
//                                  patient's notes every fifth read, for SECONDS (and at
//                                  least kMinimumRounds reads), print "done reads R writes W".
//   claim DB FIRST LAST GO         once the file GO exists, claim the planned sessions FIRST
//                                  to LAST in order, printing "claimed N" (then finishing it
//                                  as completed) or "refused N <message>" for each.
// Any error: "error <message>" on stdout and exit status 1.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "egoreach/db/patients.h"
#include "egoreach/db/recording_writer.h"
#include "egoreach/db/sessions.h"
#include "egoreach/db/trials.h"

using namespace egoreach;
using namespace egoreach::db;

namespace {

// The work each side does however slow the machine: the test checks both made progress
// while the other ran, and a loaded CI machine may give a side only a few rounds per second.
constexpr int kMinimumRounds = 25;

int fail(const std::string& message) {
  std::printf("error %s\n", message.c_str());
  std::fflush(stdout);
  return 1;
}

TrialRecord make_trial(std::int64_t session, int index) {
  TrialRecord t;
  t.session_id = session;
  t.trial_index = index;
  t.started_at_ms = 1000LL * index;
  t.ended_at_ms = 1000LL * index + 700;
  t.target_pos_world_m = {0.1, 1.2, 0.4};
  t.gain_db = 1.5;
  t.success = index % 3 != 0;
  t.movement_time_s = 0.7;
  t.peak_speed_m_s = 0.8;
  return t;
}

int crash_writer(const std::string& path, std::int64_t patient) {
  const Principal who = Principal::local_operator();
  auto db = Database::open(DatabaseLocation::sqlite(path));
  if (!db)
    return fail(db.error());
  auto session = SessionRepository(db.value()).start(who, patient, std::nullopt, "crash-test");
  if (!session)
    return fail(session.error());
  std::printf("session %lld\n", static_cast<long long>(session.value().id));
  std::fflush(stdout);
  auto writer = RecordingWriter::start(db.value().location(), who, {20, 900});
  if (!writer)
    return fail(writer.error());
  std::vector<JointSample> joints(20);
  for (int n = 0;; ++n) {
    for (int f = 0; f < 30; ++f) {
      joints[0].position_world_m = {static_cast<float>(n), static_cast<float>(f), 0.0f};
      writer.value()->push_frame(n + f / 90.0, joints);
    }
    const Result<std::int64_t> committed =
        writer.value()->end_trial(make_trial(session.value().id, n)).get();
    if (!committed)
      return fail(committed.error());
    std::printf("committed trial %d\n", n);
    std::fflush(stdout);
  }
}

int game(const std::string& path, std::int64_t patient, double seconds) {
  const Principal who = Principal::local_operator();
  auto db = Database::open(DatabaseLocation::sqlite(path));
  if (!db)
    return fail(db.error());
  SessionRepository sessions(db.value());
  auto session = sessions.start(who, patient, std::nullopt, "two-process-test");
  if (!session)
    return fail(session.error());
  TrialRepository trials(db.value());
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int n = 0;
  while (std::chrono::steady_clock::now() < end || n < kMinimumRounds) {
    auto id = trials.commit(who, make_trial(session.value().id, n));
    if (!id)
      return fail(id.error());
    ++n;
  }
  if (Status s = sessions.finish(who, session.value(), SessionStatus::kCompleted); !s) {
    return fail(s.error());
  }
  std::printf("done trials %d\n", n);
  return 0;
}

int dashboard(const std::string& path, std::int64_t patient, double seconds) {
  const Principal who = Principal::local_operator();
  auto db = Database::open(DatabaseLocation::sqlite(path));
  if (!db)
    return fail(db.error());
  PatientRepository patients(db.value());
  TrialRepository trials(db.value());
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int reads = 0, writes = 0;
  while (std::chrono::steady_clock::now() < end || reads < kMinimumRounds) {
    auto list = patients.list(who);
    if (!list)
      return fail(list.error());
    auto progress = trials.progress(who, patient);
    if (!progress)
      return fail(progress.error());
    ++reads;
    if (reads % 5 == 0) {
      auto p = patients.get(who, patient);
      if (!p)
        return fail(p.error());
      PatientData d = p.value().data;
      d.notes = "dashboard write " + std::to_string(writes + 1);
      if (Status s = patients.update(who, patient, d); !s)
        return fail(s.error());
      ++writes;
    }
  }
  std::printf("done reads %d writes %d\n", reads, writes);
  return 0;
}

int claim(const std::string& path, std::int64_t first, std::int64_t last, const std::string& go) {
  const Principal who = Principal::local_operator();
  auto db = Database::open(DatabaseLocation::sqlite(path));
  if (!db)
    return fail(db.error());
  SessionRepository sessions(db.value());
  while (!std::filesystem::exists(go))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  for (std::int64_t id = first; id <= last; ++id) {
    auto running = sessions.claim(who, id);
    if (!running) {
      std::printf("refused %lld %s\n", static_cast<long long>(id), running.error().c_str());
      continue;
    }
    std::printf("claimed %lld\n", static_cast<long long>(id));
    if (Status s = sessions.finish(who, running.value(), SessionStatus::kCompleted); !s)
      return fail(s.error());
  }
  std::fflush(stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4)
    return fail("usage: db_test_worker MODE DB PATIENT [SECONDS]");
  const std::string mode = argv[1];
  const std::string path = argv[2];
  if (mode == "claim") {
    if (argc < 6)
      return fail("usage: db_test_worker claim DB FIRST LAST GO");
    return claim(path, std::atoll(argv[3]), std::atoll(argv[4]), argv[5]);
  }
  const std::int64_t patient = std::atoll(argv[3]);
  if (mode == "crash-writer")
    return crash_writer(path, patient);
  if (argc < 5)
    return fail("mode " + mode + " needs SECONDS");
  const double seconds = std::atof(argv[4]);
  if (mode == "game")
    return game(path, patient, seconds);
  if (mode == "dashboard")
    return dashboard(path, patient, seconds);
  return fail("unknown mode " + mode);
}
