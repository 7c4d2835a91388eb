// LineChart: a plain chart of named curves (lines or markers) on value or log axes, built from
// plain data. Rationale: the probe plots of `sand-run --plots`, the plots scripts ask for
// (sand.plot) and the workbench's probe dock are all "some curves on two axes", so one builder
// serves them all and they look the same; sand_plot stays free of the engine's types.
#pragma once
#include <QList>
#include <QPointF>
#include <QString>
#include <QtCharts/QChart>
#include <memory>
#include <vector>

namespace sand::plot {

struct Curve {
  QString name;
  QList<QPointF> points;
  bool markers = false;  // scatter points instead of a line
};

struct ChartSpec {
  QString title, x_label, y_label;
  std::vector<Curve> curves;
  bool log_x = false, log_y = false;  // logarithmic axes (non-positive values are dropped)
};

std::unique_ptr<QChart> make_line_chart(const ChartSpec& spec);
// Replaces the curves of a chart made by make_line_chart (same number of curves or fewer).
void update_line_chart(QChart& chart, const ChartSpec& spec);

}  // namespace sand::plot
