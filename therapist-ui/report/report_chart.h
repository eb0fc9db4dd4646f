#pragma once
// A time chart of the progress report drawn with QPainter (no Qt Charts, no widgets): the
// x axis is calendar time over the report's period with dated ticks, the y axis a measure
// with its unit and round ticks (1, 2 or 5 x 10^k); each series is points joined by lines
// or left as marks, with a legend.

#include <vector>

#include <QColor>
#include <QLocale>
#include <QPointF>
#include <QRectF>
#include <QString>

class QPainter;

namespace egoreach::report {

struct ChartSeries {
  QString name;
  QColor color;
  std::vector<QPointF> points;  // x: UTC milliseconds since the epoch, y: in the chart's unit
  bool joined = true;           // false: marks only
};

struct ChartSpec {
  QString title;
  QString y_label;         // the measure and its unit, e.g. "gain (dB)"
  double x_from_ms = 0.0;  // the period shown
  double x_to_ms = 0.0;
  std::vector<ChartSeries> series;
};

// Round tick values (1, 2 or 5 x 10^k apart, about `wanted` of them) from the one at or
// below `low` to the one at or above `high`; low < high.
std::vector<double> round_ticks(double low, double high, int wanted);

// Draws `spec` in `area` (device units of the painter), its texts in `locale`.
void draw_chart(QPainter& painter, const QRectF& area, const ChartSpec& spec,
                const QLocale& locale);

}  // namespace egoreach::report
