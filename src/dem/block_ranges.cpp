// The per-block loops' ranges (block_ranges.hpp).
#include "block_ranges.hpp"

#include <omp.h>

#include <algorithm>

#include "parallel.hpp"
#include "world.hpp"

namespace dem {

BlockRanges block_ranges(World& w) {
  const std::size_t n = w.s.blocks.size();
  // As many threads as the contact stage took (at most as many as there are now): a block
  // written by one core in these loops and read by the other in the contact stage, or the
  // reverse, costs more than the loop saves by staying serial (block_ranges.hpp). Before the
  // first contact pass, by the block count.
  const int t =
      w.contact_team > 0
          ? std::min(w.contact_team, omp_get_max_threads())
          : (static_cast<std::ptrdiff_t>(n) > kParallelBlocks ? omp_get_max_threads() : 1);
  std::vector<std::size_t>& cut = w.block_cut;
  const bool fits =
      cut.size() == static_cast<std::size_t>(t) + 1 && cut.front() == 0 && cut.back() == n;
  if (!fits) {
    cut.resize(static_cast<std::size_t>(t) + 1);
    for (int q = 0; q <= t; ++q)
      cut[q] = n * static_cast<std::size_t>(q) / static_cast<std::size_t>(t);
  }
  return {cut.data(), t};
}

}  // namespace dem
