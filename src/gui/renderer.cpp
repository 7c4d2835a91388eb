// The two render paths: blocks drawn by the span rasteriser or by QPainter, then the shared
// layers in a fixed order (links under arrows, walls and highlights on top).
#include "renderer.hpp"

#include <algorithm>
#include <cmath>

#include "disc_raster.hpp"
#include "palette.hpp"
#include "render_layers.hpp"

namespace sand::gui {

namespace {

QRgb darker(QRgb c) {
  return qRgb(qRed(c) * 3 / 5, qGreen(c) * 3 / 5, qBlue(c) * 3 / 5);
}

bool is_disc(const Frame& f, int k) {
  return f.kind[k] == static_cast<std::uint8_t>(dem::BlockKind::Disc) || !f.shapes ||
         f.id[k] >= static_cast<int>(f.shapes->size()) || (*f.shapes)[f.id[k]].empty();
}

// Everything after the discs, the same for both paths.
RenderStats finish(QPainter& p, const Frame& f, const Camera& cam, const DrawOptions& o,
                   const Overlay& ov, const std::vector<int>& vis, const Colouring& col) {
  RenderStats st;
  st.blocks_drawn = o.blocks ? static_cast<int>(vis.size()) : 0;
  p.setRenderHint(QPainter::Antialiasing, true);
  if (o.blocks) layers::polygons(p, f, cam, vis, col);
  if (o.blocks && o.orientation) layers::orientation_marks(p, f, cam, vis);
  if (o.links) st.links_drawn += layers::links(p, f, cam, o);
  if (o.force_chains) st.links_drawn += layers::force_chains(p, f, cam, o);
  if (o.displacements) layers::displacements(p, f, cam, vis);
  if (o.velocities) layers::velocities(p, f, cam, vis);
  if (o.resultants) layers::resultants(p, f, cam, vis);
  if (o.walls) layers::walls(p, f, cam, ov);
  layers::overlay(p, f, cam, ov);
  if (o.legend) layers::legend(p, f, cam, o, col);
  return st;
}

}  // namespace

RenderStats render_image(QImage& img, const Frame& f, const Camera& cam, const DrawOptions& o,
                         const Overlay& ov) {
  img.fill(kBackground);
  const std::vector<int> vis = layers::visible_blocks(f, cam);
  const Colouring col = colour_blocks(f, o);
  if (o.blocks) {
    DiscCanvas canvas(img);
    std::vector<QRgb> edge(col.table.size());
    for (std::size_t c = 0; c < edge.size(); ++c) edge[c] = darker(col.table[c]);
    for (int k : vis) {
      if (!is_disc(f, k)) continue;
      const QPointF c = cam.to_pixel(f.x[k], f.y[k]);
      canvas.fill_disc(c.x(), c.y(), f.radius[k] * cam.scale, col.table[col.index[k]],
                       edge[col.index[k]]);
    }
  }
  QPainter p(&img);
  return finish(p, f, cam, o, ov, vis, col);
}

RenderStats render_painter(QPainter& p, const Frame& f, const Camera& cam, const DrawOptions& o,
                           const Overlay& ov) {
  p.save();
  p.fillRect(QRectF(0, 0, cam.width, cam.height), QColor::fromRgb(kBackground));
  const std::vector<int> vis = layers::visible_blocks(f, cam);
  const Colouring col = colour_blocks(f, o);
  if (o.blocks) {
    // One batch per colour: sort the visible discs by colour index (counting sort).
    std::vector<int> start(col.table.size() + 1, 0);
    for (int k : vis) ++start[col.index[k] + 1];
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    std::vector<int> order(vis.size());
    std::vector<int> at(start.begin(), start.end() - 1);
    for (int k : vis) order[at[col.index[k]]++] = k;
    p.setRenderHint(QPainter::Antialiasing, true);
    std::vector<QPointF> dots;
    for (std::size_t c = 0; c + 1 < start.size(); ++c) {
      if (start[c] == start[c + 1]) continue;
      const QColor fill = QColor::fromRgb(col.table[c]);
      p.setBrush(fill);
      QPen edge(QColor::fromRgb(darker(col.table[c])));
      edge.setWidthF(1.0);
      dots.clear();
      for (int q = start[c]; q < start[c + 1]; ++q) {
        const int k = order[q];
        if (!is_disc(f, k)) continue;
        const double r = f.radius[k] * cam.scale;
        const QPointF centre = cam.to_pixel(f.x[k], f.y[k]);
        if (r < 0.7) {
          dots.push_back(centre);
          continue;
        }
        p.setPen(r >= 3.0 ? edge : QPen(Qt::NoPen));
        p.drawEllipse(centre, r, r);
      }
      if (!dots.empty()) {
        p.setPen(QPen(fill, 1.0));
        p.drawPoints(dots.data(), static_cast<int>(dots.size()));
      }
    }
  }
  const RenderStats st = finish(p, f, cam, o, ov, vis, col);
  p.restore();
  return st;
}

}  // namespace sand::gui
