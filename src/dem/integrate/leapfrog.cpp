#include "integrate/leapfrog.hpp"

#include <omp.h>

#include <cmath>

#include "block_ranges.hpp"
#include "contact/contact_stage.hpp"
#include "integrate/drift_blocks.hpp"
#include "integrate/kick_blocks.hpp"
#include "integrate/kick_drift.hpp"
#include "parallel.hpp"
#include "simd.hpp"
#include "unstable.hpp"
#include "world.hpp"

namespace dem {

DriftStage::DriftStage() : x4_(simd_lanes() >= 4 ? drift_blocks_x4_kernel() : nullptr) {
  if (simd_lanes() >= 4) kick_drift_[0] = kick_drift_x4_kernel(false);
  if (simd_lanes() >= 4) kick_drift_[1] = kick_drift_x4_kernel(true);
}

void throw_if_not_finite(const World& w, bool velocities_first) {
  const BlockArrays& B = w.s.blocks;
  const char* names[5] = {"position x", "position y", "velocity x", "velocity y", "spin"};
  const int order[2][5] = {{0, 1, 2, 3, 4}, {2, 3, 4, 0, 1}};
  for (std::size_t k = 0; k < B.size(); ++k) {
    const double v[5] = {B.x[k], B.y[k], B.vx[k], B.vy[k], B.spin[k]};
    for (const int q : order[velocities_first ? 1 : 0])
      if (!std::isfinite(v[q]))
        throw UnstableError(w.s.steps, B.id[k], std::string(names[q]) + " is not finite");
  }
  // None: a sum of huge finite positions overflowed (the drift's check), not an instability.
}

void DriftStage::run(World& w) {
  BlockArrays& B = w.s.blocks;
  const double h = 0.5 * w.dt, dt = w.dt;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(B.size());
  double* x = B.x.data();
  double* y = B.y.data();
  w.hot.resize(B.size());
  const DriftArrays arrays{x,
                           y,
                           B.vx.data(),
                           B.vy.data(),
                           B.angle.data(),
                           B.spin.data(),
                           B.fx.data(),
                           B.fy.data(),
                           B.torque.data(),
                           B.inv_mass.data(),
                           B.inv_inertia.data(),
                           B.radius.data(),
                           w.hot.data(),
                           B.size() * sizeof(HotBlock) > kStreamHotBytes};
  double vmax2 = 0.0;
  // The positions' sum: NaN or infinite when any position is (one add a block; a finite sum is
  // all the check needs, whatever its rounding, so the threads may add in any order).
  double sum = 0.0;
  const BlockRanges ranges = block_ranges(w);
  const Vec2 g = w.scene.settings.gravity;
  const KickDriftRange kick_drift = kick_drift_[g.x != 0.0 || g.y != 0.0 ? 1 : 0];
  if (w.kick_pending && kick_drift) {
    // The last step's gather and kick, then this drift, in one pass (integrate/kick_drift.hpp).
    w.kick_pending = false;
    ++w.deferred_kicks;
    const GatherArrays ga = gather_arrays(w);
    int bad = 0;
#pragma omp parallel num_threads(ranges.count) reduction(max : vmax2) reduction(+ : sum) \
    reduction(| : bad) if (ranges.count > 1)
    for_my_ranges(ranges, omp_get_thread_num(), omp_get_num_threads(),
                  [&](std::size_t b, std::size_t e) {
                    bad |= kick_drift(w, ga, arrays, g.x, g.y, h, dt, b, e, vmax2, sum);
                  });
    if (bad) throw_if_not_finite(w, true);  // the last step's number, as its kick would name it
  } else {
    finish_pending_kick(w);  // a kick left to a drift without the pass (none is, today)
#pragma omp parallel num_threads(ranges.count) reduction(max : vmax2) reduction(+ : sum) if (ranges.count > 1)
    for_my_ranges(ranges, omp_get_thread_num(), omp_get_num_threads(),
                  [&](std::size_t b, std::size_t e) {
                    if (x4_)
                      x4_(arrays, h, dt, b, e, vmax2, sum);
                    else
                      drift_blocks<true>(arrays, h, dt, b, e, vmax2, sum);
                  });
  }
  // The search's candidates stay valid while no block is farther than half the margin from
  // where the search saw it (a pair closes by at most both displacements). `moved` bounds that
  // distance by the fastest speed times the time, at no cost; when the bound reaches half the
  // margin, the displacements themselves are measured (one pass) and the bound restarts from
  // the largest: a rattler bouncing in its cage, or a different block fastest at each step, does
  // not use up the margin.
  w.moved += std::sqrt(vmax2) * dt;
  if (!(w.moved + w.travel <= 0.5 * w.margin)) {  // NaN too (the positions' check names it)
    if (w.search_x.size() == static_cast<std::size_t>(n)) {
      const double *sx = w.search_x.data(), *sy = w.search_y.data();
      double d2max = 0.0;
#pragma omp parallel num_threads(ranges.count) reduction(max : d2max) if (ranges.count > 1)
      for_my_ranges(ranges, omp_get_thread_num(), omp_get_num_threads(),
                    [&](std::size_t b, std::size_t e) {
                      for (std::size_t k = b; k < e; ++k) {
                        const double dx = x[k] - sx[k], dy = y[k] - sy[k];
                        const double d2 = dx * dx + dy * dy;
                        d2max = d2 > d2max ? d2 : d2max;
                      }
                    });
      w.moved = std::sqrt(d2max);
    }
    if (!(w.moved + w.travel <= 0.5 * w.margin) || w.search_x.size() != static_cast<std::size_t>(n))
      w.need_search = true;
  }
  w.s.time += dt;
  w.s.steps += 1;
  w.hot_step = w.s.steps;
  if (!std::isfinite(sum)) throw_if_not_finite(w);  // the step's number, as the kick would name it
}

KickStage::KickStage() : x4_(simd_lanes() >= 4 ? kick_blocks_x4_kernel() : nullptr) {}

void KickStage::run(World& w) {
  BlockArrays& B = w.s.blocks;
  const KickArrays arrays{B.vx.data(), B.vy.data(),     B.spin.data(),     B.fx.data(),
                          B.fy.data(), B.torque.data(), B.inv_mass.data(), B.inv_inertia.data()};
  const double h = 0.5 * w.dt;
  int bad = 0;
  const BlockRanges ranges = block_ranges(w);
#pragma omp parallel num_threads(ranges.count) reduction(| : bad) if (ranges.count > 1)
  for_my_ranges(ranges, omp_get_thread_num(), omp_get_num_threads(),
                [&](std::size_t b, std::size_t e) {
                  bad |= x4_ ? x4_(arrays, h, b, e) : kick_blocks<true>(arrays, h, b, e);
                });
  if (bad) throw_if_not_finite(w);
}

}  // namespace dem
