// Polygon generation (see generate_polygons.hpp): lattice sites, obstacles binned in a grid.
#include "model/generate_polygons.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "geometry/closest_point.hpp"
#include "geometry/polygon.hpp"
#include "model/polygon_spec.hpp"
#include "model/shapes.hpp"
#include "model/wall_pieces.hpp"

namespace dem {

namespace {

// Blocks and wall pieces near the region, binned in cells of size h, to test a site's circle.
class Obstacles {
 public:
  Obstacles(const Scene& scene, const Box& region, double h, double r_min) : h_(h) {
    lo_ = region.lo - Vec2{h, h};
    const Vec2 hi = region.hi + Vec2{h, h};
    nx_ = std::max(1, static_cast<int>(std::ceil((hi.x - lo_.x) / h)));
    ny_ = std::max(1, static_cast<int>(std::ceil((hi.y - lo_.y) / h)));
    cells_.resize(static_cast<std::size_t>(nx_) * ny_);
    for (const BlockSpec& b : scene.blocks) {
      Vec2 c = b.position;
      double r = b.radius;
      if (b.kind == BlockKind::Polygon && !b.vertices.empty()) {  // a circle around all vertices
        c = Vec2{};
        for (const Vec2& v : b.vertices) c += v;
        c = c / static_cast<double>(b.vertices.size());
        r = 0.0;
        for (const Vec2& v : b.vertices) r = std::max(r, norm(v - c));
      }
      add({c - Vec2{r, r}, c + Vec2{r, r}}, static_cast<int>(circles_.size()));
      circles_.push_back({c, r});
    }
    if (!scene.walls.empty()) {
      const WallPieces wp = compile_walls(scene.walls, h, r_min);
      for (const WallPiece& p : wp.pieces) {
        add(p.bounds(), -1 - static_cast<int>(pieces_.size()));
        pieces_.push_back(p);
      }
    }
  }

  // Does the disc (c, R) overlap any obstacle?
  bool hits(Vec2 c, double R) const {
    const int x0 = cx(c.x - R), x1 = cx(c.x + R), y0 = cy(c.y - R), y1 = cy(c.y + R);
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix)
        for (int e : cells_[static_cast<std::size_t>(iy) * nx_ + ix]) {
          if (e >= 0) {
            const Circle& o = circles_[e];
            if (norm2(c - o.c) < (R + o.r) * (R + o.r)) return true;
          } else {
            const WallPiece& p = pieces_[-1 - e];
            const ClosestPoint q = p.kind == PieceKind::Segment
                                       ? closest_on_segment(c, p.a, p.b)
                                       : closest_on_arc(c, p.center, p.radius, p.a0, p.sweep);
            if (norm2(c - q.point) < R * R) return true;
          }
        }
    return false;
  }

 private:
  struct Circle {
    Vec2 c;
    double r;
  };
  void add(const Box& b, int e) {
    if (b.hi.x < lo_.x || b.hi.y < lo_.y || b.lo.x > lo_.x + nx_ * h_ || b.lo.y > lo_.y + ny_ * h_)
      return;
    for (int iy = cy(b.lo.y); iy <= cy(b.hi.y); ++iy)
      for (int ix = cx(b.lo.x); ix <= cx(b.hi.x); ++ix)
        cells_[static_cast<std::size_t>(iy) * nx_ + ix].push_back(e);
  }
  int cx(double x) const {
    return std::clamp(static_cast<int>(std::floor((x - lo_.x) / h_)), 0, nx_ - 1);
  }
  int cy(double y) const {
    return std::clamp(static_cast<int>(std::floor((y - lo_.y) / h_)), 0, ny_ - 1);
  }
  double h_;
  Vec2 lo_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> cells_;  // >= 0: circle index; < 0: -1 - piece index
  std::vector<Circle> circles_;
  std::vector<WallPiece> pieces_;
};

void check_spec(const Scene& scene, const PolygonGenerateSpec& g) {
  auto bad = [](const std::string& what, const std::string& key) { throw SceneError(what, key); };
  const Box& b = g.region;
  if (!(std::isfinite(b.lo.x) && std::isfinite(b.lo.y) && std::isfinite(b.hi.x) &&
        std::isfinite(b.hi.y)) ||
      !(b.hi.x > b.lo.x && b.hi.y > b.lo.y))
    bad("region must be {x0, y0, x1, y1} with x1 > x0 and y1 > y0", "region");
  if (!(g.vertices_min >= 3 && g.vertices_max >= g.vertices_min &&
        g.vertices_max <= kMaxPolygonVertices))
    bad("vertices must be {min, max} with 3 <= min <= max <= " +
            std::to_string(kMaxPolygonVertices),
        "vertices");
  if (!(std::isfinite(g.r_min) && std::isfinite(g.r_max) && g.r_min > 0.0 && g.r_max >= g.r_min))
    bad("radius must be > 0 (and min <= max)", "radius");
  if (g.material < 0 || g.material >= static_cast<int>(scene.materials.size()))
    bad("the material does not exist", "material");
  if (g.density_min >= 0.0 || g.density_max >= 0.0)
    if (!(std::isfinite(g.density_min) && std::isfinite(g.density_max) && g.density_min > 0.0 &&
          g.density_max >= g.density_min))
      bad("density must be > 0 (and min <= max)", "density");
  if (g.layout == Layout::Dense)
    bad("layout 'dense' is for discs; polygons take 'regular' or 'hexagonal'", "layout");
  if (!(std::isfinite(g.velocity.x) && std::isfinite(g.velocity.y)))
    bad("velocity must be finite", "velocity");
  const double sites = (b.hi.x - b.lo.x) / (2 * g.r_max) * ((b.hi.y - b.lo.y) / (2 * g.r_max));
  if (sites > 5e7) bad("the region would hold more than 5e7 polygons", "region");
}

}  // namespace

GenerateResult generate_polygons(Scene& scene, const PolygonGenerateSpec& g) {
  check_spec(scene, g);
  const double h = 2.0 * g.r_max;
  const Box& region = g.region;
  const bool hex = g.layout == Layout::Hexagonal;
  const double row_step = hex ? h * std::sqrt(3.0) / 2.0 : h;
  const int rows = static_cast<int>(std::floor((region.hi.y - region.lo.y - h) / row_step)) + 1;
  const Obstacles obstacles(scene, region, h, g.r_min);
  Rng rng(g.seed);
  GenerateResult res;
  res.first_id = static_cast<int>(scene.blocks.size());
  std::vector<BlockSpec> made;
  bool stop = false;
  for (int row = 0; row < rows && !stop; ++row) {
    const double shift = hex && (row % 2 == 1) ? 0.5 * h : 0.0;
    const int cols = static_cast<int>(std::floor((region.hi.x - region.lo.x - h - shift) / h)) + 1;
    for (int col = 0; col < cols; ++col) {
      if (g.count >= 0 && static_cast<long long>(made.size()) >= g.count) {
        stop = true;
        break;
      }
      const Vec2 c{region.lo.x + g.r_max + shift + col * h, region.lo.y + g.r_max + row * row_step};
      // Every site draws the same numbers, placed or not, so one rejection shifts nothing else.
      const int n =
          g.vertices_min + static_cast<int>(rng.next() % static_cast<std::uint64_t>(
                                                             g.vertices_max - g.vertices_min + 1));
      const double R = rng.uniform(g.r_min, g.r_max);
      const double phi = rng.uniform(0.0, 2.0 * kPi);
      std::vector<Vec2> v(n);
      for (int k = 0; k < n; ++k) {
        const double a = phi + 2.0 * kPi * (k + rng.uniform(-0.3, 0.3)) / n;
        double s, cs;
        sin_cos(a, s, cs);
        v[k] = c + Vec2{cs, s} * R;
      }
      const double rho = g.density_min > 0.0 ? rng.uniform(g.density_min, g.density_max) : -1.0;
      if (c.x + R > region.hi.x || c.y + R > region.hi.y || obstacles.hits(c, R)) continue;
      BlockSpec b;
      b.kind = BlockKind::Polygon;
      b.vertices = std::move(v);
      // As the Lua loader computes it, so a saved and reloaded scene is bit-identical.
      if (!set_polygon_geometry(b).empty()) continue;
      b.material = g.material;
      b.density = rho;
      b.velocity = g.velocity;
      b.source_line = g.source_line;
      made.push_back(std::move(b));
    }
  }
  if (g.count >= 0 && static_cast<long long>(made.size()) < g.count)
    throw SceneError("only " + std::to_string(made.size()) + " of the " + std::to_string(g.count) +
                         " polygons asked for fit in the region",
                     "count");
  for (BlockSpec& b : made) scene.add_block(std::move(b));
  res.count = static_cast<int>(made.size());
  return res;
}

}  // namespace dem
