#pragma once
// The progress report's layout as a PDF (QPdfWriter, A4 portrait, 15 mm margins): on
// every page a header (product and version, date generated, patient, period) and "page N
// of M"; the patient, the prescription and its gain policy with the limits, the sessions
// table, the JND table, the charts (gain and JND, success rate, SPARC, movement time),
// each instrument's scores with their history, the assessment and plan (boxes to write
// in when empty) and the signature line. Tables break across pages with their header
// repeated. Texts go through tr() (context ProgressReport) and numbers and dates follow
// QLocale() (the caller sets the report's language and locale). Needs a QGuiApplication.

#include <functional>

#include <QByteArray>
#include <QCoreApplication>

#include "egoreach/core/result.h"
#include "report/report_model.h"

namespace egoreach::report {

// The translation context of the report's texts.
class ProgressReport {
  Q_DECLARE_TR_FUNCTIONS(ProgressReport)
};

// (steps done, steps total); called on the thread that lays out.
using ReportProgress = std::function<void(int, int)>;

struct RenderedReport {
  QByteArray pdf;  // the file's bytes
  int pages = 0;
};

Result<RenderedReport> render_report_pdf(const ReportModel& model,
                                         const ReportProgress& progress = {});

}  // namespace egoreach::report
