// Polygon block geometry from world vertices (see polygon_spec.hpp).
#include "model/polygon_spec.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

std::string set_polygon_geometry(BlockSpec& b) {
  const std::size_t n = b.vertices.size();
  if (n < 3) return "a polygon needs at least 3 vertices";
  double area2 = 0.0, sign = 0.0;
  Vec2 c{};
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 p = b.vertices[k], q = b.vertices[(k + 1) % n], r = b.vertices[(k + 2) % n];
    const double cr = cross(p, q);
    area2 += cr;
    c += (p + q) * cr;
    const double turn = cross(q - p, r - q);
    if (turn != 0.0) {
      if (sign != 0.0 && (turn > 0.0) != (sign > 0.0)) return "the polygon must be convex";
      sign = turn;
    }
  }
  if (!(std::abs(area2) > 0.0) || !std::isfinite(area2)) return "the vertices enclose no area";
  b.position = c / (3.0 * area2);
  b.radius = 0.0;
  for (const Vec2& v : b.vertices) b.radius = std::max(b.radius, norm(v - b.position));
  return {};
}

std::vector<Vec2> rotated(const std::vector<Vec2>& v, Vec2 pivot, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<Vec2> out;
  out.reserve(v.size());
  for (const Vec2& p : v) {
    const Vec2 d = p - pivot;
    out.push_back(pivot + Vec2{c * d.x - s * d.y, s * d.x + c * d.y});
  }
  return out;
}

}  // namespace dem
