#pragma once
// The instruments as the clinic reads them: the build's definitions with the texts the
// clinic imported (db/instrument_definitions.h), and the language their texts are shown
// in (the dashboard's; a definition falls back to English).

#include <QString>

#include "common/dashboard_context.h"
#include "egoreach/core/instruments/catalogue.h"
#include "egoreach/core/result.h"

namespace egoreach::ui {

Result<instruments::Catalogue> clinic_catalogue(const DashboardContext& context);
// "fr", "de", ...: the language of the dashboard's locale.
QString instrument_language();

}  // namespace egoreach::ui
