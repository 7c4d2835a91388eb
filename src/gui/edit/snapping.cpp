// Grid and vertex snapping (see snapping.hpp).
#include "snapping.hpp"

#include <cmath>
#include <limits>

namespace sand::gui {

double grid_step(const SnapOptions& o, const Camera& cam) {
  if (o.grid_step > 0.0) return o.grid_step;
  const double raw = 20.0 / cam.scale;  // m per 20 pixels
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}

dem::Vec2 snap(dem::Vec2 p, const dem::Scene& scene, const Camera& cam, const SnapOptions& o,
               bool* snapped) {
  if (snapped) *snapped = false;
  if (o.vertices) {
    const double tol = o.pixels / cam.scale;
    double best = tol * tol;
    dem::Vec2 hit = p;
    bool found = false;
    auto try_point = [&](dem::Vec2 q) {
      const double d = dem::norm2(q - p);
      if (d <= best) best = d, hit = q, found = true;
    };
    for (const dem::WallSpec& w : scene.walls) {
      for (const dem::Vec2& q : w.points) try_point(q);
      if (w.kind == dem::WallKind::Arc) {
        try_point(w.center);
        for (double deg : {w.from_deg, w.to_deg}) {
          const double a = deg * M_PI / 180.0;
          try_point(w.center + dem::Vec2{std::cos(a), std::sin(a)} * w.radius);
        }
      }
    }
    for (const dem::BlockSpec& b : scene.blocks) {
      if (b.kind == dem::BlockKind::Disc) try_point(b.position);
      for (const dem::Vec2& q : b.vertices) try_point(q);
    }
    if (found) {
      if (snapped) *snapped = true;
      return hit;
    }
  }
  if (o.grid) {
    const double h = grid_step(o, cam);
    if (snapped) *snapped = true;
    return {std::round(p.x / h) * h, std::round(p.y / h) * h};
  }
  return p;
}

}  // namespace sand::gui
