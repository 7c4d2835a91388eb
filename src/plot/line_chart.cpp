// LineChart: curves on shared axes, ranges fitted to the data with a small margin.
#include "plot/line_chart.hpp"

#include <QtCharts/QLineSeries>
#include <QtCharts/QLogValueAxis>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>
#include <limits>

namespace sand::plot {

namespace {
const QColor kColours[] = {QColor(0x1f, 0x77, 0xb4), QColor(0xd6, 0x27, 0x28),
                           QColor(0x2c, 0xa0, 0x2c), QColor(0xff, 0x7f, 0x0e),
                           QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b),
                           QColor(0xe3, 0x77, 0xc2), QColor(0x7f, 0x7f, 0x7f)};

QList<QPointF> usable(const Curve& c, const ChartSpec& s) {
  QList<QPointF> out;
  out.reserve(c.points.size());
  for (const QPointF& p : c.points) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
    if ((s.log_x && p.x() <= 0) || (s.log_y && p.y() <= 0)) continue;
    out.append(p);
  }
  return out;
}

void fit_axes(QChart& chart, const ChartSpec& s) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const Curve& c : s.curves)
    for (const QPointF& p : usable(c, s))
      x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()),
      y1 = std::max(y1, p.y());
  if (!(x1 >= x0)) x0 = s.log_x ? 1 : 0, x1 = s.log_x ? 10 : 1;
  if (!(y1 >= y0)) y0 = s.log_y ? 1 : 0, y1 = s.log_y ? 10 : 1;
  auto pad = [](double& lo, double& hi, bool log) {
    if (log) {
      lo /= 1.3, hi *= 1.3;
      return;
    }
    if (hi - lo <= 0) {
      const double d = std::abs(lo) > 0 ? 0.1 * std::abs(lo) : 1.0;
      lo -= d, hi += d;
    }
    const double d = 0.05 * (hi - lo);
    lo -= d, hi += d;
  };
  pad(x0, x1, s.log_x), pad(y0, y1, s.log_y);
  const auto h = chart.axes(Qt::Horizontal), v = chart.axes(Qt::Vertical);
  if (!h.isEmpty()) h.front()->setRange(x0, x1);
  if (!v.isEmpty()) v.front()->setRange(y0, y1);
}
}  // namespace

std::unique_ptr<QChart> make_line_chart(const ChartSpec& s) {
  auto chart = std::make_unique<QChart>();
  chart->setTitle(s.title);
  chart->legend()->setAlignment(Qt::AlignBottom);
  chart->legend()->setVisible(s.curves.size() > 1);
  QAbstractAxis* ax;
  QAbstractAxis* ay;
  if (s.log_x) {
    auto* a = new QLogValueAxis(chart.get());
    a->setLabelFormat("%g");
    ax = a;
  } else {
    ax = new QValueAxis(chart.get());
  }
  if (s.log_y) {
    auto* a = new QLogValueAxis(chart.get());
    a->setLabelFormat("%g");
    ay = a;
  } else {
    ay = new QValueAxis(chart.get());
  }
  ax->setTitleText(s.x_label);
  ay->setTitleText(s.y_label);
  chart->addAxis(ax, Qt::AlignBottom);
  chart->addAxis(ay, Qt::AlignLeft);
  int k = 0;
  for (const Curve& c : s.curves) {
    const QColor col = kColours[k++ % 8];
    QXYSeries* series;
    if (c.markers) {
      auto* sc = new QScatterSeries(chart.get());
      sc->setMarkerSize(8);
      sc->setColor(col);
      sc->setBorderColor(col);
      series = sc;
    } else {
      auto* l = new QLineSeries(chart.get());
      QPen pen(col);
      pen.setWidthF(1.8);
      l->setPen(pen);
      series = l;
    }
    series->setName(c.name);
    series->replace(usable(c, s));
    chart->addSeries(series);
    series->attachAxis(ax);
    series->attachAxis(ay);
  }
  fit_axes(*chart, s);
  return chart;
}

void update_line_chart(QChart& chart, const ChartSpec& s) {
  const auto list = chart.series();
  for (int k = 0; k < list.size() && k < static_cast<int>(s.curves.size()); ++k)
    if (auto* xy = qobject_cast<QXYSeries*>(list[k])) xy->replace(usable(s.curves[k], s));
  chart.setTitle(s.title);
  fit_axes(chart, s);
}

}  // namespace sand::plot
