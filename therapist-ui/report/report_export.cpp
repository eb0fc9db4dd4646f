#include "report/report_export.h"

#include "egoreach/core/io/atomic_file.h"

namespace egoreach::report {

Result<int> export_report_pdf(const db::Database& db, const db::Principal& who,
                              const ReportRequest& request, const std::string& out_path,
                              const ReportProgress& progress) {
  auto model = gather_report(db, who, request);
  if (!model)
    return make_error(model.error());
  auto rendered = render_report_pdf(model.value(), progress);
  if (!rendered)
    return make_error(rendered.error());
  if (Status s = db.check_unchanged(); !s)
    return make_error(s.error());
  const QByteArray& pdf = rendered.value().pdf;
  if (Status s = replace_file_atomically(out_path, std::string_view(pdf.constData(), pdf.size()));
      !s)
    return make_error(s.error());
  return rendered.value().pages;
}

}  // namespace egoreach::report
