// NbsSearch: Munjiza & Andrews' "no binary search" contact detection (NBS, 1998).
// Rationale: blocks are mapped into cells first by row, then by column within the row, and a
// cell (i, j) is checked only against itself and (i-1, j), (i-1, j-1), (i, j-1), (i+1, j-1), so
// every pair is seen once. Munjiza builds the row and column lists with head arrays as long as
// the domain has rows and columns; we build the same row-then-column lists with a sort of the
// blocks' (row, column) keys instead, and walk the lower row with a pointer that only advances
// (still no binary search). Memory is then O(N) whatever the domain's size or the blocks'
// spread: a run-out 1000 times longer than the pile costs no more memory. Walls: each piece is
// matched with the occupied cells of its bounding rectangle (one binary search per row of the
// rectangle; a piece's rectangle is at most a cell thick), so a long floor under empty ground
// costs neither memory nor time.
#pragma once
#include "search/search.hpp"

namespace dem {

class NbsSearch final : public Search {
 public:
  void find(const SearchInput& in, Candidates& out) override;
  std::size_t memory_bytes() const override;
  const char* name() const override { return "nbs"; }

 private:
  struct Cell {
    std::uint64_t key;         // row << 32 | column
    std::uint32_t begin, end;  // range in order_
  };
  std::vector<std::uint64_t> keyed_;  // (cell key, block) sort buffer, stored as key*|block
  std::vector<std::uint64_t> tmp_;    // radix sort scratch
  std::vector<std::uint32_t> order_;  // blocks in cell order
  std::vector<Cell> cells_;
};

}  // namespace dem
