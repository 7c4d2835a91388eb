#include "search/nbs.hpp"

#include <algorithm>
#include <cmath>

#include "search/search_common.hpp"

namespace dem {

std::size_t NbsSearch::memory_bytes() const {
  return keyed_.capacity() * 8 + tmp_.capacity() * 8 + order_.capacity() * 4 +
         cells_.capacity() * sizeof(Cell);
}

namespace {
// Stable LSD radix sort of 64-bit values on the bits [0, bits), 16 bits a pass.
void radix_sort(std::vector<std::uint64_t>& v, std::vector<std::uint64_t>& tmp, int bits) {
  tmp.resize(v.size());
  std::vector<std::uint32_t> count(65536);
  for (int shift = 0; shift < bits; shift += 16) {
    std::fill(count.begin(), count.end(), 0u);
    for (std::uint64_t k : v) ++count[(k >> shift) & 0xffff];
    std::uint32_t sum = 0;
    for (std::uint32_t& c : count) {
      const std::uint32_t n = c;
      c = sum;
      sum += n;
    }
    for (std::uint64_t k : v) tmp[count[(k >> shift) & 0xffff]++] = k;
    v.swap(tmp);
  }
}
// Sorts pair keys (i << 32 | j) by (i, j): a counting sort on i, then each i's few partners by
// insertion. O(pairs + blocks), and when the blocks are numbered in space (re-ordering, or a
// generator's rows) the scatter writes nearly in order: a radix sort's 65536-bucket scatter
// misses the cache on every write once the pairs outgrow it (millions of discs).
void sort_by_first_block(std::vector<std::uint64_t>& keys, std::size_t n_blocks) {
  if (keys.size() < 4096) {
    std::sort(keys.begin(), keys.end());
    return;
  }
  std::vector<std::uint32_t> start(n_blocks + 1, 0);  // transient, as std::sort's own would be
  for (std::uint64_t k : keys) ++start[key_hi(k) + 1];
  for (std::size_t b = 0; b < n_blocks; ++b) start[b + 1] += start[b];
  std::vector<std::uint64_t> sorted(keys.size());
  for (std::uint64_t k : keys) sorted[start[key_hi(k)]++] = k;
  // start[b] is now the end of b's run (the start of b + 1's).
  std::size_t begin = 0;
  for (std::size_t b = 0; b < n_blocks; ++b) {
    const std::size_t end = start[b];
    for (std::size_t p = begin + 1; p < end; ++p)  // insertion sort: a block has few partners
      for (std::size_t q = p; q > begin && sorted[q - 1] > sorted[q]; --q)
        std::swap(sorted[q - 1], sorted[q]);
    begin = end;
  }
  keys.swap(sorted);
}

int bits_for(std::uint64_t max_value) {
  int b = 0;
  while (b < 64 && (max_value >> b) != 0) b += 16;
  return b;
}
}  // namespace

void NbsSearch::find(const SearchInput& in, Candidates& out) {
  out.clear();
  cells_.clear();
  if (in.n == 0) return;
  const CellFrame f = CellFrame::fit(in);
  // Pack (row, column, block) into one 64-bit word: block in the low bits, then column, then
  // row. The widths adapt to the numbers present so one radix sort orders rows, then columns.
  int bb = 1;
  while ((std::uint64_t{1} << bb) < in.n) ++bb;
  int bc = 1;
  while ((std::int64_t{1} << bc) < f.ncx) ++bc;
  int br = 1;
  while ((std::int64_t{1} << br) < f.ncy) ++br;
  const bool packed = bb + bc + br <= 64;
  keyed_.resize(in.n);
  for (std::size_t a = 0; a < in.n; ++a) {
    const std::uint64_t cy = f.row(in.y[a]), cx = f.col(in.x[a]);
    keyed_[a] = packed ? (((cy << bc) | cx) << bb) | a : 0;
  }
  if (packed && in.n < 4096) {  // small: a comparison sort beats 65536-bucket passes
    std::sort(keyed_.begin(), keyed_.end());
  } else if (packed) {
    radix_sort(
        keyed_, tmp_,
        bits_for(
            ((static_cast<std::uint64_t>(f.ncy - 1) << bc | static_cast<std::uint64_t>(f.ncx - 1))
             << bb) |
            ((std::uint64_t{1} << bb) - 1)));
  } else {  // astronomically spread blocks: fall back to a comparison sort on (row, col, id)
    std::vector<std::uint32_t> idx(in.n);
    for (std::size_t a = 0; a < in.n; ++a) idx[a] = static_cast<std::uint32_t>(a);
    std::sort(idx.begin(), idx.end(), [&](std::uint32_t p, std::uint32_t q) {
      const auto kp = std::make_tuple(f.row(in.y[p]), f.col(in.x[p]), p);
      const auto kq = std::make_tuple(f.row(in.y[q]), f.col(in.x[q]), q);
      return kp < kq;
    });
    bb = 32;
    for (std::size_t a = 0; a < in.n; ++a) keyed_[a] = idx[a];
  }
  const std::uint64_t block_mask = (bb >= 64) ? ~0ull : ((std::uint64_t{1} << bb) - 1);
  order_.resize(in.n);
  auto cell_key = [&](std::uint32_t a) {
    return (static_cast<std::uint64_t>(f.row(in.y[a])) << 32) |
           static_cast<std::uint64_t>(f.col(in.x[a]));
  };
  for (std::size_t k = 0; k < in.n; ++k) {
    const std::uint32_t a = static_cast<std::uint32_t>(keyed_[k] & block_mask);
    order_[k] = a;
    const std::uint64_t ck = cell_key(a);
    if (cells_.empty() || cells_.back().key != ck)
      cells_.push_back({ck, static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(k + 1)});
    else
      cells_.back().end = static_cast<std::uint32_t>(k + 1);
  }

  auto test_cells = [&](const Cell& c, const Cell& d) {
    for (std::uint32_t p = c.begin; p < c.end; ++p)
      for (std::uint32_t q = d.begin; q < d.end; ++q) {
        const std::uint32_t a = order_[p], b = order_[q];
        if (near_pair(in, a, b)) out.block_pairs.push_back(a < b ? pair_key(a, b) : pair_key(b, a));
      }
  };
  // Walk the cells row by row; `lower` points into the row below and only moves forward.
  std::size_t row_begin = 0;             // first cell of the current row
  std::size_t lower = 0, lower_end = 0;  // cells of row - 1 (empty range if that row is empty)
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    const std::uint32_t cy = key_hi(cells_[c].key), cx = key_lo(cells_[c].key);
    if (c == 0 || key_hi(cells_[c - 1].key) != cy) {  // a new row starts
      const std::size_t prev_begin = row_begin;
      const bool have_prev = c > 0 && key_hi(cells_[c - 1].key) + 1 == cy;
      row_begin = c;
      lower = have_prev ? prev_begin : c;
      lower_end = have_prev ? c : c;
    }
    const Cell& cell = cells_[c];
    for (std::uint32_t p = cell.begin; p < cell.end; ++p)  // within the cell
      for (std::uint32_t q = p + 1; q < cell.end; ++q) {
        const std::uint32_t a = order_[p], b = order_[q];
        if (near_pair(in, a, b)) out.block_pairs.push_back(a < b ? pair_key(a, b) : pair_key(b, a));
      }
    if (c > row_begin && key_lo(cells_[c - 1].key) + 1 == cx) test_cells(cell, cells_[c - 1]);
    while (lower < lower_end && key_lo(cells_[lower].key) + 1 < cx) ++lower;  // skip to cx - 1
    for (std::size_t d = lower; d < lower_end && key_lo(cells_[d].key) <= cx + 1; ++d)
      test_cells(cell, cells_[d]);
  }

  if (in.walls && !in.walls->pieces.empty()) {
    // Each piece against the occupied cells of its bounding rectangle (grown by the reach of the
    // largest block), row by row: a binary search finds the row's first occupied cell in range.
    // Nothing is stored per covered cell, so a long floor under an empty stretch costs nothing.
    const double reach = in.r_max + in.margin;
    auto by_key = [](const Cell& c, std::uint64_t k) { return c.key < k; };
    for (std::size_t p = 0; p < in.walls->pieces.size(); ++p) {
      const WallPiece& piece = in.walls->pieces[p];
      CellRange cr;
      if (!f.range(piece.bounds(), reach, cr)) continue;
      for (std::int64_t cy = cr.y0; cy <= cr.y1; ++cy) {
        const std::uint64_t row = static_cast<std::uint64_t>(cy) << 32;
        const std::uint64_t last = row | static_cast<std::uint64_t>(cr.x1);
        auto c = std::lower_bound(cells_.begin(), cells_.end(),
                                  row | static_cast<std::uint64_t>(cr.x0), by_key);
        for (; c != cells_.end() && c->key <= last; ++c)
          for (std::uint32_t q = c->begin; q < c->end; ++q)
            if (near_piece(in, order_[q], piece))
              out.wall_pairs.push_back(pair_key(order_[q], static_cast<std::uint32_t>(p)));
      }
    }
  }
  sort_by_first_block(out.block_pairs, in.n);
  std::sort(out.wall_pairs.begin(), out.wall_pairs.end());
}

}  // namespace dem
