// Contact groups (union-find), front, deposit and segregation measures (see front.hpp).
#include "probe/front.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

#include "probe/station.hpp"
#include "world.hpp"

namespace dem {

namespace {
int find(std::vector<int>& p, int a) {
  while (p[a] != a) a = p[a] = p[p[a]];
  return a;
}
void join(std::vector<int>& p, int a, int b) {
  a = find(p, a), b = find(p, b);
  if (a != b) p[std::max(a, b)] = std::min(a, b);
}
}  // namespace

double mean_radius(const World& w) {
  const auto& r = w.s.blocks.radius;
  if (r.empty()) return 0.0;
  return std::accumulate(r.begin(), r.end(), 0.0) / static_cast<double>(r.size());
}

Groups contact_groups(const World& w, double gap) {
  const BlockArrays& B = w.s.blocks;
  const int n = static_cast<int>(B.size());
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  // Neighbours from a cell list of our own (cells wider than any joined pair's centre
  // distance), so joining does not depend on the search's margin or on when it last ran.
  double rmax = 0.0;
  for (double r : B.radius) rmax = std::max(rmax, r);
  const double h = std::max(2.0 * rmax * (1.0 + std::max(gap, 0.0)), 1e-12);
  std::vector<std::pair<std::int64_t, int>> cell(static_cast<std::size_t>(n));
  std::vector<std::int64_t> cx(static_cast<std::size_t>(n)), cy(static_cast<std::size_t>(n));
  constexpr std::int64_t kSide = std::int64_t{1} << 30;  // cells per row in the key
  for (int k = 0; k < n; ++k) {
    const double fx = std::floor(B.x[k] / h), fy = std::floor(B.y[k] / h);
    cx[k] = std::isfinite(fx) ? static_cast<std::int64_t>(std::clamp(fx, -1e9, 1e9)) : 0;
    cy[k] = std::isfinite(fy) ? static_cast<std::int64_t>(std::clamp(fy, -1e9, 1e9)) : 0;
    cell[k] = {cy[k] * kSide + cx[k], k};
  }
  std::sort(cell.begin(), cell.end());
  for (int k = 0; k < n; ++k)
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        const std::int64_t key = (cy[k] + dy) * kSide + cx[k] + dx;
        auto it = std::lower_bound(cell.begin(), cell.end(), std::make_pair(key, -1));
        for (; it != cell.end() && it->first == key; ++it) {
          const int j = it->second;
          if (j <= k) continue;
          const double d = std::hypot(B.x[j] - B.x[k], B.y[j] - B.y[k]);
          if (d - B.radius[k] - B.radius[j] <= gap * std::min(B.radius[k], B.radius[j]))
            join(parent, k, j);
        }
      }
  const PolyPairs& Q = w.s.poly_pairs;
  for (std::size_t p = 0; p < Q.size(); ++p)
    if (Q.active[p] && Q.i[p] < n && Q.j[p] < n) join(parent, Q.i[p], Q.j[p]);
  Groups g;
  g.label.assign(static_cast<std::size_t>(n), -1);
  std::vector<int> root_label(static_cast<std::size_t>(n), -1);
  for (int k = 0; k < n; ++k) {
    const int r = find(parent, k);
    if (root_label[r] < 0) root_label[r] = static_cast<int>(g.size.size()), g.size.push_back(0);
    g.label[k] = root_label[r];
    ++g.size[g.label[k]];
  }
  for (int l = 0; l < static_cast<int>(g.size.size()); ++l)
    if (g.largest < 0 || g.size[l] > g.size[g.largest]) g.largest = l;
  return g;
}

FrontSpec resolve_front(FrontSpec f, double r_mean) {
  const double len = norm(f.direction);
  f.direction = len > 0.0 ? f.direction / len : Vec2{1.0, 0.0};
  if (!(f.bin > 0.0)) f.bin = r_mean > 0.0 ? 4.0 * r_mean : 0.01;
  return f;
}

FrontSample measure_front(const World& w, const FrontSpec& f) {
  FrontSample out;
  out.time = w.s.time;
  const BlockArrays& B = w.s.blocks;
  out.blocks = static_cast<int>(B.size());
  if (B.size() == 0) return out;
  const Groups g = contact_groups(w, f.gap);
  std::vector<double> s(B.size());
  out.main_front = out.max_front = -std::numeric_limits<double>::infinity();
  out.main_rear = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < B.size(); ++k) {
    s[k] = (B.x[k] - f.origin.x) * f.direction.x + (B.y[k] - f.origin.y) * f.direction.y;
    out.max_front = std::max(out.max_front, s[k] + B.radius[k]);
    if (g.label[k] == g.largest) {
      out.main_front = std::max(out.main_front, s[k] + B.radius[k]);
      out.main_rear = std::min(out.main_rear, s[k] - B.radius[k]);
      ++out.main_count;
    }
  }
  // Percentile of the centres (linear interpolation between order statistics).
  std::sort(s.begin(), s.end());
  const double q = std::clamp(f.percentile, 0.0, 1.0) * static_cast<double>(s.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(q));
  const std::size_t hi = std::min(s.size() - 1, lo + 1);
  out.percentile_front = s[lo] + (q - static_cast<double>(lo)) * (s[hi] - s[lo]);
  return out;
}

std::vector<DepositBin> measure_deposit(const World& w, const FrontSpec& f) {
  const BlockArrays& B = w.s.blocks;
  std::vector<DepositBin> bins;
  if (B.size() == 0) return bins;
  const Vec2 d = f.direction, up{-d.y, d.x};
  std::vector<double> s(B.size()), h(B.size());
  double s0 = std::numeric_limits<double>::infinity(), s1 = -s0;
  for (std::size_t k = 0; k < B.size(); ++k) {
    const Vec2 r{B.x[k] - f.origin.x, B.y[k] - f.origin.y};
    s[k] = dot(r, d), h[k] = dot(r, up);
    s0 = std::min(s0, s[k]), s1 = std::max(s1, s[k]);
  }
  const double first = std::floor(s0 / f.bin) * f.bin;
  const std::size_t nb = static_cast<std::size_t>(std::floor((s1 - first) / f.bin)) + 1;
  bins.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    bins[b].s_lo = first + static_cast<double>(b) * f.bin, bins[b].s_hi = bins[b].s_lo + f.bin;
    bins[b].top = -std::numeric_limits<double>::infinity(), bins[b].bottom = -bins[b].top;
  }
  for (std::size_t k = 0; k < B.size(); ++k) {
    const std::size_t b =
        std::min(nb - 1, static_cast<std::size_t>(std::floor((s[k] - first) / f.bin)));
    DepositBin& D = bins[b];
    ++D.count, D.area += block_area(w, k);
    D.top = std::max(D.top, h[k] + B.radius[k]), D.bottom = std::min(D.bottom, h[k] - B.radius[k]);
  }
  for (DepositBin& D : bins) {
    if (D.count == 0) D.top = D.bottom = 0.0;
    D.thickness = D.top - D.bottom;
  }
  return bins;
}

SegregationSample measure_segregation(const World& w, const SegregationSpec& spec) {
  SegregationSample out;
  out.time = w.s.time;
  const BlockArrays& B = w.s.blocks;
  if (B.size() == 0) return out;
  const auto [rmin, rmax] = std::minmax_element(B.radius.begin(), B.radius.end());
  out.split = spec.split > 0.0 ? spec.split : 0.5 * (*rmin + *rmax);
  const auto [y0min, y0max] = std::minmax_element(B.y0.begin(), B.y0.end());
  const int nb = std::max(1, spec.bands);
  out.bands.resize(static_cast<std::size_t>(nb));
  const double lo = *y0min, hi = *y0max;
  for (int b = 0; b < nb; ++b) {
    out.bands[b].band = b;
    out.bands[b].y0_lo = lo + (hi - lo) * b / nb,
    out.bands[b].y0_hi = lo + (hi - lo) * (b + 1) / nb;
  }
  double sy = 0.0, syy = 0.0, sl = 0.0, ss = 0.0;
  for (std::size_t k = 0; k < B.size(); ++k) {
    const double y = B.y[k];
    sy += y, syy += y * y;
    if (B.radius[k] > out.split)
      ++out.large, sl += y;
    else
      ++out.small, ss += y;
    int b = hi > lo ? static_cast<int>(std::floor((B.y0[k] - lo) / (hi - lo) * nb)) : 0;
    b = std::clamp(b, 0, nb - 1);
    BandStat& S = out.bands[b];
    ++S.count, S.mean_x += B.x[k], S.mean_y += y;
  }
  for (BandStat& S : out.bands)
    if (S.count) S.mean_x /= S.count, S.mean_y /= S.count;
  const double n = static_cast<double>(B.size());
  out.large_y = out.large ? sl / out.large : 0.0;
  out.small_y = out.small ? ss / out.small : 0.0;
  out.difference = out.large && out.small ? out.large_y - out.small_y : 0.0;
  const double var = std::max(0.0, syy / n - (sy / n) * (sy / n));
  out.index = var > 0.0 ? out.difference / std::sqrt(var) : 0.0;
  // Columns: 4 mean radii wide, from the leftmost block.
  out.column = std::max(4.0 * mean_radius(w), 1e-12);
  double x0 = B.x[0];
  for (double x : B.x) x0 = std::min(x0, x);
  struct Column {
    int nl = 0, ns = 0;
    double yl = 0.0, ys = 0.0;
  };
  std::vector<Column> cols;
  for (std::size_t k = 0; k < B.size(); ++k) {
    const double c = std::floor((B.x[k] - x0) / out.column);
    if (!(c >= 0.0 && c < 1e7)) continue;
    const std::size_t i = static_cast<std::size_t>(c);
    if (i >= cols.size()) cols.resize(i + 1);
    if (B.radius[k] > out.split)
      ++cols[i].nl, cols[i].yl += B.y[k];
    else
      ++cols[i].ns, cols[i].ys += B.y[k];
  }
  double wsum = 0.0, dsum = 0.0;
  for (const Column& c : cols)
    if (c.nl > 0 && c.ns > 0) {
      const double wgt = std::min(c.nl, c.ns);
      wsum += wgt, dsum += wgt * (c.yl / c.nl - c.ys / c.ns);
    }
  out.local_difference = wsum > 0.0 ? dsum / wsum : 0.0;
  return out;
}

}  // namespace dem
