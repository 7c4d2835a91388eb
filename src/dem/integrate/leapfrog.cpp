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
  double vmax2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : vmax2) if (n > kParallelBlocks)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const double ux = vx[k] + fx[k] * im[k] * h, uy = vy[k] + fy[k] * im[k] * h;
    const double wk = om[k] + tq[k] * ii[k] * h;
    vx[k] = ux, vy[k] = uy, om[k] = wk;
    x[k] += ux * dt, y[k] += uy * dt, an[k] += wk * dt;
    const double v2 = ux * ux + uy * uy;
    vmax2 = v2 > vmax2 ? v2 : vmax2;
  }
  // The search's candidates stay valid while no block is farther than half the margin from
  // where the search saw it (a pair closes by at most both displacements). `moved` bounds that
  // distance by the fastest speed times the time, at no cost; when the bound reaches half the
  // margin, the displacements themselves are measured (one pass) and the bound restarts from
  // the largest: a rattler bouncing in its cage, or a different block fastest at each step, does
  // not use up the margin.
  w.moved += std::sqrt(vmax2) * dt;
  if (!(w.moved + w.travel <= 0.5 * w.margin)) {  // NaN too: the kick names the block
    if (w.search_x.size() == static_cast<std::size_t>(n)) {
      const double *sx = w.search_x.data(), *sy = w.search_y.data();
      double d2max = 0.0;
#pragma omp parallel for schedule(static) reduction(max : d2max) if (n > kParallelBlocks)
      for (std::ptrdiff_t k = 0; k < n; ++k) {
        const double dx = x[k] - sx[k], dy = y[k] - sy[k];
        const double d2 = dx * dx + dy * dy;
        d2max = d2 > d2max ? d2 : d2max;
      }
      w.moved = std::sqrt(d2max);
    }
    if (!(w.moved + w.travel <= 0.5 * w.margin) || w.search_x.size() != static_cast<std::size_t>(n))
      w.need_search = true;
  }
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
