// The layers of the view besides the discs: polygons, orientation marks, contact links and
// force chains, displacement, velocity and resultant-force arrows, walls, highlights, legend.
// Everything is batched (one drawLines call per pen) and culled to the view; links and arrows
// are thinned to a budget when there are more than the eye can tell apart.
#include "render_layers.hpp"

#include <QCoreApplication>
#include <QFontMetrics>
#include <QLinearGradient>
#include <algorithm>
#include <cmath>

namespace sand::gui::layers {

namespace {

bool inside(const dem::Box& b, double x, double y) {
  return x >= b.lo.x && x <= b.hi.x && y >= b.lo.y && y <= b.hi.y;
}

QPen line_pen(QColor c, double w) {
  QPen pen(c, w);
  pen.setCapStyle(Qt::RoundCap);
  pen.setJoinStyle(Qt::RoundJoin);
  return pen;
}

// One-pixel lines for batches of thousands: QPainter's cosmetic stroker is an order of
// magnitude faster than stroking a line of width 1.2 with round caps.
QPen hairline(QColor c) {
  QPen pen(c, 1.0);
  pen.setCosmetic(true);
  pen.setCapStyle(Qt::FlatCap);
  return pen;
}

// At most one block per cell of `cell` pixels (the first one found): arrows and displacement
// lines stay readable and evenly spread however many blocks are in view.
std::vector<int> thin(const Frame& f, const Camera& cam, const std::vector<int>& vis, int cell) {
  const int nx = cam.width / cell + 1, ny = cam.height / cell + 1;
  std::vector<std::uint8_t> taken(static_cast<std::size_t>(nx) * ny, 0);
  std::vector<int> out;
  for (int k : vis) {
    const QPointF c = cam.to_pixel(f.x[k], f.y[k]);
    const int i = static_cast<int>(c.x()) / cell, j = static_cast<int>(c.y()) / cell;
    if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
    std::uint8_t& t = taken[static_cast<std::size_t>(j) * nx + i];
    if (!t) t = 1, out.push_back(k);
  }
  return out;
}

// Arrows from each (thinned) visible block's centre along (ax, ay), the longest ~28 pixels.
void arrows(QPainter& p, const Frame& f, const Camera& cam, const std::vector<int>& vis,
            const std::vector<double>& ax, const std::vector<double>& ay, QColor colour) {
  const double ref = robust_max(ax, ay);
  if (!(ref > 0.0)) return;
  const double max_px = 28.0, k = max_px / ref;
  const std::vector<int> some = thin(f, cam, vis, 14);
  std::vector<QLineF> lines;
  lines.reserve(3 * some.size());
  for (int b : some) {
    double dx = ax[b] * k, dy = -ay[b] * k;  // pixels, y down
    double len = std::hypot(dx, dy);
    if (!(len >= 1.5)) continue;
    if (len > 2.5 * max_px) dx *= 2.5 * max_px / len, dy *= 2.5 * max_px / len, len = 2.5 * max_px;
    const QPointF a = cam.to_pixel(f.x[b], f.y[b]), t(a.x() + dx, a.y() + dy);
    lines.emplace_back(a, t);
    const double h = std::min(6.0, 0.35 * len), ux = dx / len, uy = dy / len;
    lines.emplace_back(
        t, QPointF(t.x() - h * (ux * 0.87 - uy * 0.5), t.y() - h * (uy * 0.87 + ux * 0.5)));
    lines.emplace_back(
        t, QPointF(t.x() - h * (ux * 0.87 + uy * 0.5), t.y() - h * (uy * 0.87 - ux * 0.5)));
  }
  p.setPen(hairline(colour));
  p.setRenderHint(QPainter::Antialiasing, lines.size() < 6000);
  p.drawLines(lines.data(), static_cast<int>(lines.size()));
  p.setRenderHint(QPainter::Antialiasing, true);
}

}  // namespace

std::vector<int> visible_blocks(const Frame& f, const Camera& cam) {
  const dem::Box v = cam.visible();
  std::vector<int> out;
  out.reserve(f.size());
  for (std::size_t k = 0; k < f.size(); ++k) {
    const double r = f.radius[k];
    if (f.x[k] + r >= v.lo.x && f.x[k] - r <= v.hi.x && f.y[k] + r >= v.lo.y &&
        f.y[k] - r <= v.hi.y)
      out.push_back(static_cast<int>(k));
  }
  return out;
}

void polygons(QPainter& p, const Frame& f, const Camera& cam, const std::vector<int>& vis,
              const Colouring& c) {
  if (!f.shapes) return;
  QPolygonF poly;
  for (int k : vis) {
    if (f.kind[k] != static_cast<std::uint8_t>(dem::BlockKind::Polygon)) continue;
    if (f.id[k] >= static_cast<int>(f.shapes->size())) continue;
    const auto& shape = (*f.shapes)[f.id[k]];
    if (shape.empty()) continue;
    const double cs = std::cos(f.angle[k]), sn = std::sin(f.angle[k]);
    poly.resize(static_cast<int>(shape.size()));
    for (std::size_t i = 0; i < shape.size(); ++i)
      poly[static_cast<int>(i)] = cam.to_pixel(f.x[k] + cs * shape[i].x - sn * shape[i].y,
                                               f.y[k] + sn * shape[i].x + cs * shape[i].y);
    const QColor fill = QColor::fromRgb(c.table[c.index[k]]);
    p.setBrush(fill);
    p.setPen(line_pen(fill.darker(160), 1.0));
    p.drawPolygon(poly);
  }
}

void orientation_marks(QPainter& p, const Frame& f, const Camera& cam,
                       const std::vector<int>& vis) {
  std::vector<QLineF> lines;
  for (int k : vis) {
    const double r = f.radius[k] * cam.scale;
    if (r < 3.0) continue;  // too small to read
    const QPointF c = cam.to_pixel(f.x[k], f.y[k]);
    lines.emplace_back(c, QPointF(c.x() + 0.85 * r * std::cos(f.angle[k]),
                                  c.y() - 0.85 * r * std::sin(f.angle[k])));
  }
  p.setPen(hairline(QColor(20, 20, 20, 150)));
  p.setRenderHint(QPainter::Antialiasing, lines.size() < 6000);
  p.drawLines(lines.data(), static_cast<int>(lines.size()));
  p.setRenderHint(QPainter::Antialiasing, true);
}

int links(QPainter& p, const Frame& f, const Camera& cam, const DrawOptions& o) {
  const dem::Box v = cam.visible();
  std::vector<int> vis;
  for (std::size_t k = 0; k < f.links.size(); ++k) {
    const Link& l = f.links[k];
    if (inside(v, l.x1, l.y1) || inside(v, l.x2, l.y2)) vis.push_back(static_cast<int>(k));
  }
  const std::size_t stride = vis.size() > static_cast<std::size_t>(o.link_budget)
                                 ? vis.size() / std::max(1, o.link_budget) + 1
                                 : 1;
  std::vector<QLineF> lines;
  lines.reserve(vis.size() / stride + 1);
  for (std::size_t q = 0; q < vis.size(); q += stride) {
    const Link& l = f.links[vis[q]];
    lines.emplace_back(cam.to_pixel(l.x1, l.y1), cam.to_pixel(l.x2, l.y2));
  }
  p.setRenderHint(QPainter::Antialiasing, lines.size() < 6000);
  p.setPen(hairline(QColor(40, 40, 40, 170)));
  p.drawLines(lines.data(), static_cast<int>(lines.size()));
  p.setRenderHint(QPainter::Antialiasing, true);
  return static_cast<int>(lines.size());
}

int force_chains(QPainter& p, const Frame& f, const Camera& cam, const DrawOptions& o) {
  if (!(f.max_fn > 0.0)) return 0;
  // Width proportional to the normal force, in 8 classes (one batch each); the widest is about
  // a typical disc diameter. Beyond the budget the weakest classes are left out.
  constexpr int kClasses = 8;
  double rsum = 0.0;
  const std::size_t step = std::max<std::size_t>(1, f.size() / 1000);
  int rn = 0;
  for (std::size_t k = 0; k < f.size(); k += step) rsum += f.radius[k], ++rn;
  const double wmax = std::clamp(rn ? 1.6 * rsum / rn * cam.scale : 4.0, 1.5, 14.0);
  const dem::Box v = cam.visible();
  std::vector<QLineF> cls[kClasses];
  for (const Link& l : f.links) {
    if (l.fn <= 0.0 || !(inside(v, l.x1, l.y1) || inside(v, l.x2, l.y2))) continue;
    const int c =
        std::clamp(static_cast<int>(std::ceil(kClasses * l.fn / f.max_fn)) - 1, 0, kClasses - 1);
    cls[c].emplace_back(cam.to_pixel(l.x1, l.y1), cam.to_pixel(l.x2, l.y2));
  }
  int lowest = 0, total = 0;
  for (int c = 0; c < kClasses; ++c) total += static_cast<int>(cls[c].size());
  while (lowest < kClasses - 1 && total > o.link_budget)
    total -= static_cast<int>(cls[lowest++].size());
  for (int c = lowest; c < kClasses; ++c) {
    p.setPen(line_pen(QColor(90, 20, 20, 200), wmax * (c + 1) / kClasses));
    p.drawLines(cls[c].data(), static_cast<int>(cls[c].size()));
  }
  return total;
}

void displacements(QPainter& p, const Frame& f, const Camera& cam, const std::vector<int>& vis) {
  std::vector<QLineF> lines;
  for (int k : thin(f, cam, vis, 6))
    lines.emplace_back(cam.to_pixel(f.x0[k], f.y0[k]), cam.to_pixel(f.x[k], f.y[k]));
  p.setPen(hairline(QColor(30, 120, 50, 190)));
  p.setRenderHint(QPainter::Antialiasing, lines.size() < 6000);
  p.drawLines(lines.data(), static_cast<int>(lines.size()));
  p.setRenderHint(QPainter::Antialiasing, true);
}

void velocities(QPainter& p, const Frame& f, const Camera& cam, const std::vector<int>& vis) {
  arrows(p, f, cam, vis, f.vx, f.vy, QColor(20, 70, 170, 220));
}

void resultants(QPainter& p, const Frame& f, const Camera& cam, const std::vector<int>& vis) {
  arrows(p, f, cam, vis, f.fx, f.fy, QColor(200, 30, 30, 220));
}

void walls(QPainter& p, const Frame& f, const Camera& cam, const Overlay& ov) {
  p.setBrush(Qt::NoBrush);
  for (const WallLine& w : f.walls) {
    QPolygonF line;
    line.reserve(static_cast<int>(w.points.size()));
    for (const dem::Vec2& q : w.points) line.append(cam.to_pixel(q.x, q.y));
    const bool sel = w.id == ov.selected_wall;
    p.setPen(line_pen(sel ? QColor(255, 140, 0) : QColor(50, 50, 55), sel ? 5.0 : 2.5));
    p.drawPolyline(line);
  }
}

void overlay(QPainter& p, const Frame& f, const Camera& cam, const Overlay& ov) {
  p.setBrush(Qt::NoBrush);
  if (ov.path.size() > 1) {
    QPolygonF line;
    for (const dem::Vec2& q : ov.path) line.append(cam.to_pixel(q.x, q.y));
    p.setPen(line_pen(QColor(230, 0, 160, 220), 2.0));
    p.drawPolyline(line);
  }
  auto ring = [&](int id, QColor c, double extra, bool cross) {
    const int k = id >= 0 ? f.index_of(id) : -1;
    if (k < 0) return;
    const QPointF centre = cam.to_pixel(f.x[k], f.y[k]);
    const double r = std::max(f.radius[k] * cam.scale + extra, 6.0);
    p.setPen(line_pen(c, 2.5));
    p.drawEllipse(centre, r, r);
    if (cross) {
      p.drawLine(QPointF(centre.x() - 2 * r, centre.y()), QPointF(centre.x() - r, centre.y()));
      p.drawLine(QPointF(centre.x() + r, centre.y()), QPointF(centre.x() + 2 * r, centre.y()));
      p.drawLine(QPointF(centre.x(), centre.y() - 2 * r), QPointF(centre.x(), centre.y() - r));
      p.drawLine(QPointF(centre.x(), centre.y() + r), QPointF(centre.x(), centre.y() + 2 * r));
    }
  };
  ring(ov.selected_block, QColor(0, 170, 220), 2.0, false);
  ring(ov.tracked, QColor(230, 0, 160), 3.0, false);
  ring(ov.highlighted, QColor(230, 20, 20), 5.0, true);
}

void legend(QPainter& p, const Frame& f, const Camera& cam, const DrawOptions& o,
            const Colouring& c) {
  const QFontMetrics fm(p.font());
  const int pad = 6, lh = fm.height();
  const QColor ink(30, 30, 30);
  const QColor paper(255, 255, 255, 215);
  // Colour key, bottom left.
  QString title;
  std::vector<std::pair<QColor, QString>> swatches;
  if (o.colour == ColourMode::Speed) {
    title = QCoreApplication::translate("sand", "speed (m/s)");
  } else if (o.colour == ColourMode::Material) {
    title = QCoreApplication::translate("sand", "material");
    for (std::size_t m = 0; m < c.table.size() && m < 8; ++m)
      swatches.emplace_back(QColor::fromRgb(c.table[m]),
                            m < f.material_names.size()
                                ? QString::fromStdString(f.material_names[m])
                                : QString::number(m));
  } else {
    title = QCoreApplication::translate("sand", "bands by initial height %1 .. %2 m")
                .arg(c.strata_lo, 0, 'g', 3)
                .arg(c.strata_hi, 0, 'g', 3);
  }
  const int w = std::max(150, fm.horizontalAdvance(title) + 2 * pad);
  const int rows = o.colour == ColourMode::Material ? static_cast<int>(swatches.size()) : 1;
  const QRect box(8, cam.height - 8 - (2 + rows) * lh - pad, w, (1 + rows) * lh + 2 * pad);
  p.setPen(Qt::NoPen);
  p.setBrush(paper);
  p.drawRect(box);
  p.setPen(ink);
  p.drawText(box.left() + pad, box.top() + pad + fm.ascent(), title);
  const int y = box.top() + pad + lh;
  if (o.colour == ColourMode::Speed) {
    const QRect bar(box.left() + pad, y + 2,
                    w - 2 * pad - fm.horizontalAdvance(QStringLiteral("00000000")), lh - 4);
    for (int i = 0; i < bar.width(); ++i) {
      p.setPen(QColor::fromRgb(speed_colour((i + 0.5) / bar.width())));
      p.drawLine(bar.left() + i, bar.top(), bar.left() + i, bar.bottom());
    }
    p.setPen(ink);
    p.drawText(bar.right() + 4, y + fm.ascent(), QString::number(c.speed_max, 'g', 3));
  } else if (o.colour == ColourMode::Strata) {
    const int n = static_cast<int>(c.table.size()),
              bw = std::max(1, (w - 2 * pad) / std::max(1, n));
    for (int b = 0; b < n; ++b)
      p.fillRect(box.left() + pad + b * bw, y + 2, bw, lh - 4, QColor::fromRgb(c.table[b]));
  } else {
    for (std::size_t m = 0; m < swatches.size(); ++m) {
      const int yy = y + static_cast<int>(m) * lh;
      p.fillRect(box.left() + pad, yy + 2, lh - 4, lh - 4, swatches[m].first);
      p.setPen(ink);
      p.drawText(box.left() + pad + lh, yy + fm.ascent(), swatches[m].second);
    }
  }
  // Scale bar, bottom right: a round length of about 100 pixels.
  const double target = 100.0 / cam.scale;
  const double mag = std::pow(10.0, std::floor(std::log10(target)));
  double len = mag;
  for (double m : {2.0, 5.0, 10.0})
    if (m * mag <= target) len = m * mag;
  const int px = static_cast<int>(std::lround(len * cam.scale));
  const QString label = QStringLiteral("%1 m").arg(len, 0, 'g', 3);
  const int x1 = cam.width - 12, x0 = x1 - px, yb = cam.height - 12;
  p.setPen(Qt::NoPen);
  p.setBrush(paper);
  p.drawRect(QRect(x0 - pad, yb - lh - pad, px + 2 * pad, lh + pad + 4));
  p.setPen(line_pen(ink, 2.0));
  p.drawLine(x0, yb, x1, yb);
  p.drawLine(x0, yb - 4, x0, yb);
  p.drawLine(x1, yb - 4, x1, yb);
  p.drawText(x0 + (px - fm.horizontalAdvance(label)) / 2, yb - 4, label);
}

}  // namespace sand::gui::layers
