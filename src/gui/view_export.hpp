// Exporting the view as it is drawn: PNG through the image renderer, SVG through the QPainter
// renderer on sand_plot's SvgDevice (Qt Svg is not part of the base platform).
#pragma once
#include <QString>

#include "camera.hpp"
#include "draw_options.hpp"
#include "frame.hpp"

namespace sand::gui {

bool export_png(const QString& path, const Frame& f, const Camera& cam, const DrawOptions& o,
                const Overlay& ov);
bool export_svg(const QString& path, const Frame& f, const Camera& cam, const DrawOptions& o,
                const Overlay& ov);

}  // namespace sand::gui
