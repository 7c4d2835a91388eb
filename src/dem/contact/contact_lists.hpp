// Persistent contact lists with history, in contiguous arrays.
// Rationale: a candidate pair from the search lives here until the next search; its tangential
// spring (history) is carried across searches by merging the old and new sorted key lists, and
// is dropped (with its energy counted as dissipated) when the pair separates. Block-block pairs
// and block-wall contacts are separate lists so each gets its own specialised kernel. The
// forces are summed per block in a fixed order (contact/pair_scatter.hpp, then the wall contacts
// by the incidence list), so results are bit-identical whatever the thread count, margin or
// search method.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "model/wall_pieces.hpp"
#include "search/search.hpp"

namespace dem {

// What the pair loop reads of a block, packed in one cache line's worth (Box2D's hot/cold
// split): the partner j is a random access, and one line beats six arrays. 16-byte aligned:
// the drift may write it with non-temporal stores (integrate/drift_blocks.hpp).
struct alignas(16) HotBlock {
  double x, y, vx, vy, spin, radius;
};

// Force and torques of one polygon pair, packed: the force gather reads them by pair index.
// (Disc pairs add theirs straight into the blocks' sums: contact/pair_scatter.hpp.)
struct PairForce {
  double fx = 0.0, fy = 0.0;  // N, force on j (on i: the opposite); exactly 0 when not touching
  double ti = 0.0, tj = 0.0;  // N m, torques on i and j
};

struct BlockPairs {
  std::vector<std::int32_t> i, j;    // block indices, i < j
  std::vector<double> ft;            // N, tangential spring force (history, along t)
  std::vector<double> cn;            // N s/m, normal dashpot coefficient
  std::vector<std::uint8_t> active;  // touching at the last evaluation
  std::vector<double> fn;            // N, normal force (>= 0)
  // Rolling resistance (contact/rolling.hpp): the rolling spring's moment on i (N m), kept only
  // when the scene has rolling (rolling_history set at build; empty otherwise).
  std::vector<double> mr;
  bool rolling_history = false;
  std::size_t size() const { return i.size(); }
  void resize(std::size_t n);
  // Every per-pair array (mr empty without rolling), for code that permutes whole entries.
  template <class F>
  void for_each_array(F&& f) {
    f(i), f(j), f(ft), f(cn), f(active), f(fn), f(mr);
  }
};

// The disc-pair kernels' arrays as locals, taken in one line:
//   const auto [pi, pj, pft, pfn, pcn, pact] = pair_streams(P);
// The kernels store bytes (`active`), and a byte store may alias anything, so arrays read
// through a reference to the lists would be read again after every such store.
struct PairStreams {
  const std::int32_t *i, *j;
  double *ft, *fn;
  const double* cn;
  std::uint8_t* active;
};
inline PairStreams pair_streams(BlockPairs& P) {
  return {P.i.data(), P.j.data(), P.ft.data(), P.fn.data(), P.cn.data(), P.active.data()};
}

struct WallContacts {
  std::vector<std::int32_t> block;
  std::vector<std::int32_t> group;   // smooth wall group (WallPieces::groups)
  std::vector<std::int32_t> lo, hi;  // candidate pieces [lo, hi] of that group
  std::vector<std::int32_t> piece;   // the piece in contact at the last evaluation
  std::vector<double> ft, cn;
  std::vector<std::uint8_t> active;
  std::vector<double> fn, fx, fy, tq;  // force and torque on the block
  std::vector<double> px, py;          // m, contact point on the wall
  std::vector<double> mr;              // N m, rolling moment on the block (only with rolling)
  bool rolling_history = false;
  std::size_t size() const { return block.size(); }
  void resize(std::size_t n);
  template <class F>
  void for_each_array(F&& f) {  // every per-contact array (mr empty without rolling)
    f(block), f(group), f(lo), f(hi), f(piece), f(ft), f(cn), f(active), f(fn), f(fx), f(fy);
    f(tq), f(px), f(py), f(mr);
  }
};

// For each block, its wall contacts (disc pairs add their forces straight into the blocks' sums,
// contact/pair_scatter.hpp).
struct Incidence {
  std::vector<std::int32_t> wall_offset;  // n + 1, into WallContacts (sorted by block)
  void build(const WallContacts& w, std::size_t n_blocks);
};

// Replace `pairs` by the candidates, carrying history of pairs present in both, in three steps:
// begin_pair_merge sizes `scratch` for the candidates; merge_pair_range writes the entries of
// the candidates whose first block lies in [b0, b1) at the candidates' own indices (so ranges
// of blocks may be merged on different threads, each reading and writing only its blocks'
// slices of the lists, all sorted by (i, j)), and appends to `dropped`, in list order, the
// tangential strain energy (J) of each active contact of those blocks that was dropped;
// finish_pair_merge swaps `scratch` in (it returns holding the old list: kept between
// searches, its storage is reused, so a search faults in no fresh pages; at 1e6 discs a list is
// ~75 MB).
void begin_pair_merge(const BlockPairs& pairs, BlockPairs& scratch, std::size_t candidates);
void merge_pair_range(const BlockPairs& pairs, BlockPairs& scratch,
                      const std::vector<std::uint64_t>& candidates,
                      const std::vector<double>& inv_mass, const std::vector<std::uint16_t>& mat,
                      const struct PairTable& table, std::int32_t b0, std::int32_t b1,
                      std::vector<double>& dropped);
inline void finish_pair_merge(BlockPairs& pairs, BlockPairs& scratch) {
  std::swap(pairs, scratch);
}
// Recomputes every pair's dashpot coefficient from the blocks (the merge copies a kept pair's):
// for lists that come from outside, a checkpoint.
void refresh_dashpots(BlockPairs& pairs, const std::vector<double>& inv_mass,
                      const std::vector<std::uint16_t>& mat, const struct PairTable& table);
double merge_wall_contacts(WallContacts& wc, const std::vector<std::uint64_t>& candidates,
                           const WallPieces& walls, const std::vector<double>& inv_mass,
                           const std::vector<std::uint16_t>& mat, const struct PairTable& table);

}  // namespace dem
