#include "report/report_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QDateTime>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

namespace egoreach::report {

std::vector<double> round_ticks(double low, double high, int wanted) {
  const double raw = (high - low) / std::max(wanted - 1, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw)
      break;
  }
  // From the round value at or below `low` to the one at or above `high`.
  const double first = std::floor(low / step + 1e-9) * step;
  const double last = std::ceil(high / step - 1e-9) * step;
  std::vector<double> ticks;
  for (double v = first; v <= last + step * 1e-9; v += step)
    ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return ticks;
}

void draw_chart(QPainter& painter, const QRectF& area, const ChartSpec& spec,
                const QLocale& locale) {
  painter.save();
  const QFontMetricsF fm(painter.font(), painter.device());
  const double line = fm.height();

  // The y range: the data's, widened to round ticks; a flat series gets +-1 around it.
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (const ChartSeries& s : spec.series) {
    for (const QPointF& p : s.points) {
      low = std::min(low, p.y());
      high = std::max(high, p.y());
    }
  }
  if (!std::isfinite(low)) {
    low = 0.0;
    high = 1.0;
  }
  if (high - low < 1e-9) {
    low -= 1.0;
    high += 1.0;
  }
  const std::vector<double> y_ticks = round_ticks(low, high, 5);
  low = std::min(low, y_ticks.front());
  high = std::max(high, y_ticks.back());
  const int decimals = [&] {
    const double step = y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : 1.0;
    return std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  }();

  double label_width = 0.0;
  for (const double t : y_ticks)
    label_width = std::max(label_width, fm.horizontalAdvance(locale.toString(t, 'f', decimals)));
  const QRectF plot(area.left() + label_width + line * 1.6, area.top() + line * 1.4,
                    area.width() - label_width - line * 2.2, area.height() - line * 4.2);
  const double x_span = std::max(spec.x_to_ms - spec.x_from_ms, 1.0);
  const auto to_device = [&](const QPointF& p) {
    return QPointF(plot.left() + (p.x() - spec.x_from_ms) / x_span * plot.width(),
                   plot.bottom() - (p.y() - low) / (high - low) * plot.height());
  };

  // Title, then the y label turned along the axis.
  QFont bold = painter.font();
  bold.setBold(true);
  painter.setFont(bold);
  painter.drawText(QRectF(area.left(), area.top(), area.width(), line), Qt::AlignLeft, spec.title);
  painter.setFont(QFont(painter.font().family(), painter.font().pointSize()));
  painter.save();
  painter.translate(area.left() + line * 0.2, plot.center().y());
  painter.rotate(-90);
  painter.drawText(QRectF(-plot.height() / 2, 0, plot.height(), line), Qt::AlignCenter,
                   spec.y_label);
  painter.restore();

  // Grid and ticks.
  const double hair = std::max(1.0, line / 40.0);
  painter.setPen(QPen(QColor(220, 220, 220), hair));
  for (const double t : y_ticks) {
    const double y = to_device({spec.x_from_ms, t}).y();
    painter.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
  }
  painter.setPen(QPen(Qt::black, hair));
  painter.drawRect(plot);
  for (const double t : y_ticks) {
    const double y = to_device({spec.x_from_ms, t}).y();
    painter.drawLine(QPointF(plot.left() - line * 0.25, y), QPointF(plot.left(), y));
    painter.drawText(
        QRectF(plot.left() - line * 0.4 - label_width, y - line / 2, label_width, line),
        Qt::AlignRight | Qt::AlignVCenter, locale.toString(t, 'f', decimals));
  }
  // Dated ticks at the start of days of the period (its first and last among them).
  const QDate first = QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(spec.x_from_ms)).date();
  const QDate last = QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(spec.x_to_ms) - 1).date();
  const qint64 days = std::max<qint64>(first.daysTo(last), 0);
  constexpr qint64 kDateTicks = 5;
  qint64 previous = -1;
  for (qint64 i = 0; i < kDateTicks; ++i) {
    const qint64 day = days * i / (kDateTicks - 1);
    if (day == previous)
      continue;
    previous = day;
    const QDate date = first.addDays(day);
    const double x =
        to_device({static_cast<double>(QDateTime(date, QTime(0, 0)).toMSecsSinceEpoch()), low}).x();
    painter.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() + line * 0.25));
    const QString text = locale.toString(date, QLocale::ShortFormat);
    const double w = fm.horizontalAdvance(text);
    const double left = std::clamp(x - w / 2, area.left(), area.right() - w);
    painter.drawText(QRectF(left, plot.bottom() + line * 0.3, w + 1, line), Qt::AlignLeft, text);
  }

  // The series, then the legend below the axis.
  double legend_x = plot.left();
  const double legend_y = plot.bottom() + line * 1.5;
  for (const ChartSeries& s : spec.series) {
    painter.setPen(QPen(s.color, hair * 3));
    painter.setBrush(s.color);
    if (s.joined && s.points.size() > 1) {
      QPainterPath path(to_device(s.points.front()));
      for (std::size_t i = 1; i < s.points.size(); ++i)
        path.lineTo(to_device(s.points[i]));
      painter.setBrush(Qt::NoBrush);
      painter.drawPath(path);
      painter.setBrush(s.color);
    }
    const double r = line * 0.15;
    for (const QPointF& p : s.points)
      painter.drawEllipse(to_device(p), r, r);
    painter.drawRect(QRectF(legend_x, legend_y + line * 0.35, line * 0.6, line * 0.3));
    painter.setPen(Qt::black);
    const QRectF text(legend_x + line * 0.8, legend_y, fm.horizontalAdvance(s.name) + 1, line);
    painter.drawText(text, Qt::AlignLeft | Qt::AlignVCenter, s.name);
    legend_x = text.right() + line;
  }
  painter.restore();
}

}  // namespace egoreach::report
