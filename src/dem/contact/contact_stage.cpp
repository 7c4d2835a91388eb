#include "contact/contact_stage.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>

#include "block_ranges.hpp"
#include "contact/disc_disc.hpp"
#include "contact/disc_disc_x2.hpp"
#include "contact/disc_disc_x4.hpp"
#include "contact/disc_wall.hpp"
#include "contact/effect_kernels.hpp"
#include "contact/poly_kernels.hpp"
#include "parallel.hpp"
#include "simd.hpp"

namespace dem {

PairScatter begin_block_chunk(World& w, std::size_t c) {
  // The chunk's blocks start from zero; its foreign lists from empty.
  const std::size_t n = w.s.blocks.size(), b = c * kBlockChunk, e = std::min(n, b + kBlockChunk);
  std::fill(w.pair_sums.begin() + static_cast<std::ptrdiff_t>(b),
            w.pair_sums.begin() + static_cast<std::ptrdiff_t>(e), BlockForce{});
  // The end of the thread range that holds the chunk (w.block_cut, this step's; all blocks when
  // there is none).
  std::size_t split = n;
  const std::vector<std::size_t>& cut = w.block_cut;
  for (std::size_t q = 1; q < cut.size(); ++q)
    if (b < cut[q]) {
      split = std::max(e, std::min(n, cut[q]));
      break;
    }
  ForeignList& f = w.foreign[c];
  f.v.clear(), f.later.clear();
  f.split = static_cast<std::int32_t>(split);
  return {w.pair_sums.data(), static_cast<std::int32_t>(e), f.split, &f.v, &f.later};
}

namespace {
template <bool D, bool F, bool One, int kLanes>
void pairs_kernel(World& w, std::size_t c, KernelEnergy& en) {
  const PairScatter out = begin_block_chunk(w, c);
  if constexpr (kLanes == 4) {  // four pairs at a time (contact/disc_disc_x4.hpp)
    static const PairRange x4 = disc_disc_x4_kernel(D, F, One);
    x4(w.hot.data(), w.s.blocks, w.s.pairs, w.table, w.dt, w.pair_chunk[c], w.pair_chunk[c + 1],
       out, en);
    return;
  }
#if defined(__SSE2__)
  if constexpr (One && kLanes == 2) {  // two pairs at a time (contact/disc_disc_x2.hpp)
    disc_disc_range_x2<D, F>(w.hot.data(), w.s.pairs, w.table, w.dt, w.pair_chunk[c],
                             w.pair_chunk[c + 1], out, en);
    return;
  }
#endif
  disc_disc_range<D, F, One>(w.s.blocks, w.hot.data(), w.s.pairs, w.table, w.dt, w.pair_chunk[c],
                             w.pair_chunk[c + 1], out, en);
}
// The widest kernel to use (simd.hpp: simd_lanes); all give the same bits. Discs of several
// materials: four lanes, or the scalar loop (no two-lane kernel looks parameters up).
template <bool D, bool F>
auto pick_pairs(bool one) {
  const int lanes = simd_lanes();
  if (!one) return lanes == 4 ? pairs_kernel<D, F, false, 4> : pairs_kernel<D, F, false, 1>;
  return lanes == 4 ? pairs_kernel<D, F, true, 4>
                    : (lanes == 2 ? pairs_kernel<D, F, true, 2> : pairs_kernel<D, F, true, 1>);
}
template <bool D, bool F>
void walls_kernel(World& w, std::size_t b, std::size_t e, KernelEnergy& en) {
  disc_wall_range<D, F>(w.s.blocks, w.s.wall_contacts, w.walls, w.table, w.dt, b, e, en);
}
}  // namespace

// The contact stage's cut: w.chunk_cut (team + 1 block chunk indices) so each range of chunks
// takes about the same time, the same cut in blocks into w.block_cut (block_ranges.hpp), and
// w.wall_cut (team + 1 wall chunk indices), each wall chunk going to the range that holds its
// first contact's block (wall contacts are sorted by block: Incidence::wall_offset). A chunk's
// time is what its pairs and wall chunks took over the last steps (w.chunk_cost, smoothed):
// pairs differ in cost (far apart, touching, in the step's window), so equal counts are not
// equal work; before any timing, the counts of disc pairs plus wall contacts.
void cut_work(World& w, std::size_t cb, int team) {
  const std::size_t n = w.s.blocks.size(), nw = w.s.wall_contacts.size();
  const std::size_t t = static_cast<std::size_t>(team);
  const std::vector<std::int32_t>& woff = w.incidence.wall_offset;
  const bool walls_known = woff.size() == n + 1;
  const bool timed = w.chunk_cost.size() == cb;
  std::vector<double>& pre = w.cut_prefix;  // the work of the block chunks before chunk c
  pre.assign(cb + 1, 0.0);
  for (std::size_t c = 0; c < cb; ++c) {
    const std::size_t b = c * kBlockChunk, e = std::min(n, b + kBlockChunk);
    const double count =
        static_cast<double>(w.pair_chunk[c + 1] - w.pair_chunk[c] +
                            (walls_known ? static_cast<std::size_t>(woff[e] - woff[b]) : 0));
    pre[c + 1] = pre[c] + (timed ? w.chunk_cost[c] : count);
  }
  // The nearest chunk edge to each equal share of the work.
  std::vector<std::size_t> edge(t + 1, cb);
  edge[0] = 0;
  const double total = pre[cb];
  std::size_t c = 0;
  for (std::size_t q = 1; q < t; ++q) {
    const double goal = total * static_cast<double>(q) / static_cast<double>(t);
    while (c < cb && pre[c + 1] <= goal) ++c;
    if (c < cb && goal - pre[c] > pre[c + 1] - goal) ++c;  // the nearer chunk edge
    edge[q] = c;
  }
  // Last step's cut stays while its longest range is within kCutSlack of the new cut's: moving
  // an edge moves a chunk's blocks, with their lines, from one core's caches to the other's, and
  // the measured times are noisy (docs/performance.md, Threads: at 40,000 discs on two threads
  // the cut moved 50-92 times in 1,000 steps without this, 2-6 times with it).
  auto longest = [&](const std::vector<std::size_t>& e) {
    double m = 0.0;
    for (std::size_t q = 0; q < t; ++q) m = std::max(m, pre[e[q + 1]] - pre[e[q]]);
    return m;
  };
  const std::vector<std::size_t>& last = w.chunk_cut;
  const bool keep = timed && last.size() == t + 1 && last.back() == cb &&
                    longest(last) <= (1.0 + kCutSlack) * longest(edge);
  if (!keep) w.chunk_cut.swap(edge);
  w.block_cut.assign(t + 1, n);
  w.wall_cut.assign(t + 1, (nw + kChunk - 1) / kChunk);
  w.block_cut[0] = w.wall_cut[0] = 0;
  for (std::size_t q = 1; q < t; ++q) {
    w.block_cut[q] = std::min(n, w.chunk_cut[q] * kBlockChunk);
    const std::size_t first = walls_known ? static_cast<std::size_t>(woff[w.block_cut[q]]) : nw;
    w.wall_cut[q] = (first + kChunk - 1) / kChunk;
  }
}

ContactStage::ContactStage(const World& w) {
  // Every disc of one material (pair_params.hpp: disc_material): its parameters are hoisted out of
  // the loop, no table look-up per pair, and the widest kernels serve.
  const bool one = w.table.disc_material >= 0;
  if (w.dashpot && w.friction)
    pairs_ = pick_pairs<true, true>(one), walls_ = walls_kernel<true, true>;
  if (w.dashpot && !w.friction)
    pairs_ = pick_pairs<true, false>(one), walls_ = walls_kernel<true, false>;
  if (!w.dashpot && w.friction)
    pairs_ = pick_pairs<false, true>(one), walls_ = walls_kernel<false, true>;
  if (!w.dashpot && !w.friction)
    pairs_ = pick_pairs<false, false>(one), walls_ = walls_kernel<false, false>;
  if (w.rolling || w.cohesion) {  // the effect kernels (contact/effect_kernels.hpp)
    walls_ = pick_effect_kernels(w.dashpot, w.friction, one, w.rolling, w.cohesion).walls;
    // The disc pairs take an effect's kernel only when they can have it: with every disc of one
    // material whose rolling or cohesion is zero (only a wall's material has it), the plain
    // kernel gives the same bits (the effect kernels skip the effect where its parameter is 0).
    const bool rolling = w.rolling && (!one || w.table.disc_pair().rolling > 0.0);
    const bool cohesion = w.cohesion && (!one || w.table.disc_pair().cohesion > 0.0);
    if (rolling || cohesion)
      pairs_ = pick_effect_kernels(w.dashpot, w.friction, one, rolling, cohesion).pairs;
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
  {
    // pair_chunk[c]: chunk c's first pair, the lower bound of its first block in the sorted i.
    // The pairs change only at a search, a re-ordering or a removal; rather than track those,
    // the last step's bounds are checked (two neighbouring entries a chunk, mostly one cache
    // line) and searched for again only where they no longer hold: a binary search's first probes
    // go to memory once the pairs are out of cache (0.43 against 0.13-0.28 ns a disc a step at
    // 1e6 discs; docs/performance.md, Scaling with N).
    const std::int32_t* pi = w.s.pairs.i.data();
    const bool had = w.pair_chunk.size() == cb + 1;
    w.pair_chunk.resize(cb + 1);
    for (std::size_t c = 0; c < cb; ++c) {
      const std::int32_t first = static_cast<std::int32_t>(c * kBlockChunk);
      const std::size_t q = w.pair_chunk[c];
      const bool holds =
          had && q <= np && (q == np || pi[q] >= first) && (q == 0 || pi[q - 1] < first);
      if (!holds)
        w.pair_chunk[c] = static_cast<std::size_t>(std::lower_bound(pi, pi + np, first) - pi);
    }
    w.pair_chunk[cb] = np;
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
  // Which thread takes which chunks: each a contiguous range of block chunks with their disc
  // pairs and the wall chunks that start among its blocks, cut so that every range takes about
  // the same time (cut_work; block_ranges.hpp: the per-block loops use the same ranges).
  // Any cut gives the same results: chunks are fixed, and so is the order of their sums.
  const int team = work > kParallelPairs ? std::max(1, omp_get_max_threads()) : 1;
  w.contact_team = team;  // the per-block loops follow (block_ranges.cpp)
  cut_work(w, cb, team);
  const BlockRanges ranges = block_ranges(w);
  if (poly_pairs_) update_poly_world(w);               // on the same threads and ranges
  if (w.hot_step != w.s.steps || w.hot.size() != n) {  // the drift did not write it this step
    w.hot.resize(n);
    HotBlock* hot = w.hot.data();
#pragma omp parallel num_threads(ranges.count) if (ranges.count > 1)
    for_my_ranges(ranges, omp_get_thread_num(), omp_get_num_threads(),
                  [&](std::size_t b, std::size_t e) {
                    for (std::size_t k = b; k < e; ++k)
                      hot[k] = {B.x[k], B.y[k], B.vx[k], B.vy[k], B.spin[k], B.radius[k]};
                  });
  }
  w.hot_step = ~std::uint64_t{0};  // used: a later run in this step copies afresh
  w.chunk_diss.assign(chunks, 0.0);
  w.chunk_contacts.assign(chunks, 0);
  auto* self = this;
  // With several threads each chunk is timed, for the next step's cut (cut_work).
  const bool timing = team > 1;
  if (timing) w.chunk_time.assign(c1, 0.0);
  auto chunk = [&](std::size_t uc) {
    const auto t0 =
        timing ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
    KernelEnergy e;
    if (uc < c0)
      self->pairs_(w, uc, e);
    else if (uc < c1)
      self->walls_(w, (uc - c0) * kChunk, std::min(nw, (uc - c0 + 1) * kChunk), e);
    else if (uc < c2)
      self->poly_pairs_(w, (uc - c1) * kPolyChunk, std::min(npp, (uc - c1 + 1) * kPolyChunk), e);
    else
      self->poly_walls_(w, (uc - c2) * kPolyChunk, std::min(npw, (uc - c2 + 1) * kPolyChunk), e);
    w.chunk_diss[uc] = e.dissipated;
    w.chunk_contacts[uc] = e.contacts;
    if (timing && uc < c1)
      w.chunk_time[uc] =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  // The pairs whose j lies beyond the chunk of their i: chunk by chunk, in pair order, once every
  // chunk has run (the second parallel region below). With several threads each adds only into its
  // own range of blocks, so each block still takes its forces in that order, and reads only the
  // lists that can hold forces for its range: a chunk's first list holds j in [the chunk's end,
  // split), the second j >= split (pair_scatter.hpp). So a thread reads its own chunks' first
  // lists, which it wrote, and the earlier ranges' second lists, which are short.
  BlockForce* sums = w.pair_sums.data();
  const ForeignList* foreign = w.foreign.data();
  auto add_foreign = [&](std::size_t b, std::size_t e) {
    const std::size_t width = e - b;
    auto add = [&](const std::vector<ForeignForce>& list) {
      for (const ForeignForce& f : list) {
        if (static_cast<std::size_t>(f.j) - b >= width) continue;  // not in [b, e)
        BlockForce& s = sums[f.j];
        s.fx += f.fx, s.fy += f.fy, s.tq += f.tq;
      }
    };
    for (std::size_t c = 0; c < cb && c * kBlockChunk < e; ++c) {
      const std::size_t chunk_end = std::min(n, (c + 1) * kBlockChunk);
      const std::size_t split = static_cast<std::size_t>(foreign[c].split);
      if (chunk_end < e && split > b) add(foreign[c].v);
      if (split < e) add(foreign[c].later);
    }
  };
  const std::size_t *chunk_cut = w.chunk_cut.data(), *wall_cut = w.wall_cut.data();
#pragma omp parallel num_threads(team) if (team > 1)
  {
    for (int q = omp_get_thread_num(); q < team; q += omp_get_num_threads()) {
      for (std::size_t c = chunk_cut[q]; c < chunk_cut[q + 1]; ++c) chunk(c);
      for (std::size_t c = wall_cut[q]; c < wall_cut[q + 1]; ++c) chunk(c0 + c);
    }
#pragma omp for schedule(dynamic, 1) nowait
    for (std::ptrdiff_t c = static_cast<std::ptrdiff_t>(c1); c < chunks; ++c)
      chunk(static_cast<std::size_t>(c));
  }
#pragma omp parallel num_threads(ranges.count) if (ranges.count > 1)
  for_my_ranges(ranges, omp_get_thread_num(), omp_get_num_threads(), add_foreign);
  if (timing) {  // each block chunk's time, with the wall chunks that start among its blocks
    for (std::size_t q = c0; q < c1; ++q)
      w.chunk_time[static_cast<std::size_t>(w.s.wall_contacts.block[(q - c0) * kChunk]) /
                   kBlockChunk] += w.chunk_time[q];
    if (w.chunk_cost.size() != cb) w.chunk_cost.assign(cb, -1.0);
    for (std::size_t c = 0; c < cb; ++c)
      w.chunk_cost[c] = smoothed_chunk_cost(w.chunk_cost[c], w.chunk_time[c]);
  }
  double diss = 0.0;
  int contacts = 0;
  for (std::ptrdiff_t c = 0; c < chunks; ++c)
    diss += w.chunk_diss[c], contacts += w.chunk_contacts[c];
  w.s.energy.dissipated += diss;
  w.step_dissipated = diss;
  w.step_contacts = contacts;
}

}  // namespace dem
