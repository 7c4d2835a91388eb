// Spatial re-ordering of the blocks and of what refers to them (see reorder_stage.hpp).
#include "search/reorder_stage.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>
#include <utility>

#include "search/hilbert.hpp"
#include "world.hpp"

namespace dem {

namespace {

// v[k] = v[from[k]] for every k; an array kept only in some scenes (empty) stays empty.
template <class V>
void gather(V& v, const std::vector<std::int32_t>& from) {
  if (v.empty()) return;
  V out(from.size());
  for (std::size_t k = 0; k < from.size(); ++k) out[k] = v[from[k]];
  v.swap(out);
}

// Re-sorts a contact list by the entries' key (`less` compares two entries by index).
template <class List, class Less>
void sort_entries(List& list, Less less) {
  std::vector<std::int32_t> perm(list.size());
  std::iota(perm.begin(), perm.end(), 0);
  if (std::is_sorted(perm.begin(), perm.end(), less)) return;
  std::sort(perm.begin(), perm.end(), less);  // keys are unique: no ties
  list.for_each_array([&](auto& a) { gather(a, perm); });
}

// The force of a pair seen from the other side: the force on the new j is the force on the old
// j's partner, and the two torques swap.
PairForce turned(const PairForce& f) {
  return {-f.fx, -f.fy, f.tj, f.ti};
}

void remap(BlockPairs& P, const std::vector<std::int32_t>& where) {
  for (std::size_t p = 0; p < P.size(); ++p) {
    std::int32_t a = where[P.i[p]], b = where[P.j[p]];
    if (a > b) {
      std::swap(a, b);
      if (P.rolling_history) P.mr[p] = -P.mr[p];  // the rolling moment on i
    }
    P.i[p] = a, P.j[p] = b;
  }
  sort_entries(P, [&P](std::int32_t u, std::int32_t v) {
    return pair_key(P.i[u], P.j[u]) < pair_key(P.i[v], P.j[v]);
  });
}

void remap(PolyPairs& P, const std::vector<std::int32_t>& where) {
  for (std::size_t p = 0; p < P.size(); ++p) {
    std::int32_t a = where[P.i[p]], b = where[P.j[p]];
    if (a > b) {
      std::swap(a, b);
      P.force[p] = turned(P.force[p]);
      P.mr[p] = -P.mr[p];                      // the rocking spring's moment on i
      P.nx[p] = -P.nx[p], P.ny[p] = -P.ny[p];  // from i to j
    }
    P.i[p] = a, P.j[p] = b;
  }
  sort_entries(P, [&P](std::int32_t u, std::int32_t v) {
    return pair_key(P.i[u], P.j[u]) < pair_key(P.i[v], P.j[v]);
  });
}

void remap(WallContacts& C, const std::vector<std::int32_t>& where) {
  for (std::int32_t& b : C.block) b = where[b];
  sort_entries(C, [&C](std::int32_t u, std::int32_t v) {
    return std::pair(C.block[u], C.group[u]) < std::pair(C.block[v], C.group[v]);
  });
}

void remap(PolyWallContacts& C, const std::vector<std::int32_t>& where) {
  for (std::int32_t& b : C.block) b = where[b];
  sort_entries(C, [&C](std::int32_t u, std::int32_t v) {
    return std::tuple(C.block[u], C.group[u], C.feature[u]) <
           std::tuple(C.block[v], C.group[v], C.feature[v]);
  });
}

}  // namespace

std::vector<std::int32_t> spatial_order(const BlockArrays& B, double cell) {
  const std::size_t n = B.size();
  if (n == 0) return {};
  double x0 = B.x[0], y0 = B.y[0], x1 = x0, y1 = y0;
  for (std::size_t k = 1; k < n; ++k) {
    x0 = std::min(x0, B.x[k]), x1 = std::max(x1, B.x[k]);
    y0 = std::min(y0, B.y[k]), y1 = std::max(y1, B.y[k]);
  }
  const double extent = std::max(x1 - x0, y1 - y0);
  if (!(cell > 0.0) || !std::isfinite(cell)) cell = extent > 0.0 ? extent : 1.0;
  // The smallest square grid of 2^bits cells a side that holds the bounding box.
  const double cells = extent / cell;
  int bits = 1;
  while (bits < 32 && std::ldexp(1.0, bits) <= cells) ++bits;
  const double top = std::ldexp(1.0, bits) - 1.0;
  auto coord = [&](double v, double lo) {
    const double c = std::floor((v - lo) / cell);
    return static_cast<std::uint32_t>(c > 0.0 ? std::min(c, top) : 0.0);  // NaN: 0
  };
  std::vector<std::pair<std::uint64_t, std::int32_t>> keyed(n);
  for (std::size_t k = 0; k < n; ++k)
    keyed[k] = {hilbert_index(coord(B.x[k], x0), coord(B.y[k], y0), bits),
                static_cast<std::int32_t>(k)};
  std::sort(keyed.begin(), keyed.end());  // by (key, current index)
  std::vector<std::int32_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = keyed[k].second;
  return order;
}

bool apply_block_order(State& s, const std::vector<std::int32_t>& order) {
  const std::size_t n = s.blocks.size();
  bool identity = true;
  for (std::size_t k = 0; k < n && identity; ++k)
    identity = order[k] == static_cast<std::int32_t>(k);
  if (identity) return false;
  s.blocks.for_each_array([&](auto& a) { gather(a, order); });
  std::vector<std::int32_t> where(n);  // old index -> new index
  for (std::size_t k = 0; k < n; ++k) where[order[k]] = static_cast<std::int32_t>(k);
  remap(s.pairs, where);
  remap(s.wall_contacts, where);
  remap(s.poly_pairs, where);
  remap(s.poly_walls, where);
  return true;
}

bool reorder_blocks(World& w) {
  const std::vector<std::int32_t> order = spatial_order(w.s.blocks, 2.0 * w.r_max + w.margin);
  if (!apply_block_order(w.s, order)) return false;
  w.need_search = true;            // new pair lists and incidence in the new order, this step
  w.hot_step = ~std::uint64_t{0};  // the drift's packed copy is in the old order
  return true;
}

void ReorderStage::run(World& w) {
  // Also at a run's first step: a scene may list its blocks in any order.
  if (every_ > 0 && (w.s.steps % every_ == 0 || w.s.steps == 1)) reorder_blocks(w);
}

}  // namespace dem
