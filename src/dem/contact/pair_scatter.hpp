// Where the disc-pair kernel puts its forces: straight into per-block sums (a scatter), in a
// fixed order that does not depend on the thread count.
// Rationale: writing each pair's force to a record and gathering the records per block (by an
// incidence list) costs a 32-byte store per pair and a random read per pair end, ~15 % of a
// dense pile's step. Instead the blocks are cut into fixed chunks (kBlockChunk blocks, whatever
// the thread count); pairs are sorted by their first block i, so each chunk owns the pairs whose
// i it holds. A chunk adds a pair's force to i and, when j is in the chunk too, to j; a j in a
// later chunk gets the force through the chunk's `foreign` list, added after all chunks ran,
// chunk by chunk. So every block sums its forces in one order: its own chunk's pairs in pair
// order, then the pairs from earlier chunks in chunk order. Chunks run in parallel without
// sharing a block, and 1 or 2 threads give bit-identical sums. A chunk's foreign forces are kept
// in two lists, split where the thread range holding the chunk ends: those for its own range
// (nearly all: j - i < 1,024 for 99.8 % of the pairs), which the same thread adds afterwards
// from its own cache, and those for later ranges. For any j both lists keep pair order, and all
// of one chunk's forces on j are in one of them, so the split changes no sum.
#pragma once
#include <cstdint>
#include <vector>

namespace dem {

inline constexpr std::size_t kBlockChunk = 2048;  // blocks per fixed chunk

struct BlockForce {
  double fx = 0.0, fy = 0.0, tq = 0.0;  // N, N m: this step's sum of the block's disc pairs
};

// A pair's force on j where j lies beyond the chunk of its i.
struct ForeignForce {
  std::int32_t j;
  double fx, fy, tq;
};

// A chunk's foreign list, alone in its cache lines: chunks running on different threads push to
// their lists at the same time, and vector headers side by side would share a line (every
// push_back writes the header's end pointer), bouncing it between the cores.
struct alignas(64) ForeignList {
  std::vector<ForeignForce> v;      // j in [the chunk's end, split)
  std::vector<ForeignForce> later;  // j >= split
  std::int32_t split = 0;           // where the chunk's thread range ended when it ran
};

// One chunk's view: the shared sums and the chunk's own foreign lists.
struct PairScatter {
  BlockForce* acc = nullptr;
  std::int32_t own_end = 0;  // blocks below this index are the chunk's (or earlier, for i)
  std::int32_t split = 0;    // foreign j below this index go to `foreign`, the rest to `later`
  std::vector<ForeignForce>* foreign = nullptr;
  std::vector<ForeignForce>* later = nullptr;

  void add(std::int32_t i, std::int32_t j, double fx, double fy, double ti, double tj) const {
    BlockForce& a = acc[i];
    a.fx -= fx, a.fy -= fy, a.tq += ti;
    if (j < own_end) {
      BlockForce& b = acc[j];
      b.fx += fx, b.fy += fy, b.tq += tj;
    } else {
      (j < split ? foreign : later)->push_back({j, fx, fy, tj});
    }
  }
};

struct World;
// Zeroes a block chunk's sums and empties its foreign lists; returns the chunk's view, split at
// the end of the contact stage's thread range that holds the chunk (contact_stage.cpp; the
// disc-pair kernels call it first).
PairScatter begin_block_chunk(World& w, std::size_t chunk);

}  // namespace dem
