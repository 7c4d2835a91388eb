// Colour maps (viridis for speed, tab10 for materials, earth tones for bands) and block colouring.
#include "palette.hpp"

#include <algorithm>
#include <cmath>

namespace sand::gui {

QRgb speed_colour(double t) {
  // Viridis, five stops, linear in between: slow is dark, fast is bright.
  static const double stops[5][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(std::isfinite(t) ? t : 1.0, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double u = t - i;
  auto ch = [&](int c) {
    return static_cast<int>(std::lround(stops[i][c] + u * (stops[i + 1][c] - stops[i][c])));
  };
  return qRgb(ch(0), ch(1), ch(2));
}

QRgb material_colour(int m) {
  static const QRgb tab[10] = {0xff1f77b4, 0xffff7f0e, 0xff2ca02c, 0xffd62728, 0xff9467bd,
                               0xff8c564b, 0xffe377c2, 0xff7f7f7f, 0xffbcbd22, 0xff17becf};
  return tab[((m % 10) + 10) % 10];
}

QRgb strata_colour(int band) {
  // Alternating earth tones, so neighbouring bands always differ.
  static const QRgb soil[4] = {0xffc8553d, 0xfff2d0a4, 0xff588b8b, 0xff3d405b};
  return soil[((band % 4) + 4) % 4];
}

int strata_band(double y0, double lo, double hi, int bands) {
  if (!(hi > lo) || bands <= 1) return 0;
  const int b = static_cast<int>(std::floor((y0 - lo) / (hi - lo) * bands));
  return std::clamp(b, 0, bands - 1);
}

double robust_max(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = a.size();
  if (n == 0) return 0.0;
  const std::size_t stride = std::max<std::size_t>(1, n / 20000);
  std::vector<double> m;
  m.reserve(n / stride + 1);
  for (std::size_t k = 0; k < n; k += stride) {
    const double v = std::hypot(a[k], b[k]);
    if (std::isfinite(v)) m.push_back(v);
  }
  if (m.empty()) return 0.0;
  const std::size_t q =
      std::min(m.size() - 1, static_cast<std::size_t>(0.98 * static_cast<double>(m.size())));
  std::nth_element(m.begin(), m.begin() + static_cast<std::ptrdiff_t>(q), m.end());
  return m[q];
}

Colouring colour_blocks(const Frame& f, const DrawOptions& o) {
  Colouring c;
  const std::size_t n = f.size();
  c.index.resize(n);
  switch (o.colour) {
    case ColourMode::Speed: {
      c.speed_max = std::max(robust_max(f.vx, f.vy), 1e-3);
      for (int i = 0; i < kSpeedBins; ++i) c.table.push_back(speed_colour((i + 0.5) / kSpeedBins));
      const double k = kSpeedBins / c.speed_max;
      for (std::size_t i = 0; i < n; ++i) {
        const double s = std::hypot(f.vx[i], f.vy[i]) * k;
        c.index[i] = static_cast<std::uint16_t>(
            std::isfinite(s) ? std::min<double>(s, kSpeedBins - 1) : kSpeedBins - 1);
      }
      break;
    }
    case ColourMode::Material: {
      int top = 0;
      for (std::uint16_t m : f.material) top = std::max<int>(top, m);
      for (int m = 0; m <= top; ++m) c.table.push_back(material_colour(m));
      for (std::size_t i = 0; i < n; ++i) c.index[i] = f.material[i];
      break;
    }
    case ColourMode::Strata: {
      const int bands = std::clamp(o.strata_bands, 1, 1000);
      if (n) {
        const auto [lo, hi] = std::minmax_element(f.y0.begin(), f.y0.end());
        c.strata_lo = *lo, c.strata_hi = *hi;
      }
      for (int b = 0; b < bands; ++b) c.table.push_back(strata_colour(b));
      for (std::size_t i = 0; i < n; ++i)
        c.index[i] =
            static_cast<std::uint16_t>(strata_band(f.y0[i], c.strata_lo, c.strata_hi, bands));
      break;
    }
  }
  if (c.table.empty()) c.table.push_back(material_colour(0));
  return c;
}

}  // namespace sand::gui
