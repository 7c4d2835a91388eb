// The search's two sorts, on one thread or several: the blocks by cell key (an LSD radix sort)
// and the candidate pairs by first block (a counting sort).
// Rationale: at 40,000 discs on two threads the search's serial parts (these sorts, the cells,
// the merge of the contact lists) made it the least parallel stage of the step (1.15x). Both
// sorts are stable counting sorts, split the textbook way: each thread counts its part, the
// counts give every (bucket, part) its place, each thread scatters its part. The output is the
// same element for element whatever the thread count, so results stay bitwise identical.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dem {

inline constexpr int kRadixBits = 11;  // bits a radix pass sorts on
// Keys from which the radix sort's passes are split across threads: below, the threads' shares
// of a bucket are a few keys each and their cache lines are written by both cores.
inline constexpr std::size_t kParallelRadix = std::size_t{1} << 17;

// Sorts v on the bits [0, bits) (stable; 11 bits a pass: 2,048 buckets keep the scatter's write
// positions in L1). `tmp` and `counts` are scratch kept between searches.
void radix_sort(std::vector<std::uint64_t>& v, std::vector<std::uint64_t>& tmp, int bits, int team,
                std::vector<std::uint32_t>& counts);

// A run of pair keys (i << 32 | j), as one thread's walk wrote them.
struct KeySpan {
  const std::uint64_t* keys = nullptr;
  std::size_t size = 0;
};

// Writes the keys of all `parts` into `sorted`, ordered by (i, j): a counting sort on i, then each
// i's few partners by a sorting network (2-4 of them) or insertion. O(pairs + blocks), and when the
// blocks are numbered in space (re-ordering, or a generator's rows) the scatter writes nearly in
// order. `start` and `cursors` are scratch kept between searches (no fresh pages to fault in).
// The `team` threads take ranges of first blocks: `cut` (team + 1 block indices, 0 to n_blocks)
// when given, even ranges otherwise; the result is the same.
void sort_by_first_block(const std::vector<KeySpan>& parts, std::size_t n_blocks, int team,
                         const std::size_t* cut, std::vector<std::uint32_t>& start,
                         std::vector<std::uint32_t>& cursors, std::vector<std::uint64_t>& sorted);

}  // namespace dem
