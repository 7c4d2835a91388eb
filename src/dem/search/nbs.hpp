// NbsSearch: Munjiza & Andrews' "no binary search" contact detection (NBS, 1998).
// Rationale: blocks are mapped into cells first by row, then by column within the row, and a
// cell (i, j) is checked only against itself and (i-1, j), (i-1, j-1), (i, j-1), (i+1, j-1), so
// every pair is seen once. Munjiza builds the row and column lists with head arrays as long as
// the domain has rows and columns; we build the same row-then-column lists with a sort of the
// blocks' (row, column) keys instead, and walk the lower row with a pointer that only advances
// (still no binary search). Memory is then O(N) whatever the domain's size or the blocks'
// spread: a run-out 1000 times longer than the pile costs no more memory. The columns are cut
// into bands 256 cells wide, walked one after the other (rows within a band), so the blocks one
// stretch of the walk touches sit within a band's width, not across a whole row of a 10,000-disc
// wide pile; a cell on a band's edge finds its neighbours in the next band with a pointer that
// only advances, too. (A pile narrower than a band is walked row by row, the order in which a
// generator numbers its blocks: the walk then reads the blocks nearly in turn. Bands 32 cells
// wide were 2-8 % slower a search at 40,000 discs and no faster at 1e6: docs/performance.md.) The
// walk reads a copy of the blocks made in walk order and writes pairs without a branch. Walls: each
// piece is matched with the occupied cells of its bounding rectangle (one binary search per row and
// occupied band of the rectangle; a piece's rectangle is at most a cell thick), so a long floor
// under empty ground costs neither memory nor time.
#pragma once
#include "search/search.hpp"

namespace dem {

class NbsSearch final : public Search {
 public:
  // Cells are walked in bands of 2^kBandBits columns (row by row within a band): the blocks a
  // walk touches stay within a band's width, not a whole row of a wide domain.
  static constexpr int kBandBits = 8;
  void find(const SearchInput& in, Candidates& out) override;
  std::size_t memory_bytes() const override;
  const char* name() const override { return "nbs"; }

 private:
  struct Cell {
    std::uint64_t key;         // walk order: band, row, column within the band (nbs.cpp)
    std::uint32_t begin, end;  // range in pts_
  };
  std::vector<std::uint64_t> keyed_;    // (cell key, block) sort buffer, stored as key*|block
  std::vector<std::uint64_t> tmp_;      // radix sort scratch
  std::vector<std::uint32_t> counts_;   // radix sort's counts (2,048 per thread)
  std::vector<std::uint32_t> start_;    // pair sort's first pair of each block
  std::vector<std::uint32_t> cursors_;  // pair sort's places, block by block
  std::vector<Cell> cells_;
  struct WalkBlock {
    double x, y, r;
    std::uint32_t id;
  };
  std::vector<WalkBlock> pts_;  // the blocks in walk order, copied (the walk reads them in turn)
  std::vector<std::size_t> band_start_;                 // each band's first cell (+ the end)
  std::vector<std::vector<std::uint64_t>> walk_lists_;  // threads 1.. write their pairs here
  std::vector<std::vector<Cell>> cell_lists_;           // threads 1.. list their cells here
};

}  // namespace dem
