#pragma once
// The instruments a build ships: one definition file per instrument (*.instrument) in
// one folder, found at run time from the executable (<prefix>/share/egoreach/instruments
// next to <prefix>/bin, which is also where the build tree copies them) or from
// EGOREACH_INSTRUMENTS_DIR (tests, a clinic's own folder). A clinic's imported
// definition (official wording, translations) replaces an instrument's texts, never its
// structure or scoring (with_imported_texts).

#include <string>
#include <vector>

#include "egoreach/core/instruments/instrument.h"
#include "egoreach/core/result.h"

namespace egoreach::instruments {

class Catalogue {
 public:
  Catalogue() = default;
  explicit Catalogue(std::vector<Instrument> instruments) : instruments_(std::move(instruments)) {}

  const std::vector<Instrument>& all() const { return instruments_; }  // sorted by id
  const Instrument* find(const std::string& id) const;
  // The error names the instruments there are.
  Result<const Instrument*> lookup(const std::string& id) const;
  // Replaces the texts of the instrument `imported` has the structure of.
  Status apply_imported_texts(const Instrument& imported);

 private:
  std::vector<Instrument> instruments_;
};

// EGOREACH_INSTRUMENTS_DIR when set, else <folder of the executable>/../share/egoreach/instruments.
std::string default_instrument_folder();

// Every *.instrument file of `folder`; any malformed one is an error naming its file and
// line, and two files of one id are refused.
Result<Catalogue> load_catalogue(const std::string& folder);
Result<Catalogue> load_default_catalogue();

// `built_in` with the texts and wording of `imported`, refused (naming the difference)
// unless both have the same id, version and structure (structure_difference).
Result<Instrument> with_imported_texts(const Instrument& built_in, const Instrument& imported);

}  // namespace egoreach::instruments
