// A seeded mutation fuzzer over the text readers of user files: BVH (parse_bvh), both body
// calibration formats (parse_body_calibration) and the trajectory CSV of `metrics`
// (parse_trajectory_csv). Inputs are the real files of ../shared/mocap (when present) and
// small valid samples written here, mutated by bit flips, byte insertions and deletions,
// numbers replaced by extreme values (1e308, -0, nan, inf, huge integers), truncation, and
// line duplication, deletion and swaps. Every input must either parse into finite values
// within the readers' bounds, or give an error that starts with the file and line and
// quotes at most a short printable excerpt; no crash, no hang (CTest's timeout), and the
// memory a parse allocates stays within a fixed multiple of the input's size (counted by
// the replaced global operator new below). Fixed seed; the time budget is about 60 s in all
// (EGOREACH_FUZZ_SECONDS overrides it); the cases run are reported.
#include <QtTest>

#include <malloc.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "../support/mocap_fixtures.h"
#include "egoreach/core/body/body_calibration.h"
#include "egoreach/core/io/input_bounds.h"
#include "egoreach/core/metrics/trajectory_csv.h"
#include "egoreach/core/motion/bvh.h"

// Every allocation of this test executable is counted, so a parse's peak can be measured.
namespace {
std::atomic<long long> g_allocated{0};
std::atomic<long long> g_peak{0};

void* counted(void* p) {
  if (p == nullptr)
    throw std::bad_alloc();
  const long long now = g_allocated.fetch_add(static_cast<long long>(malloc_usable_size(p))) +
                        static_cast<long long>(malloc_usable_size(p));
  long long peak = g_peak.load();
  while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {
  }
  return p;
}
void uncounted(void* p) noexcept {
  if (p != nullptr) {
    g_allocated.fetch_sub(static_cast<long long>(malloc_usable_size(p)));
    std::free(p);
  }
}
}  // namespace

void* operator new(std::size_t n) {
  return counted(std::malloc(n == 0 ? 1 : n));
}
void* operator new[](std::size_t n) {
  return counted(std::malloc(n == 0 ? 1 : n));
}
void* operator new(std::size_t n, std::align_val_t a) {
  return counted(std::aligned_alloc(static_cast<std::size_t>(a),
                                    (n + static_cast<std::size_t>(a) - 1) /
                                        static_cast<std::size_t>(a) * static_cast<std::size_t>(a)));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return operator new(n, a);
}
void operator delete(void* p) noexcept {
  uncounted(p);
}
void operator delete[](void* p) noexcept {
  uncounted(p);
}
void operator delete(void* p, std::size_t) noexcept {
  uncounted(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  uncounted(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  uncounted(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  uncounted(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  uncounted(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  uncounted(p);
}

using namespace egoreach;
using namespace egoreach::test;

class TestInputFuzz : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void bvh_reader();
  void calibration_reader();
  void trajectory_reader();
  void cleanupTestCase();

 private:
  struct Sample {
    std::string name;
    std::string text;
  };
  // Runs mutated samples through `parse` (which checks a success) until `seconds` pass.
  template <typename Check>
  void fuzz(const char* reader, const std::vector<Sample>& samples, double seconds,
            const char* source, Check check);

  std::vector<Sample> bvh_, calibration_, trajectory_;
  std::mt19937_64 random_{0x5eed2024};
  double budget_s_ = 60.0;
  long long total_cases_ = 0;
};

namespace {

// A whole file of the fixtures, or empty.
std::string read_fixture(const char* file) {
  QFile f(QString::fromStdString(mocap_path(file)));
  if (!f.open(QIODevice::ReadOnly))
    return {};
  return f.readAll().toStdString();
}

const char* const kExtremes[] = {"1e308",
                                 "-1e308",
                                 "1.7976931348623157e308",
                                 "-0",
                                 "0",
                                 "nan",
                                 "-nan",
                                 "NaN",
                                 "inf",
                                 "-inf",
                                 "Infinity",
                                 "1e-320",
                                 "4.9e-324",
                                 "99999999999999999999",
                                 "2147483647",
                                 "2147483648",
                                 "-2147483648",
                                 "4294967296",
                                 "9223372036854775808",
                                 "1e5",
                                 "100001",
                                 "1000.0001",
                                 "-1000.0001",
                                 "0x1p3",
                                 "1e",
                                 "",
                                 "+",
                                 "--1",
                                 "1e400",
                                 "0.00009",
                                 "10.0001",
                                 "1e6",
                                 "1000001",
                                 "1e10",
                                 "1.0000001e10",
                                 "1e-5",
                                 "3.0000001",
                                 "0.5e"};

bool is_number_char(char c) {
  return (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-';
}

// One random mutation of `text`.
void mutate(std::string& text, std::mt19937_64& random) {
  auto position = [&](std::size_t size) {
    return size == 0 ? std::size_t{0} : static_cast<std::size_t>(random() % size);
  };
  auto line_bounds = [&](std::size_t at, std::size_t& begin, std::size_t& end) {
    begin = text.rfind('\n', at == 0 ? 0 : at - 1);
    begin = begin == std::string::npos || at == 0 ? 0 : begin + 1;
    end = text.find('\n', at);
    end = end == std::string::npos ? text.size() : end + 1;
  };
  static const char kSpecials[] = "\n\r\t\0 ,{}-.e+0123456789";
  switch (random() % 10) {
    case 0:
      if (!text.empty())
        text[position(text.size())] ^= static_cast<char>(1u << (random() % 8));
      break;
    case 1:
      text.insert(position(text.size() + 1), 1,
                  random() % 2 ? static_cast<char>(random() % 256)
                               : kSpecials[random() % (sizeof(kSpecials) - 1)]);
      break;
    case 2:
      if (!text.empty()) {
        const std::size_t at = position(text.size());
        text.erase(at, 1 + random() % (random() % 4 == 0 ? 200 : 3));
      }
      break;
    case 3:
    case 4: {
      // A number replaced by an extreme value.
      if (text.empty())
        break;
      std::size_t at = position(text.size());
      for (int tries = 0; tries < 64 && !is_number_char(text[at]); ++tries)
        at = position(text.size());
      if (!is_number_char(text[at]))
        break;
      std::size_t begin = at, end = at;
      while (begin > 0 && is_number_char(text[begin - 1]))
        --begin;
      while (end < text.size() && is_number_char(text[end]))
        ++end;
      text.replace(begin, end - begin, kExtremes[random() % std::size(kExtremes)]);
      break;
    }
    case 5:
      text.resize(position(text.size() + 1));
      break;
    case 6: {
      // A line repeated, sometimes many times (frame, joint and sample counts).
      std::size_t begin = 0, end = 0;
      line_bounds(position(text.size()), begin, end);
      const std::string line = text.substr(begin, end - begin);
      const int copies = random() % 8 == 0 ? 1 + static_cast<int>(random() % 2000) : 1;
      std::string repeated;
      for (int i = 0; i < copies && repeated.size() < (1u << 20); ++i)
        repeated += line;
      text.insert(end, repeated);
      break;
    }
    case 7: {
      std::size_t begin = 0, end = 0;
      line_bounds(position(text.size()), begin, end);
      text.erase(begin, end - begin);
      break;
    }
    case 8: {
      std::size_t a0 = 0, a1 = 0, b0 = 0, b1 = 0;
      line_bounds(position(text.size()), a0, a1);
      const std::string first = text.substr(a0, a1 - a0);
      text.erase(a0, a1 - a0);
      line_bounds(position(text.size()), b0, b1);
      text.insert(b0, first);
      break;
    }
    case 9:
      // A long run without a line break (rarely past the BVH line limit).
      text.insert(position(text.size() + 1),
                  std::string(random() % 16 == 0 ? (1u << 20) + 1 : random() % 5000,
                              random() % 2 ? '7' : ' '));
      break;
  }
}

// An error must name the file and line first (the size limit, a property of the whole
// file, names the file) and quote only printable ASCII, briefly.
bool well_formed_error(const std::string& message, const std::string& source) {
  static const std::regex line_prefix("^[^:]+:[0-9]+: .+");
  static const std::regex size_limit("^[^:]+: larger than [0-9]+ [KM]iB \\(the limit for .+\\)$");
  if (message.rfind(source + ":", 0) != 0 ||
      !(std::regex_match(message, line_prefix) || std::regex_match(message, size_limit)))
    return false;
  if (message.size() > source.size() + 400)
    return false;
  return std::all_of(message.begin(), message.end(), [](char c) { return c >= 0x20 && c <= 0x7e; });
}

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool within_coordinates(const glm::vec3& v_m) {
  return finite(v_m) && std::abs(v_m.x) <= kMaxInputCoordinateM * (1 + 1e-6) &&
         std::abs(v_m.y) <= kMaxInputCoordinateM * (1 + 1e-6) &&
         std::abs(v_m.z) <= kMaxInputCoordinateM * (1 + 1e-6);
}

// A BVH that parsed: consistent, within every bound, finite as poses, and written and read
// back to the same values.
QString check_bvh(const BvhMotion& m, bool round_trip) {
  if (Status s = check_bvh_motion(m); !s.ok())
    return QString::fromStdString(s.error());
  if (m.skeleton.joint_count() > kBvhMaxJoints || m.frame_count > kBvhMaxFrames ||
      m.values.size() > kBvhMaxValues)
    return "a count beyond its bound";
  if (!(m.frame_time_s >= kBvhMinFrameTimeS && m.frame_time_s <= kBvhMaxFrameTimeS))
    return QString("frame time %1").arg(m.frame_time_s);
  for (JointIndex j = 0; j < m.skeleton.joint_count(); ++j) {
    if (!within_coordinates(m.skeleton.rest_offset_m(j)))
      return "an offset beyond 1 km";
    if (const auto end = m.skeleton.end_site_m(j); end && !within_coordinates(*end))
      return "an end site beyond 1 km";
  }
  for (int f = 0; f < m.frame_count; ++f) {
    const auto values = m.frame_values(f);
    for (JointIndex j = 0; j < m.skeleton.joint_count(); ++j) {
      for (std::size_t c = 0; c < m.channels[j].size(); ++c) {
        const double v = values[m.first_channel[j] + static_cast<int>(c)];
        const bool ok = is_rotation_channel(m.channels[j][c])
                            ? std::abs(v) <= kBvhMaxRotationDeg
                            : std::abs(v) * m.file_unit_to_m <= kMaxInputCoordinateM;
        if (!ok || !std::isfinite(v))
          return QString("frame %1 value %2").arg(f).arg(v);
      }
    }
  }
  Pose pose = make_rest_pose(m.skeleton);
  for (int f = 0; f < m.frame_count; f += std::max(1, m.frame_count / 4)) {
    m.pose_at(f, pose);
    for (JointIndex j = 0; j < m.skeleton.joint_count(); ++j) {
      const glm::quat q = pose.local_rotations[j];
      if (!finite(pose.local_translations_m[j]) || !std::isfinite(q.w) || !std::isfinite(q.x) ||
          !std::isfinite(q.y) || !std::isfinite(q.z))
        return QString("frame %1: a non-finite pose").arg(f);
    }
  }
  if (round_trip) {
    auto back = parse_bvh(format_bvh(m), "round-trip.bvh");
    if (!back.ok())
      return QString::fromStdString("written and read back: " + back.error());
    if (back.value().values != m.values || back.value().file_unit_to_m != m.file_unit_to_m ||
        back.value().frame_time_s != m.frame_time_s)
      return "written and read back to other values";
  }
  return {};
}

QString check_calibration(const BodyCalibration& c) {
  for (int i = 0; i < kLandmarkCount; ++i) {
    if (landmarks()[i].kind == LandmarkKind::kLimbRadius) {
      if (!(c.radii_m[i] >= kBodyCalibrationMinRadiusM * (1 - 1e-6) &&
            c.radii_m[i] <= kBodyCalibrationMaxRadiusM * (1 + 1e-6)))
        return QString("radius %1").arg(c.radii_m[i]);
    } else if (!within_coordinates(c.positions_m[i])) {
      return QString("landmark %1 beyond 1 km").arg(i);
    }
  }
  if (c.hips_position_m && !within_coordinates(*c.hips_position_m))
    return "hips beyond 1 km";
  return {};
}

QString check_trajectory(const metrics::Trajectory& t) {
  if (static_cast<int>(t.size()) > metrics::kTrajectoryCsvMaxSamples)
    return "too many samples";
  for (const metrics::TrajectorySample& s : t) {
    if (!std::isnan(s.time_s) && !(std::abs(s.time_s) <= metrics::kTrajectoryMaxAbsTimeS))
      return QString("time %1").arg(s.time_s);
    for (int a = 0; a < 3; ++a) {
      const double v = s.position_m[a];
      if (!std::isnan(v) && !(std::abs(v) <= kMaxInputCoordinateM))
        return QString("position %1").arg(v);
    }
  }
  return {};
}

// Small valid files of each kind (and the layouts the fixtures do not have).
const char* const kSmallBvhCentimetres =
    "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 90 0\n\tCHANNELS 6 Xposition Yposition Zposition "
    "Zrotation Xrotation Yrotation\n\tJOINT Spine\n\t{\n\t\tOFFSET 0 10 0\n\t\tCHANNELS 3 "
    "Zrotation Xrotation Yrotation\n\t\tJOINT RightArm\n\t\t{\n\t\t\tOFFSET -15 30 0\n\t\t\t"
    "CHANNELS 3 Zrotation Xrotation Yrotation\n\t\t\tEnd Site\n\t\t\t{\n\t\t\t\tOFFSET -30 0 "
    "0\n\t\t\t}\n\t\t}\n\t}\n}\nMOTION\nFrames: 3\nFrame Time: 0.0111111\n"
    "0 90 0 0 0 0 1 2 3 10 -20 30\n0.5 90.2 -0.1 1 0 0 1.5 2 3 12 -21 33\n"
    "1 90.4 -0.2 2 0 0 2 2 3 14 -22 36\n";
const char* const kSmallBvhMetres =
    "HIERARCHY\nROOT root\n{\n  OFFSET 0 0.9 0\n  CHANNELS 3 Xposition Zposition Yrotation\n"
    "  JOINT child\n  {\n    OFFSET 0 0.3 0\n    CHANNELS 4 Yposition Xrotation Zrotation "
    "Xposition\n    JOINT leaf\n    {\n      OFFSET 0.2 0 0\n      CHANNELS 0\n      End Site\n"
    "      {\n        OFFSET 0.1 0 0\n      }\n    }\n  }\n}\nMOTION\nFrames: 2\n"
    "Frame Time: 0.5\n0.1 -0.2 45 0.3 10 20 0.01\n0.2 -0.3 -45 0.31 11 21 0.02\n";
const char* const kNoChannelBvh =
    "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 0\n}\nMOTION\nFrames: 4\nFrame Time: 1\n";

std::string world_calibration(bool with_hips) {
  std::string text;
  for (int i = 0; i < kLandmarkCount; ++i) {
    text += landmarks()[i].kind == LandmarkKind::kLimbRadius
                ? "0.04" + std::to_string(i % 10) + "\n"
                : "0." + std::to_string(10 + i) + ", 1." + std::to_string(i) + ", -0.0" +
                      std::to_string(i % 10) + "\n";
  }
  return with_hips ? text + "0, 0.95, 0\n" : text;
}

std::string joint_relative_calibration() {
  std::string text;
  for (int i = 0; i < kLandmarkCount; ++i) {
    text += landmarks()[i].kind == LandmarkKind::kLimbRadius
                ? std::to_string(4 + i % 5) + ".5\n"
                : "1,0,0," + std::to_string(i) + ",0,1,0,1" + std::to_string(i % 7) +
                      ".25,0,0,1,-3.5,0,0,0,1\n";
  }
  return text;
}

std::string reach_csv(int samples, bool with_dropouts) {
  std::string text = "t, x, y, z\n";
  for (int i = 0; i < samples; ++i) {
    const double u = static_cast<double>(i) / samples;
    const double s = u * u * u * (10 - 15 * u + 6 * u * u);
    text += std::to_string(i * 0.011) + "," + std::to_string(0.1 + 0.3 * s) + "," +
            (with_dropouts && i % 17 == 5 ? std::string("nan") : std::to_string(1.0 + 0.2 * s)) +
            "," + (with_dropouts && i % 23 == 7 ? std::string() : std::to_string(-0.2)) + "\n";
    if (with_dropouts && i % 31 == 0)
      text += "\n";
  }
  return text;
}

}  // namespace

void TestInputFuzz::initTestCase() {
  if (const char* seconds = std::getenv("EGOREACH_FUZZ_SECONDS"))
    budget_s_ = std::max(1.0, std::atof(seconds));
  bvh_ = {{"small-cm", kSmallBvhCentimetres},
          {"small-m", kSmallBvhMetres},
          {"no-channels", kNoChannelBvh}};
  calibration_ = {{"world", world_calibration(false)},
                  {"world-hips", world_calibration(true)},
                  {"joint-relative", joint_relative_calibration()}};
  trajectory_ = {{"reach", reach_csv(120, false)},
                 {"dropouts", reach_csv(150, true)},
                 {"short", reach_csv(9, false)}};
  if (mocap_available()) {
    bvh_.push_back({"source_animation-boca.bvh", read_fixture("source_animation-boca.bvh")});
    bvh_.push_back({"target_skeleton.bvh", read_fixture("target_skeleton.bvh")});
    calibration_.push_back({"source_surface.csv", read_fixture("source_surface.csv")});
    calibration_.push_back({"target_surface.csv", read_fixture("target_surface.csv")});
  } else {
    qWarning(
        "real motion capture not found in %s (../shared/mocap): fuzzing the small samples "
        "only",
        EGOREACH_MOCAP_DIR);
  }
  // Every sample is valid to begin with: the fuzzer starts from accepted inputs.
  for (const Sample& s : bvh_)
    QVERIFY2(parse_bvh(s.text, s.name).ok(), s.name.c_str());
  for (const Sample& s : calibration_) {
    auto c = parse_body_calibration(s.text, s.name);
    QVERIFY2(c.ok(), c.ok() ? "" : c.error().c_str());
  }
  for (const Sample& s : trajectory_)
    QVERIFY2(metrics::parse_trajectory_csv(s.text, s.name).ok(), s.name.c_str());
}

template <typename Check>
void TestInputFuzz::fuzz(const char* reader, const std::vector<Sample>& samples, double seconds,
                         const char* source, Check check) {
  using Clock = std::chrono::steady_clock;
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  long long cases = 0, accepted = 0;
  double slowest_s = 0.0;
  std::string slowest_kind;
  while (Clock::now() < end) {
    // The real recordings are large: one case in eight starts from them.
    const Sample& sample = samples[samples.size() > 3 && random_() % 8 == 0
                                       ? 3 + random_() % (samples.size() - 3)
                                       : random_() % std::min<std::size_t>(3, samples.size())];
    std::string input = sample.text;
    const int mutations = 1 + static_cast<int>(random_() % 4);
    for (int m = 0; m < mutations; ++m)
      mutate(input, random_);

    const long long baseline = g_allocated.load();
    g_peak.store(baseline);
    const auto started = Clock::now();
    const QString problem = check(input, source);
    const double took_s = std::chrono::duration<double>(Clock::now() - started).count();
    const long long allocated = g_peak.load() - baseline;
    if (took_s > slowest_s) {
      slowest_s = took_s;
      slowest_kind = sample.name;
    }
    ++cases;
    if (problem == "accepted") {
      ++accepted;
    } else if (!problem.isEmpty()) {
      QFAIL(qPrintable(QString("%1, case %2 from %3: %4")
                           .arg(reader)
                           .arg(cases)
                           .arg(QString::fromStdString(sample.name), problem)));
    }
    // Values are 8 bytes from at least 2 bytes of text; joints and rows a few times their
    // line; everything well within 16 bytes per input byte, plus 1 MiB.
    const long long bound = 16 * static_cast<long long>(input.size()) + (1 << 20);
    QVERIFY2(allocated <= bound, qPrintable(QString("%1, case %2 from %3: %4 bytes allocated for "
                                                    "%5 bytes of input")
                                                .arg(reader)
                                                .arg(cases)
                                                .arg(QString::fromStdString(sample.name))
                                                .arg(allocated)
                                                .arg(input.size())));
  }
  total_cases_ += cases;
  qInfo(
      "%s: %lld cases in %.0f s, %lld accepted, %lld refused with file and line; slowest "
      "%.3f s (from %s)",
      reader, cases, seconds, accepted, cases - accepted, slowest_s, slowest_kind.c_str());
  QVERIFY(cases > 0);
}

// A reader's verdict on one input: "accepted" when it parsed and `check` finds nothing
// wrong, "" for a well-formed refusal, otherwise what is wrong.
template <typename T, typename Check>
QString verdict(const Result<T>& result, const char* source, Check check) {
  if (!result.ok()) {
    return well_formed_error(result.error(), source)
               ? QString()
               : "badly formed error: " + QString::fromStdString(result.error());
  }
  const QString problem = check(result.value());
  return problem.isEmpty() ? QString("accepted") : "accepted but " + problem;
}

void TestInputFuzz::bvh_reader() {
  fuzz("BVH", bvh_, budget_s_ * 0.5, "fuzz.bvh", [](const std::string& input, const char* source) {
    return verdict(parse_bvh(input, source), source,
                   [&](const BvhMotion& m) { return check_bvh(m, input.size() < 100000); });
  });
}

void TestInputFuzz::calibration_reader() {
  fuzz("body calibration", calibration_, budget_s_ * 0.25, "fuzz.csv",
       [](const std::string& input, const char* source) {
         return verdict(parse_body_calibration(input, source), source, check_calibration);
       });
}

void TestInputFuzz::trajectory_reader() {
  fuzz("trajectory CSV", trajectory_, budget_s_ * 0.25, "fuzz.csv",
       [](const std::string& input, const char* source) {
         return verdict(metrics::parse_trajectory_csv(input, source), source, check_trajectory);
       });
}

void TestInputFuzz::cleanupTestCase() {
  qInfo("%lld cases in all (seed 0x5eed2024)", total_cases_);
}

QTEST_APPLESS_MAIN(TestInputFuzz)
#include "test_input_fuzz.moc"
