#include "egoreach/db/instrument_definitions.h"

#include "egoreach/core/instruments/instrument_reader.h"
#include "egoreach/db/audit_log.h"
#include "sql.h"

namespace egoreach::db {

Result<std::int64_t> InstrumentDefinitionRepository::import(const Principal& who,
                                                            const instruments::Catalogue& built_in,
                                                            std::string_view definition,
                                                            const std::string& source,
                                                            std::optional<std::int64_t> at_ms) {
  if (Status s = require_administrator(who, "import an instrument definition"); !s)
    return make_error(s.error());
  auto parsed = instruments::parse_instrument(definition, source);
  if (!parsed)
    return make_error(parsed.error());
  const instruments::Instrument& in = parsed.value();
  const instruments::Instrument* original = built_in.find(in.id);
  if (original == nullptr) {
    return make_error(source + ": instrument '" + in.id +
                      "' is not built in: only the texts of a built-in instrument can be "
                      "imported, never a new scoring");
  }
  if (original->version != in.version) {
    return make_error(source + ": instrument '" + in.id + "' version " + in.version +
                      " is not the built-in version " + original->version);
  }
  if (auto merged = instruments::with_imported_texts(*original, in); !merged)
    return make_error(source + ": " + merged.error());

  const std::string where = "table instrument_definitions: import";
  auto tx = detail::WriteTransaction::begin(db_, where);
  if (!tx)
    return make_error(tx.error());
  auto id = detail::insert_returning_id(
      db_,
      "INSERT INTO instrument_definitions (instrument, instrument_version, definition, source, "
      "imported_at_ms) VALUES (?, ?, ?, ?, ?)",
      {detail::qs(in.id), detail::qs(in.version), detail::qs(definition), detail::qs(source),
       QVariant(static_cast<qlonglong>(at_ms ? *at_ms : detail::now_ms()))},
      where);
  if (!id)
    return make_error(id.error());
  AuditLog audit(db_);
  if (Status s = audit.append(who, "insert", "instrument_definitions", id.value(), std::nullopt,
                              "instrument '" + in.id + "' " + in.version + " texts (" +
                                  (in.official_wording ? "official" : "own") + " wording, " +
                                  std::to_string(in.texts.size()) + " languages) from " + source);
      !s) {
    return make_error(s.error());
  }
  if (Status s = tx.value().commit(); !s)
    return make_error(s.error());
  return id.value();
}

Result<std::vector<ImportedDefinition>> InstrumentDefinitionRepository::list(
    const Principal& who) const {
  // Every signed-in user, the kiosk too: its patient reads the clinic's wording, and a
  // definition holds no patient's data.
  static_cast<void>(who);
  const std::string where = "table instrument_definitions: list";
  auto q = detail::run(
      db_,
      "SELECT d.id, d.instrument, d.instrument_version, d.definition, d.source, d.imported_at_ms "
      "FROM instrument_definitions d WHERE d.id = (SELECT MAX(n.id) FROM instrument_definitions n "
      "WHERE n.instrument = d.instrument AND n.instrument_version = d.instrument_version) "
      "ORDER BY d.instrument, d.instrument_version",
      {}, where);
  if (!q)
    return make_error(q.error());
  std::vector<ImportedDefinition> out;
  while (q.value().next()) {
    const QSqlQuery& r = q.value();
    out.push_back({r.value(0).toLongLong(), detail::str(r.value(1).toString()),
                   detail::str(r.value(2).toString()), detail::str(r.value(3).toString()),
                   detail::str(r.value(4).toString()), r.value(5).toLongLong()});
  }
  if (Status read = detail::rows_read(db_, q.value(), where); !read)
    return make_error(read.error());
  return out;
}

Result<instruments::Catalogue> InstrumentDefinitionRepository::apply(
    const Principal& who, instruments::Catalogue built_in) const {
  auto imports = list(who);
  if (!imports)
    return make_error(imports.error());
  for (const ImportedDefinition& d : imports.value()) {
    const instruments::Instrument* original = built_in.find(d.instrument);
    if (original == nullptr || original->version != d.instrument_version)
      continue;
    const std::string source = "table instrument_definitions row " + std::to_string(d.id);
    auto parsed = instruments::parse_instrument(d.definition, source);
    if (!parsed)
      return make_error(parsed.error());
    if (Status s = built_in.apply_imported_texts(parsed.value()); !s)
      return make_error(source + ": " + s.error());
  }
  return built_in;
}

}  // namespace egoreach::db
