#include "search/full_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "search/search_common.hpp"

namespace dem {

std::size_t FullGridSearch::memory_bytes() const {
  return (head_.capacity() + next_.capacity()) * sizeof(std::int32_t);
}

void FullGridSearch::find(const SearchInput& in, Candidates& out) {
  out.clear();
  if (in.n == 0) return;
  const CellFrame f = CellFrame::fit(in);
  const double cells = static_cast<double>(f.ncx) * static_cast<double>(f.ncy);
  if (cells > 4e8) throw std::runtime_error("grid search: domain too large for a full grid");
  head_.assign(static_cast<std::size_t>(f.ncx) * f.ncy, -1);
  next_.assign(in.n, -1);
  // Insert in reverse so every cell list is in ascending block order.
  for (std::size_t a = in.n; a-- > 0;) {
    const std::size_t c = static_cast<std::size_t>(f.row(in.y[a])) * f.ncx + f.col(in.x[a]);
    next_[a] = head_[c];
    head_[c] = static_cast<std::int32_t>(a);
  }
  auto cell = [&](std::int64_t cx, std::int64_t cy) -> std::int32_t {
    if (cx < 0 || cy < 0 || cx >= f.ncx || cy >= f.ncy) return -1;
    return head_[static_cast<std::size_t>(cy) * f.ncx + cx];
  };
  for (std::int64_t cy = 0; cy < f.ncy; ++cy)
    for (std::int64_t cx = 0; cx < f.ncx; ++cx) {
      for (std::int32_t a = cell(cx, cy); a >= 0; a = next_[a]) {
        for (std::int32_t b = next_[a]; b >= 0; b = next_[b])
          if (near_pair(in, a, b)) out.block_pairs.push_back(pair_key(a, b));
        // Half stencil: left, lower-left, lower, lower-right.
        const std::int64_t nb[4][2] = {
            {cx - 1, cy}, {cx - 1, cy - 1}, {cx, cy - 1}, {cx + 1, cy - 1}};
        for (const auto& q : nb)
          for (std::int32_t b = cell(q[0], q[1]); b >= 0; b = next_[b])
            if (near_pair(in, a, b))
              out.block_pairs.push_back(a < b ? pair_key(a, b) : pair_key(b, a));
      }
    }
  if (in.walls) {
    for (std::size_t p = 0; p < in.walls->pieces.size(); ++p) {
      const WallPiece& piece = in.walls->pieces[p];
      CellRange cr;
      if (!f.range(piece.bounds(), in.r_max + in.margin, cr)) continue;
      for (std::int64_t cy = cr.y0; cy <= cr.y1; ++cy)
        for (std::int64_t cx = cr.x0; cx <= cr.x1; ++cx)
          for (std::int32_t a = cell(cx, cy); a >= 0; a = next_[a])
            if (near_piece(in, a, piece)) out.wall_pairs.push_back(pair_key(a, p));
    }
  }
  std::sort(out.block_pairs.begin(), out.block_pairs.end());
  std::sort(out.wall_pairs.begin(), out.wall_pairs.end());
}

}  // namespace dem
