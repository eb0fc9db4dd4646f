#include "motion_migration.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>
#include <optional>
#include <vector>

#include <QByteArray>

#include "egoreach/db/audit_log.h"
#include "egoreach/db/motion_format.h"
#include "motion_format_v1.h"
#include "sql.h"

namespace egoreach::db::detail {

namespace {

// A batch holds the write lock: keep it short so that a game recording at the same time
// waits well under its busy timeout.
constexpr int kBatchRecordings = 32;
constexpr auto kBatchTime = std::chrono::milliseconds(300);

struct Legacy {
  std::int64_t id = 0;
  std::int64_t trial_id = 0;
  std::optional<std::int64_t> patient_id;
  std::string bytes;
};

// The next format 1 recording after `after`, if any.
Result<std::optional<Legacy>> next_legacy(const Database& db, std::int64_t after,
                                          const std::string& step) {
  auto q = run(db,
               "SELECT m.id, m.trial_id, s.patient_id, m.data FROM motion_recordings m "
               "LEFT JOIN trials t ON t.id = m.trial_id "
               "LEFT JOIN sessions s ON s.id = t.session_id WHERE m.format_version = 1 AND m.id > "
               "? ORDER BY m.id LIMIT 1",
               {QVariant(static_cast<qlonglong>(after))}, step + ": read a recording");
  if (!q)
    return make_error(q.error());
  if (!q.value().next())
    return std::optional<Legacy>();
  Legacy r;
  r.id = q.value().value(0).toLongLong();
  r.trial_id = q.value().value(1).toLongLong();
  r.patient_id = opt_int(q.value().value(2));
  const QByteArray data = q.value().value(3).toByteArray();
  r.bytes.assign(data.constData(), static_cast<std::size_t>(data.size()));
  q.value().finish();
  return std::optional<Legacy>(std::move(r));
}

// The format 2 blob of a format 1 recording, verified; or why it cannot be converted.
Result<std::string> convert(const std::string& old_bytes) {
  auto frames = decode_legacy_motion(old_bytes);
  if (!frames)
    return make_error("it cannot be decoded: " + frames.error());
  std::uint16_t joints = 0;
  std::memcpy(&joints, old_bytes.data() + 6, sizeof joints);
  MotionEncoder encoder(joints);
  for (const MotionFrame& f : frames.value())
    encoder.add(f.time_s, f.joints);
  std::string converted = encoder.take();
  auto decoded = decode_motion_recording(converted);
  if (!decoded)
    return make_error("its conversion does not decode: " + decoded.error());
  auto error = motion_error(frames.value(), decoded.value());
  if (!error)
    return make_error("its conversion differs: " + error.error());
  if (!std::isfinite(error.value().position_m) || !std::isfinite(error.value().rotation_rad) ||
      !std::isfinite(error.value().time_s)) {
    return make_error("it holds values that are not finite (or positions beyond 1 km)");
  }
  if (!error.value().within_tolerance()) {
    return make_error(
        "its conversion is off by " + std::to_string(error.value().position_m * 1e3) + " mm and " +
        std::to_string(error.value().rotation_rad * 180.0 / std::numbers::pi) + " degrees");
  }
  return converted;
}

}  // namespace

Result<LegacyConversion> convert_legacy_recordings(const Database& db, const std::string& step) {
  LegacyConversion report;
  const Principal migration = Principal::local_operator();
  std::int64_t after = 0;
  for (bool more = true; more;) {
    auto tx = WriteTransaction::begin(db, step);
    if (!tx)
      return make_error(tx.error());
    const auto batch_end = std::chrono::steady_clock::now() + kBatchTime;
    for (int n = 0; n < kBatchRecordings && std::chrono::steady_clock::now() < batch_end; ++n) {
      auto next = next_legacy(db, after, step);
      if (!next)
        return make_error(next.error());
      if (!next.value()) {
        more = false;
        break;
      }
      const Legacy& r = *next.value();
      after = r.id;
      auto converted = convert(r.bytes);
      if (!converted) {
        ++report.kept;
        if (Status s = AuditLog(db).append(
                migration, "migrate", "motion_recordings", r.id, r.patient_id,
                "schema version 6: the motion recording of trial " + std::to_string(r.trial_id) +
                    " is kept in format 1 because " + converted.error());
            !s) {
          return make_error(s.error());
        }
        continue;
      }
      const std::string& bytes = converted.value();
      auto updated = run(db,
                         "UPDATE motion_recordings SET format_version = ?, data = ? "
                         "WHERE id = ? AND format_version = 1",
                         {QVariant(static_cast<int>(kMotionFormatVersion)),
                          QVariant(QByteArray(bytes.data(), static_cast<qsizetype>(bytes.size()))),
                          QVariant(static_cast<qlonglong>(r.id))},
                         step + ": convert motion recording " + std::to_string(r.id));
      if (!updated)
        return make_error(updated.error());
      ++report.converted;
      report.bytes_before += static_cast<std::int64_t>(r.bytes.size());
      report.bytes_after += static_cast<std::int64_t>(bytes.size());
    }
    if (!more && report.converted + report.kept > 0) {
      if (Status s = AuditLog(db).append(migration, "migrate", "motion_recordings", std::nullopt,
                                         std::nullopt,
                                         "schema version 6: " + std::to_string(report.converted) +
                                             " motion recordings converted to format 2 (" +
                                             std::to_string(report.bytes_before) + " bytes to " +
                                             std::to_string(report.bytes_after) + "), " +
                                             std::to_string(report.kept) + " kept in format 1");
          !s) {
        return make_error(s.error());
      }
    }
    if (Status s = tx.value().commit(); !s)
      return make_error(s.error());
  }
  return report;
}

}  // namespace egoreach::db::detail
