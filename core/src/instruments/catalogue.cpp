#include "egoreach/core/instruments/catalogue.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "egoreach/core/instruments/instrument_reader.h"

namespace egoreach::instruments {

namespace fs = std::filesystem;

const Instrument* Catalogue::find(const std::string& id) const {
  const auto it = std::find_if(instruments_.begin(), instruments_.end(),
                               [&](const Instrument& i) { return i.id == id; });
  return it == instruments_.end() ? nullptr : &*it;
}

Result<const Instrument*> Catalogue::lookup(const std::string& id) const {
  if (const Instrument* found = find(id))
    return found;
  std::string known;
  for (const Instrument& i : instruments_)
    known += (known.empty() ? "" : ", ") + i.id;
  return make_error("unknown instrument '" + id + "' (known: " + known + ")");
}

Status Catalogue::apply_imported_texts(const Instrument& imported) {
  for (Instrument& i : instruments_) {
    if (i.id != imported.id)
      continue;
    auto merged = with_imported_texts(i, imported);
    if (!merged)
      return make_error(merged.error());
    i = std::move(merged).value();
    return {};
  }
  return make_error("instrument '" + imported.id + "' is not built in");
}

std::string default_instrument_folder() {
  if (const char* dir = std::getenv("EGOREACH_INSTRUMENTS_DIR"); dir != nullptr && *dir != '\0')
    return dir;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec)
    return "share/egoreach/instruments";
  return (exe.parent_path().parent_path() / "share" / "egoreach" / "instruments").string();
}

Result<Catalogue> load_catalogue(const std::string& folder) {
  std::error_code ec;
  std::vector<std::string> paths;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() == ".instrument")
      paths.push_back(it->path().string());
  }
  if (ec) {
    return make_error(folder + ": cannot read the instrument definitions: " + ec.message() +
                      " (set EGOREACH_INSTRUMENTS_DIR to their folder)");
  }
  std::sort(paths.begin(), paths.end());
  std::vector<Instrument> out;
  for (const std::string& path : paths) {
    auto instrument = read_instrument_file(path);
    if (!instrument)
      return make_error(instrument.error());
    for (const Instrument& other : out) {
      if (other.id == instrument.value().id)
        return make_error(path + ": instrument '" + other.id + "' is defined twice in " + folder);
    }
    out.push_back(std::move(instrument).value());
  }
  if (out.empty())
    return make_error(folder + ": no instrument definitions (*.instrument)");
  std::sort(out.begin(), out.end(),
            [](const Instrument& a, const Instrument& b) { return a.id < b.id; });
  return Catalogue(std::move(out));
}

Result<Catalogue> load_default_catalogue() {
  return load_catalogue(default_instrument_folder());
}

Result<Instrument> with_imported_texts(const Instrument& built_in, const Instrument& imported) {
  if (const std::string diff = structure_difference(imported, built_in); !diff.empty()) {
    return make_error("instrument '" + imported.id + "' " + imported.version +
                      ": not the built-in structure and scoring (" + diff +
                      "); an imported definition may change only texts and wording");
  }
  Instrument out = built_in;
  out.texts = imported.texts;
  out.official_wording = imported.official_wording;
  return out;
}

}  // namespace egoreach::instruments
