// Disc-disc contacts: geometry (overlap, normal, lever arms) and Cundall's linear law in one
// pass over the candidate pairs.
// Rationale: geometry and law are separate pure pieces (here and linear_cundall.hpp) but run
// fused in one loop so each pair's data is read once. The kernel is a template on what the
// scene enables: no dashpot (restitution 1) means no damping term; no friction means no
// tangential history. Mixed-material scenes look their parameters up per pair.
// Rolling resistance (rolling.hpp) and cohesion (cohesion.hpp) are two more template flags,
// instantiated only for scenes that have them: without, the kernel is the same code as before.
// Forces go straight into the blocks' sums (contact/pair_scatter.hpp), in an order fixed by the
// block chunks. Energy: each pair's dissipation (linear_cundall.hpp) is summed per fixed chunk,
// then chunk by chunk, so the totals do not depend on the thread count.
#pragma once
#include <cmath>

#include "contact/cohesion.hpp"
#include "contact/contact_lists.hpp"
#include "contact/linear_cundall.hpp"
#include "contact/pair_params.hpp"
#include "contact/pair_scatter.hpp"
#include "contact/rolling.hpp"
#include "model/blocks.hpp"

namespace dem {

struct KernelEnergy {
  double dissipated = 0.0;  // J, this step
  int contacts = 0;
};

// Pairs ahead whose partner j is prefetched: i and the pair arrays stream in order, but j's hot
// record lies a row of the pile further on, and once the pile is far out of cache (1e6 discs:
// 500 MB) the hardware does not fetch it in time. Measured when the prefetch took j's force sum
// as well (prefetch_partner, below), bench_scaling 100 1000000 --rounds 3, two alternating runs
// each: 1e6 / 1e4 ratio 0.80-0.81 without, 0.87-0.94 with.
inline constexpr std::size_t kPrefetchPairs = 24;

// Prefetches partner j's packed record, both of its lines: a 48-byte record starts at 48 j
// bytes, so every other one spans two cache lines, and a prefetch of its start fetches only the
// first. Measured in one process alternating with and without the second lines (of the record
// and of j's force sum, then prefetched too; the contact stage on the tiled piles): the four-lane
// kernel -2 to -8 % from 4e4 to 1e6 discs, +0.4 and +0.7 % at 1e4 (in cache; two runs); the
// two-lane kernel -4 to -7 % at every size (one run). j's force sum is no longer prefetched: a
// sum the kernel adds to lies in the pair's block chunk, whose sums were zeroed as the chunk began
// (so, by our reading, they are in the caches), and a partner beyond the chunk goes to a list
// (pair_scatter.hpp). Without the sum's two prefetches the four-lane kernel issues eight
// prefetches fewer a group of four pairs: bench_scaling 100 1000000 --rounds 4, old and new
// builds in turn, 16 pairs of runs: 1e6 discs a median 2.3 % faster (13 of 16), 1e4 1.4 % (11 of
// 16); the same bits.
inline void prefetch_partner(const HotBlock* hot, std::int32_t j) {
  __builtin_prefetch(&hot[j].x), __builtin_prefetch(&hot[j].radius);
}

// A disc pair's rolling spring (rolling.hpp) once its contact law has run: touching, the spring
// (and its dashpot, whose inertia I_r needs the blocks' masses and inertias); released, its
// energy dissipated and the spring zeroed. Returns the energy dissipated; `mi` the moment on i.
// The scalar and the four-lane kernels both call it (disc_disc_x4.cpp, lane by lane).
inline double rolling_step(const PairParams& pp, const BlockArrays& B, int i, int j, double ra,
                           double rb, double rsum, double fn, double w_rel, bool touching,
                           double& mr, double& mi, double dt) {
  const double r_eff = ra * rb / rsum;
  if (!touching) {
    const double released = rolling_strain(pp, r_eff, mr);
    mr = 0.0;
    return released;
  }
  double inertia_r = 0.0;
  if (pp.rolling_damping > 0.0) {
    const double ci = 1.0 / B.inv_inertia[i] + B.mass[i] * ra * ra;
    const double cj = 1.0 / B.inv_inertia[j] + B.mass[j] * rb * rb;
    inertia_r = ci * cj / (ci + cj);
  }
  const RollingOut r = rolling_resistance(pp, r_eff, fn, w_rel, mr, inertia_r, dt);
  mr = r.spring, mi = r.moment;
  return r.dissipated;
}

template <bool kDashpot, bool kFriction, bool kOneMaterial, bool kRolling = false,
          bool kCohesion = false>
void disc_disc_range(const BlockArrays& B, const HotBlock* hot, BlockPairs& P,
                     const PairTable& table, double dt, std::size_t begin, std::size_t end,
                     const PairScatter& out, KernelEnergy& e) {
  const std::uint16_t* mat = B.material.data();
  // The arrays and one material's parameters in locals: the loop stores bytes (`active`), and a
  // byte store may alias anything, so members read through references would be read again
  // after every such store (measured: ~200 instructions a pair before this, see
  // docs/performance.md).
  const auto [pi, pj, pft, pfn, pcn, pact] = pair_streams(P);
  const PairParams one = kOneMaterial ? table.disc_pair() : PairParams{};
  const PairScatter sink = out;
  double diss = 0.0;
  int contacts = 0;
  for (std::size_t p = begin; p < end; ++p) {
    const int i = pi[p], j = pj[p];
    if (p + kPrefetchPairs < end) {  // j of a pair a little ahead (kPrefetchPairs)
      prefetch_partner(hot, pj[p + kPrefetchPairs]);
    }
    const HotBlock &a = hot[i], &b = hot[j];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double rsum = a.radius + b.radius;
    const double d2 = dx * dx + dy * dy;
    const double dvx = b.vx - a.vx, dvy = b.vy - a.vy;
    if (d2 >= rsum * rsum && !pact[p]) {
      // Not touching, and not within this step's window of touching (linear_cundall.hpp).
      const double reach = rsum + 0.5 * dt * std::sqrt(dvx * dvx + dvy * dvy);
      if (d2 >= reach * reach) continue;
    }
    const PairParams& pp = kOneMaterial ? one : table(mat[i], mat[j]);
    const double d = std::sqrt(d2);
    double nx = 1.0, ny = 0.0;  // coincident centres: a fixed, deterministic normal
    if (d > 0.0) {
      const double inv = 1.0 / d;
      nx = dx * inv, ny = dy * inv;
    }
    const double delta = rsum - d;
    const double li = a.radius - 0.5 * delta, lj = b.radius - 0.5 * delta;  // centre to contact
    const double vn = dvx * nx + dvy * ny;                                  // > 0: separating
    const double vt = dvx * -ny + dvy * nx - (a.spin * li + b.spin * lj);
    LinearCundallOut f;
    bool touching;
    bool bonded = false;  // a cohesive bond may pull, up to its strength (cohesion.hpp)
    if constexpr (kCohesion) bonded = pact[p] && pp.cohesion > 0.0;
    if (bonded) {
      const CohesiveOut c =
          cohesive_law<kDashpot, kFriction>(pp, pcn[p], delta, vn, vt, pft[p], dt);
      f.fn = c.fn, f.ft = c.ft, touching = c.bonded;
      diss += cohesive_dissipation(pp, pfn[p], f.fn, pft[p], f.ft, delta, vn, vt, dt, c.bonded,
                                   kFriction);
    } else {
      f = linear_cundall<kDashpot, kFriction>(pp, pcn[p], delta, vn, vt, pft[p], dt);
      touching = f.fn > 0.0 || delta > 0.0;
      if (!touching) f.fn = 0.0, f.ft = 0.0;  // separated: the tangential spring is released
      diss += contact_dissipation(pp, pfn[p], f.fn, pft[p], f.ft, delta, vn, vt, dt, kFriction);
    }
    [[maybe_unused]] double mi = 0.0;  // rolling moment on i (its opposite on j)
    if constexpr (kRolling)
      if (pp.rolling > 0.0)
        diss += rolling_step(pp, B, i, j, a.radius, b.radius, rsum, f.fn, a.spin - b.spin, touching,
                             P.mr[p], mi, dt);
    pact[p] = touching;
    pft[p] = f.ft;
    pfn[p] = f.fn;
    if (!touching) continue;  // no force: nothing to add (the sums skip it exactly)
    ++contacts;
    const double fx = f.fn * nx - f.ft * ny, fy = f.fn * ny + f.ft * nx;
    if constexpr (kRolling)
      sink.add(i, j, fx, fy, -li * f.ft + mi, -lj * f.ft - mi);
    else
      sink.add(i, j, fx, fy, -li * f.ft, -lj * f.ft);
  }
  e.dissipated += diss;
  e.contacts += contacts;
}

}  // namespace dem
