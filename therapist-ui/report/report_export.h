#pragma once
// A patient's export written to a file, for egoreach-cli export and the dashboard's export
// dialog: the PDF progress report of a period, the CSV tables or the FHIR R4 bundle of the
// whole record (db/csv_export.h, db/fhir_export.h). Gathered from the database, checked
// against the file the snapshot was read from (a read-only open), then written atomically
// (core/io/atomic_file.h: a temporary file or folder renamed into place, 0600 / 0700), so
// that a failure leaves no partial output and an existing file untouched; a CSV export
// needs a new folder. Exports are not audited: they only read the database, as the
// command line's always have.

#include <string>

#include "egoreach/core/result.h"
#include "egoreach/db/database.h"
#include "egoreach/db/principal.h"
#include "report/report_layout.h"
#include "report/report_model.h"

namespace egoreach::report {

enum class ExportFormat { kPdf, kCsv, kFhir };

// `request` gives the patient and whether identified; its period, language and text apply
// to the PDF only. The number of pages written for a PDF, 0 otherwise.
Result<int> export_patient(const db::Database& db, const db::Principal& who, ExportFormat format,
                           const ReportRequest& request, const std::string& out_path,
                           const ReportProgress& progress = {});

}  // namespace egoreach::report
