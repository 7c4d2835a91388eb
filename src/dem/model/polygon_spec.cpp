// Polygon block geometry from world vertices (see polygon_spec.hpp).
#include "model/polygon_spec.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/polygon.hpp"

namespace dem {

std::string set_polygon_geometry(BlockSpec& b) {
  // The engine's own validation and centroid (make_convex_polygon), so a polygon refused here
  // is exactly one the simulation would refuse, and the position is the engine's centre.
  ConvexPolygon shape;
  std::string why;
  if (!make_convex_polygon(b.vertices, 0.0, shape, why)) return why;
  b.position = shape.centroid;
  b.radius = shape.bounding_radius;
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
