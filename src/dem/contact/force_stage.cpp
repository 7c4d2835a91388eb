// ForceStage (contact/contact_stage.hpp): each block's force is its disc pairs' sum, then its
// wall contacts, its polygon partners and wall features, in list order, then gravity; with the
// kick in the same pass when no effect stage comes between the forces and the kick.
// Rationale: one pass over the blocks does it all (contact/force_gather.hpp has the loop, two
// blocks at a time where it can).
#include <omp.h>

#include "block_ranges.hpp"
#include "contact/contact_stage.hpp"
#include "contact/force_gather.hpp"
#include "integrate/kick_drift.hpp"
#include "integrate/leapfrog.hpp"
#include "simd.hpp"

namespace dem {

ForceStage::ForceStage(const World& w, bool kick) {
  gravity_ = w.scene.settings.gravity.x != 0.0 || w.scene.settings.gravity.y != 0.0;
  polygons_ = w.polygons;
  kick_ = kick;
  if (!polygons_ && simd_lanes() >= 4) {  // four blocks at a time (force_gather.hpp)
    x4_kick_ = gather_blocks_x4_kernel(gravity_, true);
    x4_forces_ = gather_blocks_x4_kernel(gravity_, false);
  }
  defers_ = kick_ && x4_kick_ != nullptr && kick_drift_x4_kernel(gravity_) != nullptr;
  name_ = gravity_ ? "forces + gravity" : "forces";
  if (kick_) name_ += " + kick";
}

GatherArrays gather_arrays(World& w) {
  BlockArrays& B = w.s.blocks;
  const WallContacts& C = w.s.wall_contacts;
  return {w.incidence.wall_offset.data(),
          C.active.data(),
          w.pair_sums.data(),
          C.fx.data(),
          C.fy.data(),
          C.tq.data(),
          B.fx.data(),
          B.fy.data(),
          B.torque.data(),
          B.mass.data(),
          B.inv_mass.data(),
          B.inv_inertia.data(),
          B.vx.data(),
          B.vy.data(),
          B.spin.data()};
}

namespace {
template <bool kGravity, bool kPolygons, bool kKick>
void gather(World& w, GatherRange x4) {
  const GatherArrays a = gather_arrays(w);
  const double gx = w.scene.settings.gravity.x, gy = w.scene.settings.gravity.y;
  const double h = 0.5 * w.dt;  // the kick's half step
  int bad = 0;
  const BlockRanges ranges = block_ranges(w);
#pragma omp parallel num_threads(ranges.count) reduction(| : bad) if (ranges.count > 1)
  for_my_ranges(ranges, omp_get_thread_num(), omp_get_num_threads(),
                [&](std::size_t first, std::size_t last) {
                  if (x4)
                    bad |= x4(w, a, gx, gy, h, first, last);
                  else
                    bad |= gather_blocks<kGravity, kPolygons, kKick, true>(w, a, gx, gy, h, first,
                                                                           last);
                });
  if (bad) throw_if_not_finite(w);
}

template <bool kKick>
void pick_gather(World& w, bool gravity, bool polygons, GatherRange x4) {
  if (polygons)
    gravity ? gather<true, true, kKick>(w, nullptr) : gather<false, true, kKick>(w, nullptr);
  else
    gravity ? gather<true, false, kKick>(w, x4) : gather<false, false, kKick>(w, x4);
}
}  // namespace

void ForceStage::run(World& w) {
  if (defers_ && w.defer_kick) {  // the next drift gathers and kicks (integrate/kick_drift.hpp)
    w.kick_pending = true;
    return;
  }
  if (kick_)
    pick_gather<true>(w, gravity_, polygons_, x4_kick_);
  else
    pick_gather<false>(w, gravity_, polygons_, x4_forces_);
}

void finish_pending_kick(World& w) {
  if (!w.kick_pending) return;
  w.kick_pending = false;  // a kick is left only with four lanes and no polygons (ForceStage)
  ++w.early_kicks;
  const bool gravity = w.scene.settings.gravity.x != 0.0 || w.scene.settings.gravity.y != 0.0;
  pick_gather<true>(w, gravity, false, gather_blocks_x4_kernel(gravity, true));
}

void ForceStage::prime(World& w) {
  pick_gather<false>(w, gravity_, polygons_, x4_forces_);
}

}  // namespace dem
