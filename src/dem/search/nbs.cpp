#include "search/nbs.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "grow.hpp"
#include "parallel.hpp"
#include "search/key_sort.hpp"
#include "search/search_common.hpp"

namespace dem {

std::size_t NbsSearch::memory_bytes() const {
  std::size_t bytes = keyed_.capacity() * 8 + tmp_.capacity() * 8 +
                      pts_.capacity() * sizeof(WalkBlock) + start_.capacity() * 4 +
                      cells_.capacity() * sizeof(Cell) + band_start_.capacity() * 8;
  bytes += counts_.capacity() * 4 + cursors_.capacity() * 4;
  for (const auto& l : walk_lists_) bytes += l.capacity() * 8;
  for (const auto& l : cell_lists_) bytes += l.capacity() * sizeof(Cell);
  return bytes;
}

namespace {
// A cell's place in the walk: (band, row, column within the band), from its row and column
// (truncated to 32 bits, as the cell keys always were).
constexpr int kBandBits = NbsSearch::kBandBits;
inline std::uint64_t walk_key(std::uint64_t row, std::uint64_t col) {
  const std::uint64_t r = static_cast<std::uint32_t>(row), c = static_cast<std::uint32_t>(col);
  return (c >> kBandBits) << (32 + kBandBits) | r << kBandBits | (c & ((1u << kBandBits) - 1));
}
inline std::uint32_t cell_row(std::uint64_t key) {
  return static_cast<std::uint32_t>(key >> kBandBits);
}
inline std::uint32_t cell_band(std::uint64_t key) {
  return static_cast<std::uint32_t>(key >> (32 + kBandBits));
}
inline std::uint32_t cell_col(std::uint64_t key) {
  return cell_band(key) << kBandBits | static_cast<std::uint32_t>(key & ((1u << kBandBits) - 1));
}

int bits_for(std::uint64_t max_value) {
  int b = 0;
  while (b < 64 && (max_value >> b) != 0) b += kRadixBits;
  return b;
}
}  // namespace

void NbsSearch::find(const SearchInput& in, Candidates& out) {
  out.clear();
  cells_.clear();
  if (in.n == 0) return;
  // Above the parallel threshold every pass below runs on the threads; each gives the same
  // result on any number of them (the walk's lists are sorted, the sorts are stable).
  const int team = static_cast<std::ptrdiff_t>(in.n) > kParallelBlocks ? omp_get_max_threads() : 1;
  const CellFrame f = CellFrame::fit(in);
  const std::size_t* cut = in.parts == team && team > 1 ? in.cut : nullptr;  // (search.hpp)
  // Cells are walked band by band (2^kBandBits columns wide), row by row within a band, so the
  // blocks a walk touches stay within a band's width whatever the domain's (nbs.hpp).
  // Pack (band, row, column within the band, block) into one 64-bit word, block in the low
  // bits; the widths adapt to the numbers present so one radix sort orders them all.
  int bb = 1;
  while ((std::uint64_t{1} << bb) < in.n) ++bb;
  int bc = 1;
  while ((std::int64_t{1} << bc) < f.ncx) ++bc;
  int br = 1;
  while ((std::int64_t{1} << br) < f.ncy) ++br;
  const int bs = std::min(bc, kBandBits);                          // column-within-band bits
  const bool packed = bb + bc + br <= 64 && bc <= 32 && br <= 32;  // as walk_key's fields
  grow_to(keyed_, in.n);
  if (packed) {
    const std::uint64_t in_band = (std::uint64_t{1} << bs) - 1;
#pragma omp parallel num_threads(team) if (team > 1)
    {
      const auto [t, nt, lo, hi] = thread_share(in.n);
      const std::size_t a0 = cut && nt == static_cast<std::size_t>(team) ? cut[t] : lo;
      const std::size_t a1 = cut && nt == static_cast<std::size_t>(team) ? cut[t + 1] : hi;
      for (std::size_t a = a0; a < a1; ++a) {
        const std::uint64_t cy = f.row(in.y[a]), cx = f.col(in.x[a]);
        keyed_[a] = (((((cx >> bs) << br | cy) << bs) | (cx & in_band)) << bb) | a;
      }
    }
  }
  if (packed && in.n < 4096) {  // small: a comparison sort beats the radix passes
    std::sort(keyed_.begin(), keyed_.end());
  } else if (packed) {
    const std::uint64_t top =
        static_cast<std::uint64_t>(f.ncx - 1) >> bs << br | static_cast<std::uint64_t>(f.ncy - 1);
    radix_sort(keyed_, tmp_,
               bits_for((((top << bs) | ((std::uint64_t{1} << bs) - 1)) << bb) |
                        ((std::uint64_t{1} << bb) - 1)),
               in.n >= kParallelRadix ? team : 1, counts_);
  } else {  // astronomically spread blocks: fall back to a comparison sort on (walk key, id)
    std::vector<std::uint32_t> idx(in.n);
    for (std::size_t a = 0; a < in.n; ++a) idx[a] = static_cast<std::uint32_t>(a);
    std::sort(idx.begin(), idx.end(), [&](std::uint32_t p, std::uint32_t q) {
      const std::uint64_t kp = walk_key(f.row(in.y[p]), f.col(in.x[p]));
      const std::uint64_t kq = walk_key(f.row(in.y[q]), f.col(in.x[q]));
      return kp < kq || (kp == kq && p < q);
    });
    bb = 32;
    for (std::size_t a = 0; a < in.n; ++a) keyed_[a] = idx[a];
  }
  const std::uint64_t block_mask = (bb >= 64) ? ~0ull : ((std::uint64_t{1} << bb) - 1);
  grow_to(pts_, in.n);
  // The cells, and the blocks copied in walk order (the walk then reads them in sequence). A
  // packed key holds the cell: (band << br | row) << bs | column within the band.
  const std::uint64_t row_mask = (std::uint64_t{1} << br) - 1, cib_mask = (1u << bs) - 1;
  // Parts of the sorted blocks on the threads, each listing its cells; a cell that a part's
  // boundary cuts is joined afterwards.
  if (cell_lists_.size() < static_cast<std::size_t>(team)) cell_lists_.resize(team);
  int parts = 1;
#pragma omp parallel num_threads(team) if (team > 1)
  {
    const auto [t, nt, lo, hi] = thread_share(in.n);
    if (t == 0) parts = static_cast<int>(nt);
    std::vector<Cell>& list = t == 0 ? cells_ : cell_lists_[t];
    // A cell starts where the key changes, which is close to random (a cell holds one or two
    // blocks): each block writes its entry at the list's end, which only a new cell keeps (no
    // branch); a cell ends where the next begins. The cells are counted first, so the list holds
    // as many as there are (plus the slot the blocks after the last one write into).
    auto cell_key = [&](std::size_t k) {
      if (packed) {
        const std::uint64_t v = keyed_[k] >> bb;
        return (v >> (br + bs)) << (32 + kBandBits) | ((v >> bs) & row_mask) << kBandBits |
               (v & cib_mask);
      }
      const std::uint32_t a = static_cast<std::uint32_t>(keyed_[k] & block_mask);
      return walk_key(f.row(in.y[a]), f.col(in.x[a]));
    };
    std::size_t count = lo < hi ? 1 : 0;
    std::uint64_t last_key = 0;
    if (packed) {  // a packed key's cell is its bits above the block's (vector compares)
      const std::uint64_t* sorted = keyed_.data();
      for (std::size_t k = lo + 1; k < hi; ++k)
        count += static_cast<std::size_t>((sorted[k] >> bb) != (sorted[k - 1] >> bb));
    } else {
      for (std::size_t k = lo; k < hi; ++k) {
        const std::uint64_t ck = cell_key(k);
        count += static_cast<std::size_t>(k > lo && ck != last_key);
        last_key = ck;
      }
    }
    list.resize(count + 1);
    Cell* cell = list.data();
    std::size_t m = 0;
    for (std::size_t k = lo; k < hi; ++k) {
      const std::uint32_t a = static_cast<std::uint32_t>(keyed_[k] & block_mask);
      pts_[k] = {in.x[a], in.y[a], in.r[a], a};
      const std::uint64_t ck = cell_key(k);
      cell[m] = {ck, static_cast<std::uint32_t>(k), 0};
      m += static_cast<std::size_t>((k == lo) | (ck != last_key));
      last_key = ck;
    }
    for (std::size_t c = 0; c + 1 < m; ++c) cell[c].end = cell[c + 1].begin;
    if (m > 0) cell[m - 1].end = static_cast<std::uint32_t>(hi);
    list.resize(m);
  }
  for (int t = 1; t < parts; ++t) {
    const std::vector<Cell>& list = cell_lists_[t];
    std::size_t c = 0;
    if (!list.empty() && !cells_.empty() && cells_.back().key == list[0].key)
      cells_.back().end = list[c++].end;
    cells_.insert(cells_.end(), list.begin() + static_cast<std::ptrdiff_t>(c), list.end());
  }

  // Pairs are written without a branch (the test's outcome is close to random) into the
  // candidates' scratch, then sorted into block_pairs. Bands are walked independently, so above
  // the parallel threshold the threads take contiguous runs of bands (about the same number of
  // blocks each), each writing its own list (the first into the scratch); the sort by (i, j)
  // below reads the lists where they are and makes the result the same whatever the split.
  const double margin = in.margin;
  const WalkBlock* P = pts_.data();
  auto by_key = [](const Cell& c, std::uint64_t k) { return c.key < k; };
  constexpr std::uint32_t last_in_band = (1u << kBandBits) - 1;
  // Walks cells [c_begin, c_end) (c_begin a row's first cell, in band `band`) and writes the
  // pairs into found[0, m); returns m.
  auto walk = [&](std::size_t c_begin, std::size_t c_end, std::size_t band,
                  std::vector<std::uint64_t>& found) {
    std::size_t m = 0;
    auto room = [&](std::size_t more) {
      if (m + more > found.size())
        found.resize(std::max(found.size() + found.size() / 2, m + more));
    };
    auto emit = [&](const WalkBlock& A, const WalkBlock& B) {
      const double dx = B.x - A.x, dy = B.y - A.y;  // as near_pair (search.hpp)
      const double reach = A.r + B.r + margin;
      found[m] = A.id < B.id ? pair_key(A.id, B.id) : pair_key(B.id, A.id);
      m += dx * dx + dy * dy < reach * reach;
    };
    auto test_run = [&](const Cell& c, std::uint32_t begin, std::uint32_t end) {
      room(std::size_t{c.end - c.begin} * (end - begin));
      for (std::uint32_t p = c.begin; p < c.end; ++p)
        for (std::uint32_t q = begin; q < end; ++q) emit(P[p], P[q]);
    };
    // The occupied cell (row, col) of a neighbouring band, or null. `finger` only moves forward
    // (the queries of one band's walk come in increasing key order): no binary search, which at
    // 1e6 blocks would miss the cache on most of its steps.
    auto find_cell = [&](std::size_t& finger, std::uint32_t row, std::uint32_t col) -> const Cell* {
      const std::uint64_t k = walk_key(row, col);
      while (finger < cells_.size() && cells_[finger].key < k) ++finger;
      return finger < cells_.size() && cells_[finger].key == k ? &cells_[finger] : nullptr;
    };
    // Walk the cells band by band, row by row; `lower` points into the band's row below and
    // only moves forward. A cell at a band's edge finds its neighbours across the edge by key.
    // A walk that starts within a band starts with that band's row below its first row.
    std::size_t band_begin = band_start_[band];  // first cell of the current band
    std::size_t left = band > 0 ? band_start_[band - 1] : 0, right = c_begin;  // fingers into
    // the bands left and right of it
    std::size_t row_begin = c_begin;                   // first cell of the current (band, row)
    std::size_t lower = c_begin, lower_end = c_begin;  // cells of (band, row - 1) (or empty)
    if (c_begin < c_end) {
      const std::uint64_t row_key = cells_[c_begin].key >> kBandBits;
      while (lower > band_begin && (cells_[lower - 1].key >> kBandBits) + 1 == row_key) --lower;
    }
    for (std::size_t c = c_begin; c < c_end; ++c) {
      const std::uint64_t key = cells_[c].key;
      const std::uint32_t cy = cell_row(key), cx = cell_col(key);
      if (c > c_begin && cell_band(cells_[c - 1].key) != cell_band(key)) {  // a new band
        left = band_begin;  // the previous band's first cell
        band_begin = right = c;
      }
      if (c > c_begin && (cells_[c - 1].key >> kBandBits) != (key >> kBandBits)) {  // new row
        const std::size_t prev_begin = row_begin;
        const bool have_prev = (cells_[c - 1].key >> kBandBits) + 1 == (key >> kBandBits) &&
                               cell_band(cells_[c - 1].key) == cell_band(key);
        row_begin = c;
        lower = have_prev ? prev_begin : c;
        lower_end = c;
      }
      const Cell& cell = cells_[c];
      // The cell's earlier blocks and the whole left cell (the previous cell of the walk, when
      // it is the left neighbour) are one run of pts_: each block against the run before it.
      const std::uint32_t run =
          c > row_begin && cell_col(cells_[c - 1].key) + 1 == cx ? cells_[c - 1].begin : cell.begin;
      room(std::size_t{cell.end - run} * (cell.end - cell.begin));
      for (std::uint32_t p = cell.begin; p < cell.end; ++p)
        for (std::uint32_t q = run; q < p; ++q) emit(P[p], P[q]);
      // Lower-left, lower and lower-right within the band: consecutive cells, one run of pts_.
      while (lower < lower_end && cell_col(cells_[lower].key) + 1 < cx) ++lower;  // to cx - 1
      std::size_t d = lower;
      while (d < lower_end && cell_col(cells_[d].key) <= cx + 1) ++d;
      if (d > lower) test_run(cell, cells_[lower].begin, cells_[d - 1].end);
      // Across the band's edges, by key.
      const std::uint32_t in_band = cx & last_in_band;
      if (in_band == 0 && cx > 0) {  // lower left, then left (increasing keys)
        if (cy > 0)
          if (const Cell* e = find_cell(left, cy - 1, cx - 1)) test_run(cell, e->begin, e->end);
        if (const Cell* e = find_cell(left, cy, cx - 1)) test_run(cell, e->begin, e->end);
      }
      if (in_band == last_in_band && cy > 0 && cx + 1 != 0)  // lower right
        if (const Cell* e = find_cell(right, cy - 1, cx + 1)) test_run(cell, e->begin, e->end);
    }
    return m;
  };
  // The bands' first cells, and the threads' runs of rows: each thread's run starts at the first
  // cell of the row whose first block is nearest t n / walkers, so the threads walk about the
  // same number of blocks however few bands the domain has (a 40,000-disc pile is 6 bands wide).
  band_start_.clear();
  for (std::size_t c = 0; c < cells_.size(); ++c)
    if (c == 0 || cell_band(cells_[c - 1].key) != cell_band(cells_[c].key))
      band_start_.push_back(c);
  const std::size_t nbands = band_start_.size();
  band_start_.push_back(cells_.size());
  const int walkers = team;  // cells_ holds at least one cell (in.n > 0)
  std::vector<std::size_t> first_cell(static_cast<std::size_t>(walkers) + 1, cells_.size());
  std::vector<std::size_t> band_of(static_cast<std::size_t>(walkers) + 1, nbands - 1);
  first_cell[0] = 0, band_of[0] = 0;
  auto row_start = [&](std::size_t c) {  // the first cell of c's (band, row)
    while (c > 0 && (cells_[c - 1].key >> kBandBits) == (cells_[c].key >> kBandBits)) --c;
    return c;
  };
  for (int t = 1; t < walkers; ++t) {
    const std::size_t goal = in.n * static_cast<std::size_t>(t) / static_cast<std::size_t>(walkers);
    const std::size_t at = static_cast<std::size_t>(
        std::partition_point(cells_.begin(), cells_.end(),
                             [&](const Cell& cell) { return cell.begin < goal; }) -
        cells_.begin());
    std::size_t c = at < cells_.size() ? row_start(at) : cells_.size();
    if (at < cells_.size() && c < at) {  // the row's start or the next row's, the nearer
      std::size_t next = at;
      while (next < cells_.size() &&
             (cells_[next].key >> kBandBits) == (cells_[at].key >> kBandBits))
        ++next;
      const std::size_t next_first = next < cells_.size() ? cells_[next].begin : in.n;
      if (next_first - goal < goal - cells_[c].begin) c = next;
    }
    first_cell[t] = std::max(first_cell[t - 1], c);
    band_of[t] = static_cast<std::size_t>(
        std::upper_bound(band_start_.begin(), band_start_.begin() + nbands, first_cell[t]) -
        band_start_.begin() - 1);
  }
  if (walk_lists_.size() < static_cast<std::size_t>(walkers)) walk_lists_.resize(walkers);
  std::vector<KeySpan> walked(static_cast<std::size_t>(walkers));
#pragma omp parallel num_threads(walkers) if (walkers > 1)
  for (int t = omp_get_thread_num(); t < walkers; t += omp_get_num_threads()) {
    const std::size_t c0 = first_cell[t], c1 = first_cell[t + 1];
    if (c0 >= c1) continue;
    std::vector<std::uint64_t>& list = t == 0 ? out.scratch : walk_lists_[t];
    const std::size_t m = walk(c0, c1, band_of[t], list);
    walked[t] = {list.data(), m};
  }
  if (in.walls && !in.walls->pieces.empty()) {
    // Each piece against the occupied cells of its bounding rectangle (grown by the reach of the
    // largest block), band by band and row by row: a binary search finds the first occupied cell
    // in range. Nothing is stored per covered cell, so a long floor under empty ground costs
    // nothing.
    const double reach = in.r_max + in.margin;
    for (std::size_t p = 0; p < in.walls->pieces.size(); ++p) {
      const WallPiece& piece = in.walls->pieces[p];
      CellRange cr;
      if (!f.range(piece.bounds(), reach, cr)) continue;
      // Occupied bands only: after one, jump to the next band that has a cell in range.
      std::int64_t bx = cr.x0 >> kBandBits;
      while (bx <= cr.x1 >> kBandBits) {
        const std::int64_t x0 = std::max(cr.x0, bx << kBandBits);
        const std::int64_t x1 = std::min(cr.x1, (bx << kBandBits) + last_in_band);
        for (std::int64_t cy = cr.y0; cy <= cr.y1; ++cy) {
          const std::uint64_t last = walk_key(static_cast<std::uint64_t>(cy), x1);
          auto c = std::lower_bound(cells_.begin(), cells_.end(),
                                    walk_key(static_cast<std::uint64_t>(cy), x0), by_key);
          for (; c != cells_.end() && c->key <= last; ++c)
            for (std::uint32_t q = c->begin; q < c->end; ++q)
              if (near_piece(in, pts_[q].id, piece))
                out.wall_pairs.push_back(pair_key(pts_[q].id, static_cast<std::uint32_t>(p)));
        }
        const std::int64_t next = (bx + 1) << kBandBits;
        if (next > cr.x1 || next > 0xffffffffll) break;
        auto c = std::lower_bound(cells_.begin(), cells_.end(),
                                  walk_key(static_cast<std::uint64_t>(cr.y0), next), by_key);
        if (c == cells_.end()) break;
        bx = std::max<std::int64_t>(bx + 1, cell_band(c->key));
      }
    }
  }
  sort_by_first_block(walked, in.n, team, cut, start_, cursors_, out.block_pairs);
  std::sort(out.wall_pairs.begin(), out.wall_pairs.end());
}

}  // namespace dem
