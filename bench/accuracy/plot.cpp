// Line charts with markers on linear or logarithmic axes, rendered without a window.
#include "plot.hpp"

#include <QApplication>
#include <QtCharts/QChart>
#include <QtCharts/QLineSeries>
#include <QtCharts/QLogValueAxis>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "plot/chart_export.hpp"

namespace acc {

namespace {
QAbstractAxis* make_axis(bool log, const std::string& label, double lo, double hi) {
  if (log) {
    auto* a = new QLogValueAxis;
    a->setBase(10.0);
    a->setLabelFormat(QStringLiteral("%.0e"));
    a->setMinorTickCount(-1);
    a->setRange(std::pow(10.0, std::floor(std::log10(lo))),
                std::pow(10.0, std::ceil(std::log10(hi))));
    a->setTitleText(QString::fromStdString(label));
    return a;
  }
  auto* a = new QValueAxis;
  const double pad = 0.05 * (hi - lo > 0 ? hi - lo : std::abs(hi) + 1e-12);
  a->setRange(lo - pad, hi + pad);
  a->setLabelFormat(QStringLiteral("%.3g"));
  a->setTitleText(QString::fromStdString(label));
  return a;
}
}  // namespace

bool save_chart_png(const std::string& path, const ChartSpec& spec,
                    const std::vector<Series>& series) {
  // Qt Charts are widgets: a program without its own QApplication gets an offscreen one.
  static int argc = 1;
  static char name[] = "sand-bench";
  static char* argv[] = {name, nullptr};
  if (!QApplication::instance()) {
    setenv("QT_QPA_PLATFORM", "offscreen", 0);
    static QApplication app(argc, argv);
  }
  QChart chart;
  chart.setTitle(QString::fromStdString(spec.title));
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  std::vector<QLineSeries*> lines;
  for (const Series& s : series) {
    auto* line = new QLineSeries;
    line->setName(QString::fromStdString(s.name));
    line->setPointsVisible(true);
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      const double x = s.x[k], y = s.y[k];
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      if ((spec.log_x && x <= 0) || (spec.log_y && y <= 0)) continue;
      line->append(x, y);
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
    chart.addSeries(line);
    lines.push_back(line);
  }
  if (!std::isfinite(x0)) x0 = 1, x1 = 10, y0 = 1, y1 = 10;
  QAbstractAxis* ax = make_axis(spec.log_x, spec.x_label, x0, x1);
  QAbstractAxis* ay = make_axis(spec.log_y, spec.y_label, y0, y1);
  chart.addAxis(ax, Qt::AlignBottom);
  chart.addAxis(ay, Qt::AlignLeft);
  for (QLineSeries* l : lines) l->attachAxis(ax), l->attachAxis(ay);
  chart.legend()->setAlignment(Qt::AlignBottom);
  return sand::plot::save_chart(chart, QString::fromStdString(path), QSize(900, 560));
}

}  // namespace acc
