#include "contact/contact_lists.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "contact/pair_params.hpp"
#include "grow.hpp"

namespace dem {

void BlockPairs::resize(std::size_t n) {
  // Reused from search to search (the merge's scratch, contact_lists.hpp): grow_to.
  grow_to(i, n), grow_to(j, n), grow_to(ft, n), grow_to(cn, n), grow_to(active, n);
  grow_to(fn, n);
  if (rolling_history) grow_to(mr, n);
}

void WallContacts::resize(std::size_t n) {
  block.resize(n), group.resize(n), lo.resize(n), hi.resize(n), piece.resize(n);
  ft.resize(n), cn.resize(n), active.resize(n), fn.resize(n), fx.resize(n), fy.resize(n);
  tq.resize(n), px.resize(n), py.resize(n);
  if (rolling_history) mr.resize(n);
}

void Incidence::build(const WallContacts& w, std::size_t n) {
  wall_offset.assign(n + 1, 0);
  for (std::size_t k = 0; k < w.size(); ++k) ++wall_offset[w.block[k] + 1];
  for (std::size_t b = 0; b < n; ++b) wall_offset[b + 1] += wall_offset[b];
}

namespace {
double dashpot(const PairParams& pp, double inv_m_sum) {
  return pp.zeta > 0.0 ? 2.0 * pp.zeta * std::sqrt(pp.kn / inv_m_sum) : 0.0;
}
}  // namespace

void refresh_dashpots(BlockPairs& pairs, const std::vector<double>& inv_mass,
                      const std::vector<std::uint16_t>& mat, const PairTable& table) {
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const std::int32_t a = pairs.i[p], b = pairs.j[p];
    pairs.cn[p] = dashpot(table(mat[a], mat[b]), inv_mass[a] + inv_mass[b]);
  }
}

void begin_pair_merge(const BlockPairs& pairs, BlockPairs& out, std::size_t candidates) {
  out.rolling_history = pairs.rolling_history;
  out.resize(candidates);
}

void merge_pair_range(const BlockPairs& pairs, BlockPairs& out,
                      const std::vector<std::uint64_t>& cand, const std::vector<double>& inv_mass,
                      const std::vector<std::uint16_t>& mat, const PairTable& table,
                      std::int32_t b0, std::int32_t b1, std::vector<double>& dropped) {
  // The blocks' slices: candidates from (b0, 0) up to (b1, 0), old pairs from i = b0 up to b1.
  const auto [k0, k1] =
      first_block_slice(cand, static_cast<std::uint32_t>(b0), static_cast<std::uint32_t>(b1));
  std::size_t o = static_cast<std::size_t>(std::lower_bound(pairs.i.begin(), pairs.i.end(), b0) -
                                           pairs.i.begin());
  const std::size_t o1 = static_cast<std::size_t>(
      std::lower_bound(pairs.i.begin() + static_cast<std::ptrdiff_t>(o), pairs.i.end(), b1) -
      pairs.i.begin());
  auto drop = [&](std::size_t q) {
    if (pairs.active[q])
      dropped.push_back(0.5 * pairs.ft[q] * pairs.ft[q] /
                        table(mat[pairs.i[q]], mat[pairs.j[q]]).kt);
  };
  for (std::size_t k = k0; k < k1; ++k) {
    const std::int32_t a = static_cast<std::int32_t>(key_hi(cand[k]));
    const std::int32_t b = static_cast<std::int32_t>(key_lo(cand[k]));
    // Old pairs not among the candidates are dropped.
    while (o < o1 && pair_key(pairs.i[o], pairs.j[o]) < cand[k]) drop(o++);
    out.i[k] = a, out.j[k] = b;
    const bool kept = o < o1 && pairs.i[o] == a && pairs.j[o] == b;
    // A kept pair's dashpot is the same two blocks' (masses and materials are fixed at a block's
    // creation): copied, not recomputed (a table look-up and a square root per pair).
    out.cn[k] = kept ? pairs.cn[o] : dashpot(table(mat[a], mat[b]), inv_mass[a] + inv_mass[b]);
    out.ft[k] = kept ? pairs.ft[o] : 0.0;
    out.active[k] = kept ? pairs.active[o] : 0;
    out.fn[k] = kept ? pairs.fn[o] : 0.0;
    if (out.rolling_history) out.mr[k] = kept ? pairs.mr[o] : 0.0;
    if (kept) ++o;
  }
  while (o < o1) drop(o++);
}

double merge_wall_contacts(WallContacts& wc, const std::vector<std::uint64_t>& cand,
                           const WallPieces& walls, const std::vector<double>& inv_mass,
                           const std::vector<std::uint16_t>& mat, const PairTable& table) {
  WallContacts out;
  // Collapse (block, piece) candidates into (block, group) contacts with a piece range.
  for (std::size_t k = 0; k < cand.size(); ++k) {
    const std::int32_t b = static_cast<std::int32_t>(key_hi(cand[k]));
    const std::int32_t p = static_cast<std::int32_t>(key_lo(cand[k]));
    const std::int32_t g = walls.pieces[p].group;
    if (!out.block.empty() && out.block.back() == b && out.group.back() == g) {
      out.hi.back() = std::max(out.hi.back(), p);
      out.lo.back() = std::min(out.lo.back(), p);
      continue;
    }
    out.block.push_back(b), out.group.push_back(g), out.lo.push_back(p), out.hi.push_back(p);
  }
  const std::size_t n = out.block.size();
  out.piece.assign(n, -1), out.ft.assign(n, 0.0), out.cn.assign(n, 0.0), out.active.assign(n, 0);
  out.fn.assign(n, 0.0), out.fx.assign(n, 0.0), out.fy.assign(n, 0.0), out.tq.assign(n, 0.0);
  out.px.assign(n, 0.0), out.py.assign(n, 0.0);
  out.rolling_history = wc.rolling_history;
  if (out.rolling_history) out.mr.assign(n, 0.0);
  double dropped = 0.0;
  std::size_t o = 0;
  auto key = [](const WallContacts& w, std::size_t k) { return pair_key(w.block[k], w.group[k]); };
  for (std::size_t k = 0; k < n; ++k) {
    const std::int32_t b = out.block[k];
    const int wm = walls.wall_material[walls.groups[out.group[k]].wall];
    const PairParams& pp = table(mat[b], wm);
    out.cn[k] = pp.zeta > 0.0 ? 2.0 * pp.zeta * std::sqrt(pp.kn / inv_mass[b]) : 0.0;
    while (o < wc.size() && key(wc, o) < key(out, k)) {
      if (wc.active[o]) {
        const int om = walls.wall_material[walls.groups[wc.group[o]].wall];
        dropped += 0.5 * wc.ft[o] * wc.ft[o] / table(mat[wc.block[o]], om).kt;
      }
      ++o;
    }
    if (o < wc.size() && key(wc, o) == key(out, k)) {
      out.ft[k] = wc.ft[o], out.active[k] = wc.active[o], out.piece[k] = wc.piece[o];
      out.fn[k] = wc.fn[o], out.fx[k] = wc.fx[o], out.fy[k] = wc.fy[o], out.tq[k] = wc.tq[o];
      out.px[k] = wc.px[o], out.py[k] = wc.py[o];
      if (out.rolling_history) out.mr[k] = wc.mr[o];
      ++o;
    }
  }
  for (; o < wc.size(); ++o)
    if (wc.active[o]) {
      const int wm = walls.wall_material[walls.groups[wc.group[o]].wall];
      dropped += 0.5 * wc.ft[o] * wc.ft[o] / table(mat[wc.block[o]], wm).kt;
    }
  wc = std::move(out);
  return dropped;
}

}  // namespace dem
