// The pore fluid stage's loop over a range of blocks (effects/fluid.hpp has the laws), in a
// header so that tests/test_block_loops.cpp can hold the four-lane loop (fluid_x4.cpp) against
// the scalar one. Each block's buoyancy and drag go into its force (and, for a polygon cut by
// the surface, its torque); its dissipated energy and boundary work into per-block slots that
// the stage sums in block order, so which loop or thread ran a block changes no result.
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "geometry/vec2.hpp"

namespace dem {

// Area of a disc of radius r below a level at height h above its lowest point (m^2).
double submerged_disc_area(double r, double h);

// Area and centroid of a convex polygon's part below y = level (fluid.cpp).
struct Clipped {
  double area = 0.0;
  Vec2 centroid;
};
Clipped clip_below(const Vec2* v, int n, double level);

// What the loop reads and writes, as values (passed by value).
struct FluidArrays {
  const double *rad, *x, *y, *vx, *vy, *spin;
  const std::int32_t* shape;   // < 0: a disc
  const Vec2* vertices;        // polygons' world vertices (contact stage), by shape offset
  const std::int32_t* offset;  // shape s: vertices [offset[s], offset[s + 1])
  double *fx, *fy, *tq;
  double *diss, *work;                  // J, per block (left untouched above the surface)
  Vec2 g, vf;                           // m/s^2 gravity, m/s the fluid's velocity
  double rho, level, quad, lin, L, dt;  // quad: 1/2 rho Cd L (times D |u|); lin: k mu L
};

// Block k (the stage's law, fluid.hpp).
inline void fluid_block(const FluidArrays& a, std::size_t k) {
  const double r = a.rad[k];
  if (a.y[k] - r >= a.level) return;  // above the surface (a polygon's bounding circle too)
  double area, sub;
  Vec2 lever{};  // from the centre of mass to the centre of buoyancy
  const std::int32_t s = a.shape[k];
  if (s < 0) {
    area = kPi * r * r;
    sub = submerged_disc_area(r, a.level - (a.y[k] - r));
  } else {
    const Vec2* v = a.vertices + a.offset[s];
    const int nv = a.offset[s + 1] - a.offset[s];
    area = clip_below(v, nv, std::numeric_limits<double>::infinity()).area;
    const Clipped c = clip_below(v, nv, a.level);
    sub = c.area;
    lever = c.centroid - Vec2{a.x[k], a.y[k]};
  }
  if (!(sub > 0.0)) return;
  const double frac = sub / area;
  const Vec2 fb = a.g * (-a.rho * sub * a.L);
  const Vec2 v{a.vx[k], a.vy[k]};
  const Vec2 u = v - a.vf;
  const double speed = norm(u);
  const double diameter = s < 0 ? 2.0 * r : 2.0 * std::sqrt(area / kPi);
  const double c = (a.quad * diameter * speed + a.lin) * frac;
  const Vec2 fd = u * -c;
  a.fx[k] += fb.x + fd.x;
  a.fy[k] += fb.y + fd.y;
  const double tq = cross(lever, fb);
  a.tq[k] += tq;
  a.diss[k] = c * speed * speed * a.dt;
  a.work[k] = (dot(fb, v) + tq * a.spin[k] + dot(fd, a.vf)) * a.dt;
}

inline void fluid_blocks(const FluidArrays a, std::size_t b, std::size_t e) {
  for (std::size_t k = b; k < e; ++k) fluid_block(a, k);
}

using FluidRange = void (*)(const FluidArrays a, std::size_t b, std::size_t e);

// The loop four blocks at a time (fluid_x4.cpp, AVX2; discs wholly below the surface in the
// lanes, every other block through fluid_block): the same bits; nullptr where the processor
// lacks AVX2 (FluidStage picks by simd.hpp's simd_lanes).
FluidRange fluid_blocks_x4_kernel();

}  // namespace dem
