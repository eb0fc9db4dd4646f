#pragma once
// Instrument definitions a clinic imports (the official wording of a built-in instrument
// and its translations, schema version 9): validated by core's reader, refused unless
// their structure and scoring are those of the built-in instrument of the same id and
// version (only texts and wording may differ), then kept as the file's text. Every import
// is a new row and an audit entry; the newest of an instrument and version is the one in
// use, so a later import never loses an earlier one. A definition of an instrument that
// is not built in is refused: its scoring would never have been checked against the
// instrument's hand-computed cases, and clinical scores must not come from a file.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "egoreach/core/instruments/catalogue.h"
#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"

namespace egoreach::db {

struct ImportedDefinition {
  std::int64_t id = 0;
  std::string instrument;
  std::string instrument_version;
  std::string definition;  // the file's text, as imported
  std::string source;      // the file's name when imported
  std::int64_t imported_at_ms = 0;
};

class InstrumentDefinitionRepository {
 public:
  explicit InstrumentDefinitionRepository(const Database& db) : db_(db) {}

  // Administrators (the texts every patient and therapist read). `source` names the
  // definition in messages; nothing is written unless it is accepted.
  Result<std::int64_t> import(const Principal& who, const instruments::Catalogue& built_in,
                              std::string_view definition, const std::string& source,
                              std::optional<std::int64_t> at_ms = std::nullopt);
  // Every signed-in user, a patient's kiosk included (the texts its patient reads; no
  // patient data): the newest import of each instrument and version, by instrument.
  Result<std::vector<ImportedDefinition>> list(const Principal& who) const;
  // `built_in` with the texts of the newest import of each instrument whose version is
  // the built-in one (imports of other versions are kept and not applied).
  Result<instruments::Catalogue> apply(const Principal& who, instruments::Catalogue built_in) const;

 private:
  const Database& db_;
};

}  // namespace egoreach::db
