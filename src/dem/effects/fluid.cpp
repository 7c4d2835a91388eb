#include "effects/fluid.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "block_ranges.hpp"
#include "effects/fluid_blocks.hpp"
#include "geometry/polygon.hpp"
#include "simd.hpp"
#include "world.hpp"

namespace dem {

double submerged_disc_area(double r, double h) {
  if (h <= 0.0) return 0.0;
  if (h >= 2.0 * r) return kPi * r * r;
  const double c = r - h;  // centre height above the level
  return r * r * std::acos(c / r) - c * std::sqrt(h * (2.0 * r - h));
}

// Area and centroid of a convex polygon's part below y = level (Sutherland-Hodgman).
Clipped clip_below(const Vec2* v, int n, double level) {
  Vec2 out[2 * kMaxPolygonVertices + 2];
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const Vec2 p = v[k], q = v[(k + 1) % n];
    const bool pin = p.y < level, qin = q.y < level;
    if (pin) out[m++] = p;
    if (pin != qin) {
      const double t = (level - p.y) / (q.y - p.y);
      out[m++] = {p.x + t * (q.x - p.x), level};
    }
  }
  Clipped c;
  if (m < 3) return c;
  double a2 = 0.0;
  Vec2 s{};
  for (int k = 0; k < m; ++k) {
    const Vec2 p = out[k], q = out[(k + 1) % m];
    const double cr = cross(p, q);
    a2 += cr;
    s += (p + q) * cr;
  }
  if (a2 == 0.0) return c;
  c.area = std::abs(0.5 * a2);
  c.centroid = s / (3.0 * a2);
  return c;
}

FluidStage::FluidStage(const World& w)
    : f_(*w.scene.fluid), x4_(simd_lanes() >= 4 ? fluid_blocks_x4_kernel() : nullptr) {
  name_ = std::string("pore fluid (") + to_string(f_.drag) + " drag)";
}

void FluidStage::run(World& w) {
  BlockArrays& B = w.s.blocks;
  const std::size_t n = B.size();
  diss_.assign(n, 0.0);
  work_.assign(n, 0.0);
  FluidArrays a{};
  a.rad = B.radius.data(), a.x = B.x.data(), a.y = B.y.data();
  a.vx = B.vx.data(), a.vy = B.vy.data(), a.spin = B.spin.data();
  a.shape = B.shape.data(), a.vertices = w.poly_world.data(), a.offset = w.s.shapes.offset.data();
  a.fx = B.fx.data(), a.fy = B.fy.data(), a.tq = B.torque.data();
  a.diss = diss_.data(), a.work = work_.data();
  a.g = w.scene.settings.gravity, a.vf = f_.velocity;
  a.rho = f_.density, a.level = f_.level, a.L = w.scene.settings.thickness, a.dt = w.dt;
  a.quad = f_.drag == DragLaw::Linear ? 0.0 : 0.5 * a.rho * f_.cd * a.L;  // times D |u|
  a.lin = f_.drag == DragLaw::Quadratic ? 0.0 : f_.linear * f_.viscosity * a.L;
  // Each block's result is its own (the four-lane loop gives the scalar bits), so the ranges and
  // their threads change nothing: the other per-block loops' ranges (block_ranges.hpp), on as many
  // threads as the contact stage.
  const FluidRange loop = x4_ ? x4_ : fluid_blocks;
  const BlockRanges ranges = block_ranges(w);
#pragma omp parallel num_threads(ranges.count) if (ranges.count > 1)
  for_my_ranges(ranges, omp_get_thread_num(), omp_get_num_threads(),
                [&](std::size_t b, std::size_t e) { loop(a, b, e); });
  double diss = 0.0, work = 0.0;
  for (std::size_t k = 0; k < n; ++k) diss += diss_[k], work += work_[k];
  w.s.energy.dissipated += diss;
  w.s.energy.boundary_work += work;
}

}  // namespace dem
