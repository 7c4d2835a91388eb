#include "search/search_stage.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>

#include "block_ranges.hpp"
#include "geometry/closest_point.hpp"
#include "model/piece_distance.hpp"
#include "parallel.hpp"
#include "search/stiffness_sums.hpp"
#include "world.hpp"

namespace dem {

namespace {
double critical_dt_from_sums(World& w);
}  // namespace

void run_search(World& w) {
  const BlockArrays& B = w.s.blocks;
  SearchInput in;
  in.x = B.x.data(), in.y = B.y.data(), in.r = B.radius.data(), in.n = B.size();
  in.margin = w.margin, in.r_max = w.r_max, in.walls = &w.walls;
  const BlockRanges ranges = block_ranges(w);
  in.cut = ranges.at, in.parts = ranges.count;
  w.search->find(in, w.candidates);
  // Dead walls take no part: drop their pieces from the candidates.
  auto& wp = w.candidates.wall_pairs;
  wp.erase(std::remove_if(
               wp.begin(), wp.end(),
               [&](std::uint64_t k) { return !w.s.wall_alive[w.walls.pieces[key_lo(k)].wall]; }),
           wp.end());
  // Pairs that involve a polygon go to their own lists (a disc-only scene skips this).
  if (w.polygons) split_candidates(w.candidates, B.kind, w.poly_candidates);
  // The merge of the disc pairs (with the positions kept for the search trigger) and the
  // critical time step's stiffness sums, by the contact stage's ranges of blocks
  // (block_ranges.hpp): each thread merges and sums its own blocks' slices of the lists, which it
  // wrote in the contact stage and reads there next (contact_lists.hpp, stiffness_sums.hpp). A
  // range's sums (the second phase) need the lower ranges' seam terms (the first phase) and the
  // wall contacts, which the first range merges: each range waits for the ranges below it only,
  // so the first never waits and the others seldom do (a busier range's first phase, a pile's
  // upper blocks with more new pairs, runs meanwhile). Each range keeps the one-pass order, so
  // the results are the same bits on any number of threads.
  const std::size_t nr = static_cast<std::size_t>(ranges.count);
  const std::vector<std::uint64_t>& keys = w.candidates.block_pairs;
  begin_pair_merge(w.s.pairs, w.spare_pairs, keys.size());
  w.search_x.resize(B.size()), w.search_y.resize(B.size());
  w.stiffness_sum.resize(B.size());
  std::vector<std::vector<double>> dropped(nr);  // each range's dropped energy terms, in order
  std::vector<SeamTerms> seams(nr);
  double dropped_walls = 0.0;
  std::vector<std::exception_ptr> error(nr);  // an exception may not leave the region: rethrown
  std::unique_ptr<std::atomic<bool>[]> seamed(new std::atomic<bool>[nr]);  // first phase done
  for (std::size_t q = 0; q < nr; ++q) seamed[q].store(false, std::memory_order_relaxed);
  auto guarded = [&](std::size_t q, auto&& work) {
    try {
      work();
    } catch (...) {
      error[q] = std::current_exception();
    }
  };
#pragma omp parallel num_threads(ranges.count) if (ranges.count > 1)
  {
    // A thread takes ranges t, t + team, ...: all their first phases, then their second phases
    // in order (so a wait is only ever on first phases, which wait for nothing).
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t team = static_cast<std::size_t>(omp_get_num_threads());
    for (std::size_t q = t; q < nr; q += team) {
      guarded(q, [&] {
        const std::int32_t b0 = static_cast<std::int32_t>(ranges.at[q]);
        const std::int32_t b1 = static_cast<std::int32_t>(ranges.at[q + 1]);
        if (q == 0) {
          dropped_walls = merge_wall_contacts(w.s.wall_contacts, w.candidates.wall_pairs, w.walls,
                                              B.inv_mass, B.material, w.table);
          w.incidence.build(w.s.wall_contacts, B.size());
        }
        stiffness_seam(w, keys, b0, b1, seams[q]);
        merge_pair_range(w.s.pairs, w.spare_pairs, keys, B.inv_mass, B.material, w.table, b0, b1,
                         dropped[q]);
        std::copy(B.x.begin() + b0, B.x.begin() + b1, w.search_x.begin() + b0);
        std::copy(B.y.begin() + b0, B.y.begin() + b1, w.search_y.begin() + b0);
      });
      seamed[q].store(true, std::memory_order_release);
    }
    for (std::size_t q = t; q < nr; q += team) {
      for (std::size_t p = 0; p < q; ++p)
        while (!seamed[p].load(std::memory_order_acquire)) spin_pause();
      bool failed = false;
      for (std::size_t p = 0; p <= q; ++p) failed |= static_cast<bool>(error[p]);
      if (!failed)
        guarded(q, [&] {
          stiffness_range(w, keys, static_cast<std::int32_t>(ranges.at[q]),
                          static_cast<std::int32_t>(ranges.at[q + 1]), seams, q);
        });
    }
  }
  for (const std::exception_ptr& e : error)
    if (e) std::rethrow_exception(e);
  finish_pair_merge(w.s.pairs, w.spare_pairs);
  double dropped_pairs = 0.0;
  for (const std::vector<double>& terms : dropped)
    for (const double e : terms) dropped_pairs += e;
  w.s.energy.dissipated += dropped_pairs;
  w.s.energy.dissipated += dropped_walls;
  if (w.polygons) {
    w.s.energy.dissipated +=
        merge_poly_pairs(w.s.poly_pairs, w.poly_candidates.block_pairs, B, w.s.shapes, w.table);
    w.s.energy.dissipated += merge_poly_walls(w.s.poly_walls, w.poly_candidates.wall_pairs, w.walls,
                                              B, w.s.shapes, w.table);
    w.poly_incidence.build(w.s.poly_pairs, w.s.poly_walls, B.size());
  }
  w.travel = 0.0, w.moved = 0.0;
  w.need_search = false;
  ++w.searches;
  w.current_critical_dt = critical_dt_from_sums(w);
}

void SearchStage::run(World& w) {
  if (w.need_search) run_search(w);
}

namespace {
// Polygon contacts: a normal force acts off the centroid too, so both the normal and the
// tangential modes get the rotational term r^2 / I (r: the bounding radius). Area pairs are
// stiffer than kn where the chord exceeds L_c: kn (|chord| / L_c)^2 x 1.5 bounds their
// stiffness (the chord is at most the smaller bounding diameter; 1.5 covers the growth of the
// chord with depth at a corner), plus their rocking spring. A polygon-wall group counts as two
// point springs, or as many as its features in contact now.
void add_polygon_stiffness(const World& w, std::vector<double>& s) {
  const BlockArrays& B = w.s.blocks;
  auto mob = [&](int b) { return B.inv_mass[b] + B.radius[b] * B.radius[b] * B.inv_inertia[b]; };
  const PolyPairs& P = w.s.poly_pairs;
  for (std::size_t p = 0; p < P.size(); ++p) {
    const int i = P.i[p], j = P.j[p];
    const double dx = B.x[j] - B.x[i], dy = B.y[j] - B.y[i], rs = B.radius[i] + B.radius[j];
    if (dx * dx + dy * dy >= rs * rs) continue;
    const PairParams& pp = w.table(B.material[i], B.material[j]);
    double kn = pp.kn;
    if (P.lc[p] > 0.0) {
      const double ratio = 2.0 * std::min(B.radius[i], B.radius[j]) / P.lc[p];
      kn *= std::max(1.0, 1.5 * ratio * ratio);
    }
    double g = (kn + (w.friction ? pp.kt : 0.0)) * (mob(i) + mob(j));
    if (P.lc[p] > 0.0 && w.friction)  // the rocking spring kn L_c^2 / 12 (poly_pairs.hpp)
      g += pp.kn * P.lc[p] * P.lc[p] / 12.0 * (B.inv_inertia[i] + B.inv_inertia[j]);
    s[i] += g, s[j] += g;
  }
  const PolyWallContacts& C = w.s.poly_walls;
  for (std::size_t k = 0; k < C.size();) {
    std::size_t e = k;
    int active = 0;
    while (e < C.size() && C.block[e] == C.block[k] && C.group[e] == C.group[k])
      active += C.active[e++];
    const int b = C.block[k];
    // Only a group within the bounding circle (not any candidate: the count must not depend on
    // the search margin, or neither would the time step).
    bool near = false;
    for (int p = C.lo[k]; p <= C.hi[k] && !near; ++p) {
      const WallPiece& q = w.walls.pieces[p];
      const Vec2 c{B.x[b], B.y[b]};
      const ClosestPoint cp = closest_on_piece(w.walls.splines, q, c);
      near = norm2(c - cp.point) < B.radius[b] * B.radius[b];
    }
    if (!near) {
      k = e;
      continue;
    }
    const PairParams& pp =
        w.table(B.material[b], w.walls.wall_material[w.walls.groups[C.group[k]].wall]);
    s[b] += std::max(2, active) * (pp.kn + (w.friction ? pp.kt : 0.0)) * mob(b);
    k = e;
  }
}

// The critical time step from the sums (the polygons' added here, after the merges).
double critical_dt_from_sums(World& w) {
  std::vector<double>& s = w.stiffness_sum;
  if (w.polygons) add_polygon_stiffness(w, s);
  double w2 = 0.0;
  for (double v : s) w2 = std::max(w2, v);
  if (w2 <= 0.0) return std::numeric_limits<double>::infinity();
  const double omega = std::sqrt(w2);
  double zeta = w.table.max_zeta();
  if (w.scene.settings.damping == DampingKind::Viscous)
    zeta += w.scene.settings.damping_value / (2.0 * omega);
  return 2.0 / omega * (std::sqrt(1.0 + zeta * zeta) - zeta);
}
}  // namespace

}  // namespace dem
