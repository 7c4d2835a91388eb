// CellFrame: the cell lattice shared by the NBS and full-grid searches.
// Rationale: cells are laid over the blocks' current bounding box, so blocks anywhere (also
// outside the initial domain) are found; the cell size is the largest diameter plus the margin,
// so that the half stencil (left, lower-left, lower, lower-right) sees every candidate pair.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "search/search.hpp"

namespace dem {

struct CellRange {
  std::int64_t x0, y0, x1, y1;
};

struct CellFrame {
  double x0 = 0, y0 = 0, size = 1;
  std::int64_t ncx = 1, ncy = 1;

  static CellFrame fit(const SearchInput& in) {
    CellFrame f;
    double xl = in.x[0], xh = in.x[0], yl = in.y[0], yh = in.y[0];
    for (std::size_t a = 1; a < in.n; ++a) {
      xl = std::min(xl, in.x[a]), xh = std::max(xh, in.x[a]);
      yl = std::min(yl, in.y[a]), yh = std::max(yh, in.y[a]);
    }
    f.size = 2.0 * in.r_max + in.margin;
    f.x0 = xl;
    f.y0 = yl;
    f.ncx = cells((xh - xl) / f.size);
    f.ncy = cells((yh - yl) / f.size);
    return f;
  }
  // Cells spanning `extent` cell sizes; capped (and NaN-safe) so the counts and the indices
  // below never overflow, whatever the positions (a block flung far away, a crafted checkpoint).
  static constexpr double kMaxCells = 1e15;
  static std::int64_t cells(double extent) {
    return extent >= 0.0 && extent < kMaxCells ? static_cast<std::int64_t>(std::floor(extent)) + 1
                                               : static_cast<std::int64_t>(kMaxCells);
  }
  static std::int64_t index(double c, std::int64_t n) {
    return c > 0.0 ? (c < static_cast<double>(n - 1) ? static_cast<std::int64_t>(c) : n - 1) : 0;
  }
  std::int64_t col(double x) const { return index((x - x0) / size, ncx); }
  std::int64_t row(double y) const { return index((y - y0) / size, ncy); }
  // Cells whose blocks may reach the box grown by `reach`; false if none does.
  bool range(const Box& b, double reach, CellRange& r) const {
    const double lx = (b.lo.x - reach - x0) / size, hx = (b.hi.x + reach - x0) / size;
    const double ly = (b.lo.y - reach - y0) / size, hy = (b.hi.y + reach - y0) / size;
    if (hx < 0 || hy < 0 || lx >= static_cast<double>(ncx) || ly >= static_cast<double>(ncy))
      return false;
    if (!(lx <= hx && ly <= hy)) return false;  // NaN
    r.x0 = index(std::floor(lx), ncx), r.y0 = index(std::floor(ly), ncy);
    r.x1 = index(std::floor(hx), ncx), r.y1 = index(std::floor(hy), ncy);
    return true;
  }
};

}  // namespace dem
