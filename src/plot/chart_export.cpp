// Rendering a chart through a QGraphicsScene onto an image or an SvgDevice, restoring its geometry.
#include "plot/chart_export.hpp"

#include <QGraphicsScene>
#include <QPainter>
#include <QtCharts/QChart>

#include "plot/svg_device.hpp"

namespace sand::plot {

namespace {
// Paints the chart alone at `size` on `device`; restores its geometry and scene afterwards.
void paint_chart(QChart& chart, QPaintDevice& device, QSize size) {
  const QRectF old = chart.geometry();
  QGraphicsScene* own = chart.scene();
  QGraphicsScene local;
  if (!own) local.addItem(&chart);
  chart.resize(size);
  QGraphicsScene* sc = chart.scene();
  const QRectF src(chart.pos(), QSizeF(size));
  {
    QPainter p(&device);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(QRectF(QPointF(0, 0), QSizeF(size)), Qt::white);
    sc->render(&p, QRectF(QPointF(0, 0), QSizeF(size)), src);
  }
  if (!own)
    local.removeItem(&chart);
  else
    chart.setGeometry(old);
}
}  // namespace

QImage render_chart(QChart& chart, QSize size) {
  QImage img(size, QImage::Format_ARGB32_Premultiplied);
  img.fill(Qt::white);
  paint_chart(chart, img, size);
  return img;
}

bool save_chart(QChart& chart, const QString& path, QSize size) {
  if (path.endsWith(QLatin1String(".svg"), Qt::CaseInsensitive)) {
    SvgDevice dev(path, size);
    paint_chart(chart, dev, size);
    return dev.ok();
  }
  return render_chart(chart, size).save(path);
}

}  // namespace sand::plot
