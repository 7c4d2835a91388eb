// PNG through render_image, SVG through render_painter on sand_plot's SvgDevice.
#include "view_export.hpp"

#include <QImage>
#include <QPainter>

#include "plot/svg_device.hpp"
#include "renderer.hpp"

namespace sand::gui {

bool export_png(const QString& path, const Frame& f, const Camera& cam, const DrawOptions& o,
                const Overlay& ov) {
  QImage img(cam.width, cam.height, QImage::Format_RGB32);
  render_image(img, f, cam, o, ov);
  return img.save(path, "PNG");
}

bool export_svg(const QString& path, const Frame& f, const Camera& cam, const DrawOptions& o,
                const Overlay& ov) {
  sand::plot::SvgDevice dev(path, QSize(cam.width, cam.height));
  {
    QPainter p(&dev);
    render_painter(p, f, cam, o, ov);
  }
  return dev.ok();
}

}  // namespace sand::gui
