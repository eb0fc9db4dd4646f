#include "report/report_export.h"

#include "egoreach/core/io/atomic_file.h"
#include "egoreach/db/csv_export.h"
#include "egoreach/db/fhir_export.h"

namespace egoreach::report {

Result<int> export_patient(const db::Database& db, const db::Principal& who, ExportFormat format,
                           const ReportRequest& request, const std::string& out_path,
                           const ReportProgress& progress) {
  if (format == ExportFormat::kCsv) {
    auto csv = db::export_patient_csv(db, who, request.patient_id, request.identified);
    if (!csv)
      return make_error(csv.error());
    if (Status s = db.check_unchanged(); !s)
      return make_error(s.error());
    if (Status s = write_new_folder_atomically(out_path, {{"sessions.csv", csv.value().sessions},
                                                          {"trials.csv", csv.value().trials},
                                                          {"scores.csv", csv.value().scores}});
        !s)
      return make_error(s.error());
    return 0;
  }
  std::string content;
  int pages = 0;
  if (format == ExportFormat::kFhir) {
    auto bundle = db::export_patient_fhir(db, who, request.patient_id, request.identified);
    if (!bundle)
      return make_error(bundle.error());
    content = std::move(bundle).value();
  } else {
    auto model = gather_report(db, who, request);
    if (!model)
      return make_error(model.error());
    auto rendered = render_report_pdf(model.value(), progress);
    if (!rendered)
      return make_error(rendered.error());
    content = rendered.value().pdf.toStdString();
    pages = rendered.value().pages;
  }
  if (Status s = db.check_unchanged(); !s)
    return make_error(s.error());
  if (Status s = replace_file_atomically(out_path, content); !s)
    return make_error(s.error());
  return pages;
}

}  // namespace egoreach::report
