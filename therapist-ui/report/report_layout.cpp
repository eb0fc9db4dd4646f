#include "report/report_layout.h"

#include <algorithm>
#include <optional>
#include <set>

#include <QBuffer>
#include <QFontMetricsF>
#include <QLocale>
#include <QPageLayout>
#include <QPainter>
#include <QPdfWriter>

#include "common/display_text.h"
#include "report/report_chart.h"

namespace egoreach::report {

namespace {

using ui::qs;

constexpr int kDpi = 300;
constexpr double kBodyPt = 9.0;

QString number(double v, int decimals) {
  return QLocale().toString(v, 'f', decimals);
}
QString number(const std::optional<double>& v, int decimals) {
  return ui::optional_number(v, decimals);
}
QString day_text(const QDate& d) {
  return QLocale().toString(d, QLocale::ShortFormat);
}
QString db_text(double v) {
  return ProgressReport::tr("%1 dB").arg(number(v, 2));
}

// A JND with its uncertainty, or the bound the answers give.
QString jnd_text(const std::optional<double>& jnd_db, const std::optional<double>& se_db,
                 calibration::Censoring censoring) {
  if (!jnd_db)
    return QStringLiteral("–");
  if (censoring == calibration::Censoring::below)
    return ProgressReport::tr("below %1").arg(db_text(*jnd_db));
  if (censoring == calibration::Censoring::above)
    return ProgressReport::tr("above %1").arg(db_text(*jnd_db));
  if (!se_db)
    return db_text(*jnd_db);
  return ProgressReport::tr("%1 ± %2 dB").arg(number(*jnd_db, 2), number(*se_db, 2));
}

struct Column {
  QString title;
  double width;  // share of the text width
  Qt::Alignment align = Qt::AlignLeft;
};

// Lays the report out page by page. A first pass without a painter counts the pages (for
// "page N of M"); the second paints with the same measures.
class Layout {
 public:
  Layout(QPdfWriter& writer, const ReportModel& model, const ReportProgress& progress,
         int total_steps)
      : writer_(writer),
        model_(model),
        progress_(progress),
        total_steps_(total_steps),
        body_(QStringLiteral("DejaVu Sans"), 1) {
    body_.setPointSizeF(kBodyPt);
    small_ = body_;
    small_.setPointSizeF(kBodyPt - 1.5);
    bold_ = body_;
    bold_.setBold(true);
    heading_ = bold_;
    heading_.setPointSizeF(kBodyPt + 3);
    title_ = bold_;
    title_.setPointSizeF(kBodyPt + 7);
    width_ = writer_.width();
    height_ = writer_.height();
  }

  // Paints when `painter` is set; gives the number of pages.
  int run(QPainter* painter, int total_pages) {
    painter_ = painter;
    total_pages_ = total_pages;
    page_ = 0;
    start_page();
    patient_section();
    prescription_section();
    sessions_section();
    jnd_section();
    chart_section();
    scores_section();
    clinician_section();
    return page_;
  }

 private:
  double mm(double v) const { return v * kDpi / 25.4; }
  double line_height(const QFont& f) const { return QFontMetricsF(f, &writer_).height(); }
  double text_height(const QFont& f, const QString& text, double width) const {
    return QFontMetricsF(f, &writer_)
        .boundingRect(QRectF(0, 0, width, 1e9), Qt::TextWordWrap, text)
        .height();
  }
  double bottom() const { return height_ - mm(8); }  // above the footer

  void step() {
    ++steps_done_;
    if (progress_)
      progress_(steps_done_, total_steps_);
  }

  void start_page() {
    if (page_ > 0 && painter_)
      writer_.newPage();
    ++page_;
    y_ = 0;
    const double lh = line_height(small_);
    if (painter_) {
      painter_->setPen(Qt::black);
      painter_->setFont(small_);
      const QString product =
          ProgressReport::tr("EgoReach %1 – progress report").arg(model_.product_version);
      const QString generated =
          ProgressReport::tr("Generated %1")
              .arg(QLocale().toString(model_.generated_at, QLocale::ShortFormat));
      painter_->drawText(QRectF(0, 0, width_, lh), Qt::AlignLeft, product);
      painter_->drawText(QRectF(0, 0, width_, lh), Qt::AlignRight, generated);
      painter_->drawText(QRectF(0, lh, width_, lh), Qt::AlignLeft, patient_line());
      painter_->drawText(QRectF(0, lh, width_, lh), Qt::AlignRight, period_line());
      painter_->drawLine(QPointF(0, 2.2 * lh), QPointF(width_, 2.2 * lh));
      const QString footer = ProgressReport::tr("Page %1 of %2").arg(page_).arg(total_pages_);
      painter_->drawLine(QPointF(0, height_ - lh * 1.3), QPointF(width_, height_ - lh * 1.3));
      painter_->drawText(QRectF(0, height_ - lh, width_, lh), Qt::AlignRight, footer);
      painter_->drawText(QRectF(0, height_ - lh, width_, lh), Qt::AlignLeft,
                         model_.full_name
                             ? ProgressReport::tr("Identified: contains the patient's name")
                             : ProgressReport::tr("Pseudonymised"));
    }
    y_ = 3.0 * lh;
  }

  void ensure(double h) {
    if (y_ + h > bottom())
      start_page();
  }

  QString patient_line() const {
    QString who = ProgressReport::tr("Patient %1").arg(qs(model_.pseudonym));
    if (model_.full_name)
      who += QStringLiteral(" – ") + qs(*model_.full_name);
    return who;
  }
  QString period_line() const {
    return ProgressReport::tr("Period %1 to %2")
        .arg(day_text(model_.request.from), day_text(model_.request.to));
  }

  void paragraph(const QString& text, const QFont& font, double space_after = 0.3) {
    const double h = text_height(font, text, width_);
    ensure(h);
    if (painter_) {
      painter_->setFont(font);
      painter_->drawText(QRectF(0, y_, width_, h), Qt::TextWordWrap, text);
    }
    y_ += h + line_height(font) * space_after;
  }

  void heading(const QString& text) {
    // A heading never ends a page: keep room for it and a few lines after it.
    ensure(line_height(heading_) * 1.5 + line_height(body_) * 4);
    y_ += line_height(body_) * 0.5;
    paragraph(text, heading_, 0.2);
  }

  void table(const std::vector<Column>& columns, const std::vector<QStringList>& rows) {
    const double pad = mm(1);
    const auto row_height = [&](const QStringList& cells, const QFont& font) {
      double h = line_height(font);
      for (int i = 0; i < cells.size(); ++i) {
        h = std::max(h, text_height(font, cells[i], columns[i].width * width_ - 2 * pad));
      }
      return h + pad;
    };
    QStringList titles;
    for (const Column& c : columns)
      titles << c.title;
    const auto draw_row = [&](const QStringList& cells, const QFont& font, bool header) {
      const double h = row_height(cells, font);
      if (painter_) {
        painter_->setFont(font);
        if (header)
          painter_->fillRect(QRectF(0, y_, width_, h), QColor(235, 235, 235));
        double x = 0;
        for (int i = 0; i < cells.size(); ++i) {
          const double w = columns[i].width * width_;
          painter_->drawText(QRectF(x + pad, y_ + pad / 2, w - 2 * pad, h),
                             Qt::TextWordWrap | columns[i].align, cells[i]);
          x += w;
        }
        painter_->setPen(QPen(QColor(180, 180, 180), 1));
        painter_->drawLine(QPointF(0, y_ + h), QPointF(width_, y_ + h));
        painter_->setPen(Qt::black);
      }
      y_ += h;
    };
    // Tables in the small font, so that nine columns fit the width of A4.
    QFont header = small_;
    header.setBold(true);
    ensure(row_height(titles, header) + (rows.empty() ? 0 : row_height(rows.front(), small_)));
    draw_row(titles, header, true);
    for (const QStringList& cells : rows) {
      const double h = row_height(cells, small_);
      if (y_ + h > bottom()) {
        start_page();
        draw_row(titles, header, true);
      }
      draw_row(cells, small_, false);
      step();
    }
    y_ += line_height(body_) * 0.5;
  }

  // A framed box of at least `min_lines` lines holding `text` (lines to write on when empty).
  void box(const QString& label, const QString& text, int min_lines) {
    const double lh = line_height(body_);
    const double pad = mm(2);
    const double h = std::max(text_height(body_, text, width_ - 2 * pad), lh * min_lines) + 2 * pad;
    ensure(line_height(bold_) + h);
    paragraph(label, bold_, 0.1);
    if (painter_) {
      painter_->setPen(QPen(Qt::black, 1));
      painter_->drawRect(QRectF(0, y_, width_, h));
      painter_->setFont(body_);
      if (text.isEmpty()) {
        painter_->setPen(QPen(QColor(200, 200, 200), 1));
        for (double ly = y_ + pad + lh; ly < y_ + h - pad / 2; ly += lh * 1.2)
          painter_->drawLine(QPointF(pad, ly), QPointF(width_ - pad, ly));
        painter_->setPen(Qt::black);
      } else {
        painter_->drawText(QRectF(pad, y_ + pad, width_ - 2 * pad, h - 2 * pad), Qt::TextWordWrap,
                           text);
      }
    }
    y_ += h + lh * 0.6;
  }

  void patient_section() {
    paragraph(ProgressReport::tr("Progress report"), title_, 0.4);
    QStringList lines;
    lines << ProgressReport::tr("Patient: %1").arg(qs(model_.pseudonym));
    if (model_.full_name)
      lines << ProgressReport::tr("Name: %1").arg(qs(*model_.full_name));
    if (model_.birth_year)
      lines << ProgressReport::tr("Birth year: %1").arg(*model_.birth_year);
    lines << ProgressReport::tr("Affected side: %1").arg(ui::side_text(model_.affected_side));
    lines << ProgressReport::tr("Reporting period: %1 to %2")
                 .arg(day_text(model_.request.from), day_text(model_.request.to));
    lines << ProgressReport::tr("Sessions in the period: %1").arg(model_.sessions.size());
    for (const QString& l : lines)
      paragraph(l, body_, 0.1);
  }

  void prescription_section() {
    heading(ProgressReport::tr("Prescription and gain policy"));
    if (model_.programs.empty()) {
      paragraph(ProgressReport::tr("No program was prescribed during the period."), body_);
      return;
    }
    for (const db::Program& p : model_.programs) {
      const db::ProgramData& d = p.data;
      QStringList games;
      for (const std::string& g : d.games)
        games << qs(g);
      paragraph(ProgressReport::tr("%1 (from %2%3)")
                    .arg(qs(d.name), ui::date_text(p.created_at_ms),
                         d.active ? ProgressReport::tr(", active") : ProgressReport::tr(", ended")),
                bold_, 0.1);
      paragraph(ProgressReport::tr("Games: %1; %2 sessions per week, %3 trials per session.")
                    .arg(games.join(QStringLiteral(", ")))
                    .arg(d.sessions_per_week)
                    .arg(d.trials_per_session),
                body_, 0.1);
      paragraph(ProgressReport::tr(
                    "Gain policy: %1, starting at %2; limits %3 to %4 (the games never leave "
                    "them).")
                    .arg(ui::policy_text(d.gain_policy), ui::gain_text(d.gain_db),
                         ui::gain_text(d.min_gain_db), ui::gain_text(d.max_gain_db)),
                body_, 0.1);
      paragraph(ProgressReport::tr("Distortion: %1.").arg(ui::distortion_text(d.distortion)), body_,
                0.5);
    }
  }

  void sessions_section() {
    heading(ProgressReport::tr("Sessions"));
    if (model_.sessions.empty()) {
      paragraph(ProgressReport::tr("No session in the period."), body_);
      return;
    }
    std::vector<QStringList> rows;
    int n = 0;
    for (const ReportSession& s : model_.sessions) {
      const QString success =
          s.trials > 0 ? ProgressReport::tr("%1 %").arg(number(100.0 * s.successes / s.trials, 0))
                       : "–";
      rows.push_back({QString::number(++n), ui::date_text(s.session.started_at_ms),
                      qs(s.session.game),
                      ui::status_text(std::string(db::session_status_name(s.session.status))),
                      QString::number(s.trials), success,
                      s.gain_db ? ui::gain_text(*s.gain_db) : QStringLiteral("–"),
                      number(s.movement_time_s, 2), number(s.sparc, 2)});
    }
    const Qt::Alignment right = Qt::AlignRight;
    table({{ProgressReport::tr("#"), 0.04, right},
           {ProgressReport::tr("Date"), 0.16},
           {ProgressReport::tr("Game"), 0.13},
           {ProgressReport::tr("Status"), 0.13},
           {ProgressReport::tr("Trials"), 0.09, right},
           {ProgressReport::tr("Success"), 0.08, right},
           {ProgressReport::tr("Gain"), 0.14, right},
           {ProgressReport::tr("Movement time (s)"), 0.15, right},
           {ProgressReport::tr("SPARC"), 0.08, right}},
          rows);
  }

  void jnd_section() {
    heading(ProgressReport::tr("Detection threshold (JND) of each sign"));
    if (model_.jnds.empty()) {
      paragraph(ProgressReport::tr("No calibration in the period."), body_);
      return;
    }
    paragraph(ProgressReport::tr(
                  "Amplification and hindrance: the maximum-likelihood fit on every answer of "
                  "that sign, ± its standard error; a bound when the answers do not locate "
                  "the JND. Stored: the estimate the gain policy uses."),
              small_);
    std::vector<QStringList> rows;
    for (const ReportJnd& j : model_.jnds) {
      rows.push_back({ui::date_text(j.at_ms), qs(j.method),
                      jnd_text(j.stored_jnd_db, j.stored_se_db, j.stored_censoring),
                      jnd_text(j.amplify.jnd_db, j.amplify.se_db, j.amplify.censoring),
                      jnd_text(j.hinder.jnd_db, j.hinder.se_db, j.hinder.censoring),
                      QStringLiteral("%1 / %2").arg(j.amplify.answers).arg(j.hinder.answers)});
    }
    table({{ProgressReport::tr("Date"), 0.2},
           {ProgressReport::tr("Method"), 0.1},
           {ProgressReport::tr("Stored"), 0.18},
           {ProgressReport::tr("Amplification"), 0.18},
           {ProgressReport::tr("Hindrance"), 0.18},
           {ProgressReport::tr("Answers"), 0.16, Qt::AlignRight}},
          rows);
  }

  void chart_section() {
    heading(ProgressReport::tr("Charts"));
    if (model_.sessions.empty()) {
      paragraph(ProgressReport::tr("No session in the period."), body_);
      return;
    }
    const auto day_start_ms = [](const QDate& d) {
      return static_cast<double>(QDateTime(d, QTime(0, 0)).toMSecsSinceEpoch());
    };
    const double from = day_start_ms(model_.request.from);
    const double to = day_start_ms(model_.request.to.addDays(1));
    const auto per_session = [&](auto value) {
      std::vector<QPointF> points;
      for (const ReportSession& s : model_.sessions) {
        if (const std::optional<double> v = value(s))
          points.emplace_back(static_cast<double>(s.session.started_at_ms), *v);
      }
      return points;
    };
    std::vector<QPointF> jnd;
    for (const ReportJnd& j : model_.jnds)
      jnd.emplace_back(static_cast<double>(j.at_ms), j.stored_jnd_db);
    const QColor blue(31, 119, 180), orange(255, 127, 14);
    const std::vector<ChartSpec> charts = {
        {ProgressReport::tr("Gain and JND over the sessions"),
         ProgressReport::tr("dB"),
         from,
         to,
         {{ProgressReport::tr("session gain"), blue,
           per_session([](const ReportSession& s) { return s.gain_db; }), true},
          {ProgressReport::tr("JND (stored)"), orange, jnd, false}}},
        {ProgressReport::tr("Success rate"),
         ProgressReport::tr("success (%)"),
         from,
         to,
         {{ProgressReport::tr("success rate"), blue,
           per_session([](const ReportSession& s) -> std::optional<double> {
             if (s.trials == 0)
               return std::nullopt;
             return 100.0 * s.successes / s.trials;
           }),
           true}}},
        {ProgressReport::tr("Smoothness (SPARC, closer to 0 is smoother)"),
         ProgressReport::tr("SPARC"),
         from,
         to,
         {{ProgressReport::tr("mean SPARC"), blue,
           per_session([](const ReportSession& s) { return s.sparc; }), true}}},
        {ProgressReport::tr("Movement time"),
         ProgressReport::tr("time (s)"),
         from,
         to,
         {{ProgressReport::tr("mean movement time"), blue,
           per_session([](const ReportSession& s) { return s.movement_time_s; }), true}}},
    };
    const double h = mm(62);
    for (const ChartSpec& spec : charts) {
      ensure(h);
      if (painter_) {
        painter_->setFont(body_);
        draw_chart(*painter_, QRectF(0, y_, width_, h - mm(4)), spec, QLocale());
      }
      y_ += h;
      step();
    }
  }

  void scores_section() {
    heading(ProgressReport::tr("Questionnaires and clinical scores"));
    if (model_.instruments.empty()) {
      paragraph(ProgressReport::tr("No questionnaire or clinical score in the period."), body_);
      return;
    }
    for (const ReportInstrument& in : model_.instruments) {
      QString title =
          in.version.empty()
              ? ProgressReport::tr("%1 (%2)").arg(in.title, qs(in.id))
              : ProgressReport::tr("%1 (%2, version %3)").arg(in.title, qs(in.id), qs(in.version));
      if (!in.side.isEmpty())
        title += QStringLiteral(" – ") +
                 ProgressReport::tr("%1 side").arg(ui::side_text(in.side.toStdString()));
      if (!in.range.isEmpty())
        title += QStringLiteral(" – ") + ProgressReport::tr("range %1").arg(in.range);
      ensure(line_height(bold_) * 2 + line_height(body_) * 3);
      paragraph(title, bold_, 0.1);
      for (const std::string& u : in.unconfirmed)
        paragraph(ProgressReport::tr("Unconfirmed: %1").arg(qs(u)), small_, 0.1);
      // One column per scale the history holds, in the order first met.
      std::vector<std::string> scales;
      for (const ReportScore& s : in.history) {
        for (const auto& [scale, value] : s.scores) {
          if (std::find(scales.begin(), scales.end(), scale) == scales.end())
            scales.push_back(scale);
        }
      }
      const int shown = std::min<int>(static_cast<int>(scales.size()), 6);
      const double share = shown > 0 ? 0.78 / shown : 0.78;
      std::vector<Column> columns{{ProgressReport::tr("Date"), 0.22}};
      for (int i = 0; i < shown; ++i)
        columns.push_back(
            {qs(scales[i]).replace(QLatin1Char('_'), QLatin1Char(' ')), share, Qt::AlignRight});
      std::vector<QStringList> rows;
      for (const ReportScore& s : in.history) {
        QStringList cells{ui::date_text(s.at_ms)};
        for (int i = 0; i < shown; ++i) {
          const auto it = std::find_if(s.scores.begin(), s.scores.end(),
                                       [&](const auto& p) { return p.first == scales[i]; });
          cells << (it == s.scores.end() ? QStringLiteral("–") : number(it->second, 2));
        }
        rows.push_back(cells);
      }
      table(columns, rows);
      if (static_cast<int>(scales.size()) > shown) {
        paragraph(ProgressReport::tr("%1 further scales are in the CSV and FHIR exports.")
                      .arg(scales.size() - shown),
                  small_);
      }
    }
  }

  void clinician_section() {
    heading(ProgressReport::tr("Assessment and plan"));
    box(ProgressReport::tr("Assessment"), model_.request.assessment, 5);
    box(ProgressReport::tr("Plan"), model_.request.plan, 5);
    const double lh = line_height(body_);
    ensure(lh * 4);
    y_ += lh;
    const double field = width_ / 4;
    const QString fields[] = {ProgressReport::tr("Name: %1").arg(model_.request.signer_name),
                              ProgressReport::tr("Role: %1").arg(model_.request.signer_role),
                              ProgressReport::tr("Date:"), ProgressReport::tr("Signature:")};
    if (painter_) {
      painter_->setFont(body_);
      for (int i = 0; i < 4; ++i) {
        const double x = i * field;
        painter_->drawLine(QPointF(x + mm(1), y_ + lh * 1.6),
                           QPointF(x + field - mm(3), y_ + lh * 1.6));
        painter_->drawText(QRectF(x + mm(1), y_ + lh * 1.8, field - mm(4), lh), Qt::AlignLeft,
                           fields[i]);
      }
    }
    y_ += lh * 3;
  }

  QPdfWriter& writer_;
  const ReportModel& model_;
  const ReportProgress& progress_;
  int total_steps_ = 0;
  int steps_done_ = 0;
  QFont body_, small_, bold_, heading_, title_;
  double width_ = 0, height_ = 0;
  QPainter* painter_ = nullptr;
  int total_pages_ = 0;
  int page_ = 0;
  double y_ = 0;
};

}  // namespace

Result<RenderedReport> render_report_pdf(const ReportModel& model, const ReportProgress& progress) {
  RenderedReport out;
  QBuffer buffer(&out.pdf);
  buffer.open(QIODevice::WriteOnly);
  {
    QPdfWriter writer(&buffer);
    writer.setResolution(kDpi);
    writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                     QMarginsF(15, 12, 15, 12), QPageLayout::Millimeter));
    writer.setTitle(ProgressReport::tr("Progress report of %1").arg(qs(model.pseudonym)));
    writer.setCreator(QStringLiteral("EgoReach ") + model.product_version);
    int steps = 4;  // the charts
    steps += static_cast<int>(model.sessions.size() + model.jnds.size());
    for (const ReportInstrument& in : model.instruments)
      steps += static_cast<int>(in.history.size());
    // The counting pass reports the first half of the progress, the painting pass the rest.
    const ReportProgress half = [&](int done, int) {
      if (progress)
        progress(done, 2 * steps);
    };
    const int pages = Layout(writer, model, half, steps).run(nullptr, 0);
    QPainter painter;
    if (!painter.begin(&writer))
      return make_error("cannot start the PDF of the progress report");
    painter.setRenderHint(QPainter::Antialiasing);
    const ReportProgress second = [&](int done, int) {
      if (progress)
        progress(steps + done, 2 * steps);
    };
    const int painted = Layout(writer, model, second, steps).run(&painter, pages);
    if (!painter.end())
      return make_error("cannot finish the PDF of the progress report");
    if (painted != pages)
      return make_error("the progress report's pages changed between counting and painting");
    out.pages = pages;
  }
  return out;
}

}  // namespace egoreach::report
