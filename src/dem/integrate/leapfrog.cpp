#include "integrate/leapfrog.hpp"

#include <cmath>

#include "parallel.hpp"
#include "unstable.hpp"
#include "world.hpp"

namespace dem {

void DriftStage::run(World& w) {
  BlockArrays& B = w.s.blocks;
  const double h = 0.5 * w.dt, dt = w.dt;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(B.size());
  double* x = B.x.data();
  double* y = B.y.data();
  double* vx = B.vx.data();
  double* vy = B.vy.data();
  double* an = B.angle.data();
  double* om = B.spin.data();
  const double *fx = B.fx.data(), *fy = B.fy.data(), *tq = B.torque.data();
  const double *im = B.inv_mass.data(), *ii = B.inv_inertia.data();
  // The search's candidates stay valid while no block is farther than half the margin from
  // where the search saw it (a pair closes by at most both displacements). The displacement
  // itself is measured, not bounded by the fastest speed times the time: a rattler bouncing in
  // its cage, or a different block fastest at each step, does not use up the margin.
  const bool tracked = w.search_x.size() == static_cast<std::size_t>(n);
  const double *sx = w.search_x.data(), *sy = w.search_y.data();
  double d2max = 0.0;
#pragma omp parallel for schedule(static) reduction(max : d2max) if (n > kParallelBlocks)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const double ux = vx[k] + fx[k] * im[k] * h, uy = vy[k] + fy[k] * im[k] * h;
    const double wk = om[k] + tq[k] * ii[k] * h;
    vx[k] = ux, vy[k] = uy, om[k] = wk;
    x[k] += ux * dt, y[k] += uy * dt, an[k] += wk * dt;
    if (tracked) {
      const double dx = x[k] - sx[k], dy = y[k] - sy[k];
      const double d2 = dx * dx + dy * dy;
      d2max = d2 > d2max ? d2 : d2max;
    }
  }
  w.moved = std::sqrt(d2max);
  // NaN (a block gone non-finite: the kick names it) also asks for a search, harmlessly.
  if (!tracked || !(w.moved + w.travel <= 0.5 * w.margin)) w.need_search = true;
  w.s.time += dt;
  w.s.steps += 1;
}

void KickStage::run(World& w) {
  BlockArrays& B = w.s.blocks;
  const double h = 0.5 * w.dt;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(B.size());
  double* vx = B.vx.data();
  double* vy = B.vy.data();
  double* om = B.spin.data();
  const double *fx = B.fx.data(), *fy = B.fy.data(), *tq = B.torque.data();
  const double *im = B.inv_mass.data(), *ii = B.inv_inertia.data();
  const double *x = B.x.data(), *y = B.y.data();
  int bad = 0;
#pragma omp parallel for schedule(static) reduction(| : bad) if (n > kParallelBlocks)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    vx[k] += fx[k] * im[k] * h, vy[k] += fy[k] * im[k] * h, om[k] += tq[k] * ii[k] * h;
    // x - x is 0 for finite x and NaN otherwise: one test covers NaN and infinity.
    const double probe =
        (vx[k] - vx[k]) + (vy[k] - vy[k]) + (om[k] - om[k]) + (x[k] - x[k]) + (y[k] - y[k]);
    bad |= probe != 0.0 || probe != probe;
  }
  if (bad) {
    for (std::ptrdiff_t k = 0; k < n; ++k) {
      const double v[5] = {x[k], y[k], vx[k], vy[k], om[k]};
      const char* names[5] = {"position x", "position y", "velocity x", "velocity y", "spin"};
      for (int q = 0; q < 5; ++q)
        if (!std::isfinite(v[q]))
          throw UnstableError(w.s.steps, B.id[k], std::string(names[q]) + " is not finite");
    }
  }
}

}  // namespace dem
