// Which blocks each thread works on in the per-block loops (drift, force gather, kick, and the
// effects' loops: damping, pore fluid, polygon vertices).
// Rationale: on this kind of machine a cache line written by one core and read by the other
// costs 1.3-2 times a line the reader wrote itself, and the step passes the same blocks through
// several loops. So every loop gives a thread the same blocks: the contiguous ranges whose disc
// pairs and wall contacts that thread computes in the contact stage, cut there so the threads
// take about the same time (contact_stage.cpp: cut_work). Each loop is element by element, so which
// thread runs a block changes no result; the ranges only decide where the data lives. For the
// same reason these loops run on as many threads as the contact stage did (not by their own
// size threshold): at 10,000 discs the contact stage runs on two threads and the loops, serial,
// then wrote lines the other core had read, and the drift took 9 ns a block instead of 2.7.
#pragma once
#include <cstddef>
#include <vector>

namespace dem {

struct World;

struct BlockRanges {
  const std::size_t* at = nullptr;  // count + 1 block indices: range q is [at[q], at[q + 1])
  int count = 1;                    // ranges (threads); 1 below the parallel threshold
};

// The ranges for a loop over all blocks: the contact stage's cut when it fits the current
// block count and the contact stage's thread count, an even cut otherwise (written into
// w.block_cut).
BlockRanges block_ranges(World& w);

// Inside `#pragma omp parallel num_threads(r.count) if (r.count > 1)`: calls f(begin, end) for
// this thread's range (and, if the team is smaller than asked for, for the ranges left over).
template <class F>
void for_my_ranges(const BlockRanges& r, int thread, int team, F&& f) {
  for (int q = thread; q < r.count; q += team) f(r.at[q], r.at[q + 1]);
}

// The same for loops over fixed chunks of `chunk` blocks (a chunk's result summed as one, so a
// chunk must not be split): calls f(c) for each chunk c whose first block lies in this thread's
// ranges. The contact stage's cut falls on kBlockChunk edges, so with that chunk size a thread's
// chunks are exactly its blocks.
template <class F>
void for_my_chunks(const BlockRanges& r, std::size_t chunk, int thread, int team, F&& f) {
  for (int q = thread; q < r.count; q += team)
    for (std::size_t c = (r.at[q] + chunk - 1) / chunk; c * chunk < r.at[q + 1]; ++c) f(c);
}

}  // namespace dem
