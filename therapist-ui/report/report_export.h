#pragma once
// The progress report written to a file, for egoreach-cli export --format pdf and the
// dashboard's export dialog: gathered from a database opened read-only, laid out, checked
// against the file the snapshot was read from, then written atomically (core/io/
// atomic_file.h: a temporary file renamed into place, 0600), so that a failure leaves no
// partial file and an existing file untouched. Exports are not audited: they read the
// database read-only, as the command line's CSV and FHIR exports do.

#include <string>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"
#include "report/report_layout.h"
#include "report/report_model.h"

namespace egoreach::report {

// The number of pages written.
Result<int> export_report_pdf(const db::Database& db, const db::Principal& who,
                              const ReportRequest& request, const std::string& out_path,
                              const ReportProgress& progress = {});

}  // namespace egoreach::report
