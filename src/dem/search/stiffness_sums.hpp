// The per-block stiffness sums behind the critical time step (w.stiffness_sum), by ranges of
// blocks that may run on different threads, with the same bits as one pass over the lists.
// Rationale: one pass adds each disc pair's term into both blocks' sums in pair order (pairs
// sorted by (i, j)), then each wall contact's term. So a block's sum takes first its terms as
// the second block (j) of pairs whose first block lies below its range, then its own range's
// pairs in order, then its wall contacts. A range therefore runs in two phases, a barrier
// between them: (1) it lists the terms of its pairs whose j lies beyond it (the seam: a few per
// cent of the pairs), in order; (2) it adds the lower ranges' seam terms that fall in its
// blocks, in range order, then its own pairs' terms (a seam pair's taken from its list, not
// computed twice) and its blocks' wall contacts. Each range writes only its own blocks' sums, and
// reads positions mostly of its own blocks: the contact stage's cut (block_ranges.hpp) keeps
// those on the core that moved them.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

namespace dem {

struct World;

// The terms of blocks [b0, b1)'s pairs whose second block lies at or beyond b1: (j, term) in
// pair order. `keys`: the pairs' keys (sorted, the order of w.s.pairs).
using SeamTerms = std::vector<std::pair<std::int32_t, double>>;
void stiffness_seam(const World& w, const std::vector<std::uint64_t>& keys, std::int32_t b0,
                    std::int32_t b1, SeamTerms& seam);

// w.stiffness_sum[b0, b1) (sized by the caller): seams[0 .. range) are the lower ranges' seam
// terms, seams[range] this range's own.
void stiffness_range(World& w, const std::vector<std::uint64_t>& keys, std::int32_t b0,
                     std::int32_t b1, const std::vector<SeamTerms>& seams, std::size_t range);

}  // namespace dem
