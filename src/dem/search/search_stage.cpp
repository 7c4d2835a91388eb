#include "search/search_stage.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include "contact/rolling.hpp"
#include "geometry/closest_point.hpp"
#include "model/piece_distance.hpp"
#include "parallel.hpp"
#include "world.hpp"

namespace dem {

namespace {
void add_disc_and_wall_stiffness(World& w, const std::vector<std::uint64_t>& pairs);
double critical_dt_from_sums(World& w);
}  // namespace

void run_search(World& w) {
  const BlockArrays& B = w.s.blocks;
  SearchInput in;
  in.x = B.x.data(), in.y = B.y.data(), in.r = B.radius.data(), in.n = B.size();
  in.margin = w.margin, in.r_max = w.r_max, in.walls = &w.walls;
  w.search->find(in, w.candidates);
  // Dead walls take no part: drop their pieces from the candidates.
  auto& wp = w.candidates.wall_pairs;
  wp.erase(std::remove_if(
               wp.begin(), wp.end(),
               [&](std::uint64_t k) { return !w.s.wall_alive[w.walls.pieces[key_lo(k)].wall]; }),
           wp.end());
  // Pairs that involve a polygon go to their own lists (a disc-only scene skips this).
  if (w.polygons) split_candidates(w.candidates, B.kind, w.poly_candidates);
  // Two independent tasks, side by side on two threads: the merge of the disc pairs (and the
  // positions kept for the search trigger), and the merge of the wall contacts with the
  // stiffness sums of the critical time step (which read the pairs from the candidates, the
  // list the merge writes out). Each task runs in its own fixed order, so the results are the
  // same on one thread or two.
  double dropped_pairs = 0.0, dropped_walls = 0.0;
  std::exception_ptr error[2];  // an exception may not leave a section: carried out, rethrown
  auto task = [&](int k, auto&& work) {
    try {
      work();
    } catch (...) {
      error[k] = std::current_exception();
    }
  };
  auto pairs_task = [&] {
    dropped_pairs = merge_block_pairs(w.s.pairs, w.spare_pairs, w.candidates.block_pairs,
                                      B.inv_mass, B.material, w.table);
    w.search_x.assign(B.x.begin(), B.x.end());
    w.search_y.assign(B.y.begin(), B.y.end());
  };
  auto walls_task = [&] {
    dropped_walls = merge_wall_contacts(w.s.wall_contacts, w.candidates.wall_pairs, w.walls,
                                        B.inv_mass, B.material, w.table);
    w.incidence.build(w.s.wall_contacts, B.size());
    add_disc_and_wall_stiffness(w, w.candidates.block_pairs);
  };
  const bool side_by_side =
      omp_get_max_threads() > 1 && static_cast<std::ptrdiff_t>(B.size()) > kParallelBlocks;
#pragma omp parallel sections num_threads(2) if (side_by_side)
  {
#pragma omp section
    task(0, pairs_task);
#pragma omp section
    task(1, walls_task);
  }
  for (const std::exception_ptr& e : error)
    if (e) std::rethrow_exception(e);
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

// The per-block stiffness sums of the disc pairs (`pairs`: their keys, the order of w.s.pairs)
// and of the wall contacts, into w.stiffness_sum.
void add_disc_and_wall_stiffness(World& w, const std::vector<std::uint64_t>& pairs) {
  // omega_max^2 <= max_i sum_{contacts c of i} k_c |g_c|^2 (Cauchy-Schwarz on the scaled
  // stiffness matrix); |g|^2 = 1/m_i + 1/m_j (normal) and 1/m_i + R_i^2/I_i + ... (tangential).
  const BlockArrays& B = w.s.blocks;
  std::vector<double>& s = w.stiffness_sum;
  s.assign(B.size(), 0.0);
  auto rot = [&](int b) { return B.radius[b] * B.radius[b] * B.inv_inertia[b]; };
  for (std::uint64_t key : pairs) {
    const int i = static_cast<int>(key_hi(key)), j = static_cast<int>(key_lo(key));
    const double dx = B.x[j] - B.x[i], dy = B.y[j] - B.y[i], rs = B.radius[i] + B.radius[j];
    if (dx * dx + dy * dy >= rs * rs) continue;
    const PairParams& pp = w.table(B.material[i], B.material[j]);
    double g = pp.kn * (B.inv_mass[i] + B.inv_mass[j]) +
               (w.friction ? pp.kt * (B.inv_mass[i] + rot(i) + B.inv_mass[j] + rot(j)) : 0.0);
    if (w.rolling) {  // the rolling spring (contact/rolling.hpp)
      const double r_eff = B.radius[i] * B.radius[j] / rs;
      g += rolling_stiffness(pp, r_eff) * (B.inv_inertia[i] + B.inv_inertia[j]);
    }
    s[i] += g, s[j] += g;
  }
  for (std::size_t k = 0; k < w.s.wall_contacts.size(); ++k) {
    const int b = w.s.wall_contacts.block[k];
    const PairParams& pp = w.table(
        B.material[b], w.walls.wall_material[w.walls.groups[w.s.wall_contacts.group[k]].wall]);
    // a candidate within the margin: count it (conservative)
    s[b] += pp.kn * B.inv_mass[b] + (w.friction ? pp.kt * (B.inv_mass[b] + rot(b)) : 0.0);
    if (w.rolling) s[b] += rolling_stiffness(pp, B.radius[b]) * B.inv_inertia[b];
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
