#include "questionnaires/clinic_catalogue.h"

#include <QLocale>

#include "egoreach/db/instrument_definitions.h"

namespace egoreach::ui {

Result<instruments::Catalogue> clinic_catalogue(const DashboardContext& context) {
  auto built_in = instruments::load_default_catalogue();
  if (!built_in)
    return make_error(built_in.error());
  return db::InstrumentDefinitionRepository(*context.database)
      .apply(context.principal, std::move(built_in).value());
}

QString instrument_language() {
  return QLocale().name().section(QLatin1Char('_'), 0, 0);
}

}  // namespace egoreach::ui
