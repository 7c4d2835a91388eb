#include "contact/contact_stage.hpp"

#include <algorithm>

#include "contact/disc_disc.hpp"
#include "contact/disc_wall.hpp"
#include "contact/effect_kernels.hpp"
#include "contact/poly_kernels.hpp"
#include "parallel.hpp"

namespace dem {

PairScatter begin_block_chunk(World& w, std::size_t c) {
  // The chunk's blocks start from zero; its foreign list from empty.
  const std::size_t n = w.s.blocks.size(), b = c * kBlockChunk, e = std::min(n, b + kBlockChunk);
  std::fill(w.pair_sums.begin() + static_cast<std::ptrdiff_t>(b),
            w.pair_sums.begin() + static_cast<std::ptrdiff_t>(e), BlockForce{});
  w.foreign[c].clear();
  return {w.pair_sums.data(), static_cast<std::int32_t>(e), &w.foreign[c]};
}

namespace {
template <bool D, bool F, bool One>
void pairs_kernel(World& w, std::size_t c, KernelEnergy& en) {
  const PairScatter out = begin_block_chunk(w, c);
  disc_disc_range<D, F, One>(w.s.blocks, w.hot.data(), w.s.pairs, w.table, w.dt, w.pair_chunk[c],
                             w.pair_chunk[c + 1], out, en);
}
template <bool D, bool F>
auto pick_pairs(bool one) {
  return one ? pairs_kernel<D, F, true> : pairs_kernel<D, F, false>;
}
template <bool D, bool F>
void walls_kernel(World& w, std::size_t b, std::size_t e, KernelEnergy& en) {
  disc_wall_range<D, F>(w.s.blocks, w.s.wall_contacts, w.walls, w.table, w.dt, b, e, en);
}
}  // namespace

ContactStage::ContactStage(const World& w) {
  // One material: its parameters are hoisted out of the loop (no table look-up per pair).
  const bool one = w.table.n == 1;
  if (w.dashpot && w.friction)
    pairs_ = pick_pairs<true, true>(one), walls_ = walls_kernel<true, true>;
  if (w.dashpot && !w.friction)
    pairs_ = pick_pairs<true, false>(one), walls_ = walls_kernel<true, false>;
  if (!w.dashpot && w.friction)
    pairs_ = pick_pairs<false, true>(one), walls_ = walls_kernel<false, true>;
  if (!w.dashpot && !w.friction)
    pairs_ = pick_pairs<false, false>(one), walls_ = walls_kernel<false, false>;
  if (w.rolling || w.cohesion) {  // the effect kernels (contact/effect_kernels.hpp)
    const EffectKernels k = pick_effect_kernels(w.dashpot, w.friction, one, w.rolling, w.cohesion);
    pairs_ = k.pairs, walls_ = k.walls;
    if (w.rolling) name_ += " + rolling resistance";
    if (w.cohesion) name_ += " + cohesion";
  }
  if (w.polygons) {
    poly_pairs_ = pick_poly_pairs_kernel(w.dashpot, w.friction);
    poly_walls_ = pick_poly_walls_kernel(w.dashpot, w.friction);
  }
}

void ContactStage::run(World& w) {
  const BlockArrays& B = w.s.blocks;
  const std::size_t n = B.size();
  // Disc pairs: one task per fixed block chunk (contact/pair_scatter.hpp). Pairs are sorted by
  // i, so a chunk's pairs are the range starting at its first block's first pair.
  const std::size_t cb = (n + kBlockChunk - 1) / kBlockChunk;
  const std::size_t np = w.s.pairs.size(), nw = w.s.wall_contacts.size();
  w.pair_sums.resize(n);
  w.foreign.resize(cb);
  w.pair_chunk.resize(cb + 1);
  {
    const std::vector<std::int32_t>& pi = w.s.pairs.i;
    for (std::size_t c = 0; c <= cb; ++c)
      w.pair_chunk[c] = c == cb ? np
                                : static_cast<std::size_t>(
                                      std::lower_bound(pi.begin(), pi.end(),
                                                       static_cast<std::int32_t>(c * kBlockChunk)) -
                                      pi.begin());
  }
  const std::size_t cw = (nw + kChunk - 1) / kChunk;
  // Polygon lists (empty without polygons): their chunks follow the discs', in a fixed order.
  const std::size_t npp = w.s.poly_pairs.size(), npw = w.s.poly_walls.size();
  // A polygon contact costs several disc pairs (clipping, closest features): smaller chunks, and
  // it weighs more in the decision to go parallel.
  constexpr std::size_t kPolyChunk = 256, kPolyWeight = 8;
  const std::size_t cpp = (npp + kPolyChunk - 1) / kPolyChunk,
                    cpw = (npw + kPolyChunk - 1) / kPolyChunk;
  const std::ptrdiff_t work = static_cast<std::ptrdiff_t>(np + nw + kPolyWeight * (npp + npw));
  const std::size_t c0 = cb, c1 = c0 + cw, c2 = c1 + cpp;
  const std::ptrdiff_t chunks = static_cast<std::ptrdiff_t>(c2 + cpw);
  if (poly_pairs_) update_poly_world(w);
  {
    const std::ptrdiff_t nb = static_cast<std::ptrdiff_t>(n);
    w.hot.resize(n);
    HotBlock* hot = w.hot.data();
#pragma omp parallel for schedule(static) if (nb > kParallelBlocks)
    for (std::ptrdiff_t k = 0; k < nb; ++k)
      hot[k] = {B.x[k], B.y[k], B.vx[k], B.vy[k], B.spin[k], B.radius[k]};
  }
  w.chunk_diss.assign(chunks, 0.0);
  w.chunk_contacts.assign(chunks, 0);
  auto* self = this;
#pragma omp parallel for schedule(dynamic, 1) if (work > kParallelPairs)
  for (std::ptrdiff_t c = 0; c < chunks; ++c) {
    KernelEnergy e;
    const std::size_t uc = static_cast<std::size_t>(c);
    if (uc < c0)
      self->pairs_(w, uc, e);
    else if (uc < c1)
      self->walls_(w, (uc - c0) * kChunk, std::min(nw, (uc - c0 + 1) * kChunk), e);
    else if (uc < c2)
      self->poly_pairs_(w, (uc - c1) * kPolyChunk, std::min(npp, (uc - c1 + 1) * kPolyChunk), e);
    else
      self->poly_walls_(w, (uc - c2) * kPolyChunk, std::min(npw, (uc - c2 + 1) * kPolyChunk), e);
    w.chunk_diss[c] = e.dissipated;
    w.chunk_contacts[c] = e.contacts;
  }
  // The pairs whose j lies beyond the chunk of their i: chunk by chunk, in pair order.
  BlockForce* sums = w.pair_sums.data();
  for (std::size_t c = 0; c < cb; ++c)
    for (const ForeignForce& f : w.foreign[c]) {
      BlockForce& s = sums[f.j];
      s.fx += f.fx, s.fy += f.fy, s.tq += f.tq;
    }
  double diss = 0.0;
  int contacts = 0;
  for (std::ptrdiff_t c = 0; c < chunks; ++c)
    diss += w.chunk_diss[c], contacts += w.chunk_contacts[c];
  w.s.energy.dissipated += diss;
  w.step_dissipated = diss;
  w.step_contacts = contacts;
}

ForceStage::ForceStage(const World& w) {
  gravity_ = w.scene.settings.gravity.x != 0.0 || w.scene.settings.gravity.y != 0.0;
  polygons_ = w.polygons;
}

namespace {
template <bool kGravity, bool kPolygons>
void gather(World& w) {
  BlockArrays& B = w.s.blocks;
  const WallContacts& C = w.s.wall_contacts;
  const Incidence& I = w.incidence;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(B.size());
  const double gx = w.scene.settings.gravity.x, gy = w.scene.settings.gravity.y;
  const std::int32_t* woff = I.wall_offset.data();
  const std::uint8_t* ca = C.active.data();
  const BlockForce* sums = w.pair_sums.data();
  const double *cfx = C.fx.data(), *cfy = C.fy.data(), *ctq = C.tq.data();
  double *fx = B.fx.data(), *fy = B.fy.data(), *tq = B.torque.data();
  const double* mass = B.mass.data();
#pragma omp parallel for schedule(static) if (n > kParallelBlocks)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    double sx = sums[k].fx, sy = sums[k].fy, st = sums[k].tq;  // the disc pairs' sums
    for (std::int32_t q = woff[k]; q < woff[k + 1]; ++q) {
      if (!ca[q]) continue;
      sx += cfx[q], sy += cfy[q], st += ctq[q];
    }
    if constexpr (kPolygons) {
      const PolyIncidence& J = w.poly_incidence;
      const PairForce* qf = w.s.poly_pairs.force.data();
      for (std::int32_t q = J.offset[k]; q < J.offset[k + 1]; ++q) {
        const std::int32_t e = J.entry[q];
        const PairForce& f = qf[e >> 1];
        const double sign = (e & 1) ? 1.0 : -1.0;
        sx += sign * f.fx, sy += sign * f.fy, st += (&f.ti)[e & 1];
      }
      const PolyWallContacts& W = w.s.poly_walls;
      for (std::int32_t q = J.wall_offset[k]; q < J.wall_offset[k + 1]; ++q) {
        if (!W.active[q]) continue;
        sx += W.fx[q], sy += W.fy[q], st += W.tq[q];
      }
    }
    if constexpr (kGravity) sx += mass[k] * gx, sy += mass[k] * gy;
    fx[k] = sx, fy[k] = sy, tq[k] = st;
  }
}
}  // namespace

void ForceStage::run(World& w) {
  if (polygons_) {
    if (gravity_)
      gather<true, true>(w);
    else
      gather<false, true>(w);
    return;
  }
  if (gravity_)
    gather<true, false>(w);
  else
    gather<false, false>(w);
}

}  // namespace dem
