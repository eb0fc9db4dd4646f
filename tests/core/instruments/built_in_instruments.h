#pragma once
// The shipped definitions (instruments/ of the source tree) for the instrument tests.

#include <QtTest>

#include <string>

#include "egoreach/core/instruments/catalogue.h"

namespace egoreach::test {

inline const instruments::Catalogue& built_in_catalogue() {
  static const instruments::Catalogue catalogue = [] {
    auto loaded = instruments::load_catalogue(EGOREACH_INSTRUMENTS_SOURCE_DIR);
    if (!loaded)
      qFatal("%s", loaded.error().c_str());
    return std::move(loaded).value();
  }();
  return catalogue;
}

inline const instruments::Instrument& built_in(const std::string& id) {
  const instruments::Instrument* found = built_in_catalogue().find(id);
  if (found == nullptr)
    qFatal("no built-in instrument '%s'", id.c_str());
  return *found;
}

}  // namespace egoreach::test
