// Disc rasteriser: exact coverage (large discs, and to build masks) and cached masks (small discs).
#include "disc_raster.hpp"

#include <algorithm>
#include <cmath>

namespace sand::gui {

namespace {

constexpr int kRadiusSteps = 16;  // mask radii in 1/16 px
constexpr int kOffsetSteps = 4;   // mask centres in 1/4 px
constexpr double kMaskMaxRadius = 12.0;

// dst*(256-a) + src*a, per channel, a in [0, 256]; the result is opaque.
inline std::uint32_t blend(std::uint32_t dst, std::uint32_t src, std::uint32_t a) {
  const std::uint32_t na = 256 - a;
  const std::uint32_t rb = (((src & 0xff00ffu) * a + (dst & 0xff00ffu) * na) >> 8) & 0xff00ffu;
  const std::uint32_t g = (((src & 0x00ff00u) * a + (dst & 0x00ff00u) * na) >> 8) & 0x00ff00u;
  return 0xff000000u | rb | g;
}
inline std::uint32_t alpha(double c) {
  return static_cast<std::uint32_t>(std::clamp(c, 0.0, 1.0) * 256.0);
}

// The exact coverage of a disc, pixel by pixel, in a box of W x H pixels. Calls
// span(j, i0, i1) for runs of pure fill and edge(i, j, cov, ring) for the others, where cov is
// the disc's coverage and ring the share of outline colour (both 0..256).
template <class Span, class Edge>
void rasterise(double cx, double cy, double r, int W, int H, Span&& span, Edge&& edge) {
  const double ring = r >= 3.0 ? 1.0 : 0.0;        // outline width, pixels
  const double ro = r + 0.5, ri = r - ring - 0.5;  // beyond ro: nothing; within ri: pure fill
  const int j0 = std::max(0, static_cast<int>(std::floor(cy - ro)));
  const int j1 = std::min(H - 1, static_cast<int>(std::ceil(cy + ro)));
  for (int j = j0; j <= j1; ++j) {
    const double dy = j + 0.5 - cy, dy2 = dy * dy;
    const double ho2 = ro * ro - dy2;
    if (ho2 <= 0.0) continue;
    const double ho = std::sqrt(ho2);
    const int i0 = std::max(0, static_cast<int>(std::floor(cx - ho - 0.5)));
    const int i1 = std::min(W - 1, static_cast<int>(std::ceil(cx + ho - 0.5)));
    int f0 = i1 + 1, f1 = i1;  // pure fill where the pixel centre is within ri
    if (ri > 0.0 && ri * ri > dy2) {
      const double hi = std::sqrt(ri * ri - dy2);
      f0 = std::max(i0, static_cast<int>(std::ceil(cx - hi - 0.5)));
      f1 = std::min(i1, static_cast<int>(std::floor(cx + hi - 0.5)));
      if (f1 < f0) f0 = i1 + 1, f1 = i1;
    }
    auto one = [&](int i) {
      const double dx = i + 0.5 - cx, d = std::sqrt(dx * dx + dy2);
      if (d <= r - 0.5)
        edge(i, j, 256u, ring > 0.0 ? alpha(d - ri) : 0u);
      else if (const std::uint32_t c = alpha(r + 0.5 - d))
        edge(i, j, c, ring > 0.0 ? 256u : 0u);
    };
    const int left_end = std::min(f0 - 1, i1);
    for (int i = i0; i <= left_end; ++i) one(i);
    if (f0 <= f1) span(j, f0, f1);
    for (int i = std::max(f1 + 1, left_end + 1); i <= i1; ++i) one(i);
  }
}

}  // namespace

// A disc's pixels relative to the pixel holding its centre: per row a run of pure fill and a
// list of edge pixels.
struct DiscCanvas::Mask {
  struct Row {
    int dj, f0, f1;
    std::uint32_t e0, e1;
  };  // fill run [f0, f1] (f0 > f1: none)
  struct Edge {
    int di;
    std::uint32_t cov, ring;
  };
  std::vector<Row> rows;
  std::vector<Edge> edges;
};

namespace {
// Masks by (radius step, x offset, y offset); built on first use, kept for the thread.
std::vector<std::unique_ptr<DiscCanvas::Mask>>& mask_cache() {
  static thread_local std::vector<std::unique_ptr<DiscCanvas::Mask>> cache(
      static_cast<std::size_t>(kMaskMaxRadius * kRadiusSteps + 1) * kOffsetSteps * kOffsetSteps);
  return cache;
}
}  // namespace

DiscCanvas::DiscCanvas(QImage& img)
    : bits_(reinterpret_cast<std::uint32_t*>(img.bits())),
      stride_(img.bytesPerLine() / 4),
      w_(img.width()),
      h_(img.height()) {}

DiscCanvas::~DiscCanvas() = default;

const DiscCanvas::Mask& DiscCanvas::mask(int rq, int fx, int fy) {
  auto& slot = mask_cache()[(static_cast<std::size_t>(rq) * kOffsetSteps + fx) * kOffsetSteps + fy];
  if (slot) return *slot;
  slot = std::make_unique<Mask>();
  Mask& m = *slot;
  const double r = static_cast<double>(rq) / kRadiusSteps;
  const int half = static_cast<int>(std::ceil(r)) + 2;  // the box: centre pixel +- half
  const double cx = half + (fx + 0.5) / kOffsetSteps, cy = half + (fy + 0.5) / kOffsetSteps;
  auto row_of = [&m](int dj) -> Mask::Row& {
    if (m.rows.empty() || m.rows.back().dj != dj) {
      const auto e = static_cast<std::uint32_t>(m.edges.size());
      m.rows.push_back({dj, 1, 0, e, e});
    }
    return m.rows.back();
  };
  rasterise(
      cx, cy, r, 2 * half + 1, 2 * half + 1,
      [&](int j, int i0, int i1) {
        Mask::Row& row = row_of(j - half);
        row.f0 = i0 - half, row.f1 = i1 - half;
      },
      [&](int i, int j, std::uint32_t cov, std::uint32_t ring) {
        Mask::Row& row = row_of(j - half);
        m.edges.push_back({i - half, cov, ring});
        row.e1 = static_cast<std::uint32_t>(m.edges.size());
      });
  return m;
}

void DiscCanvas::fill_disc(double cx, double cy, double r, QRgb fill, QRgb outline) {
  if (!(r > 0.0) || cx + r + 1 < 0 || cy + r + 1 < 0 || cx - r - 1 > w_ || cy - r - 1 > h_) return;
  if (r < 0.5) {  // sub-pixel: one pixel, weighted by the disc's area
    const int i = static_cast<int>(cx), j = static_cast<int>(cy);
    if (i < 0 || j < 0 || i >= w_ || j >= h_) return;
    std::uint32_t& p = bits_[j * stride_ + i];
    p = blend(p, fill, alpha(std::max(0.25, 3.14159 * r * r * 1.6)));
    return;
  }
  if (r >= kMaskMaxRadius) return exact(cx, cy, r, fill, outline);
  const int ci = static_cast<int>(std::floor(cx)), cj = static_cast<int>(std::floor(cy));
  const int fx = std::min(kOffsetSteps - 1, static_cast<int>((cx - ci) * kOffsetSteps));
  const int fy = std::min(kOffsetSteps - 1, static_cast<int>((cy - cj) * kOffsetSteps));
  const Mask& m = mask(static_cast<int>(std::lround(r * kRadiusSteps)), fx, fy);
  const std::uint32_t ring_colour = blend(fill, outline, 256);
  for (const Mask::Row& row : m.rows) {
    const int j = cj + row.dj;
    if (j < 0 || j >= h_) continue;
    std::uint32_t* line = bits_ + j * stride_;
    const int a = std::max(0, ci + row.f0), b = std::min(w_ - 1, ci + row.f1);
    for (int i = a; i <= b; ++i) line[i] = fill;
    for (std::uint32_t e = row.e0; e < row.e1; ++e) {
      const Mask::Edge& px = m.edges[e];
      const int i = ci + px.di;
      if (i < 0 || i >= w_) continue;
      const std::uint32_t colour = px.ring == 0     ? fill
                                   : px.ring == 256 ? ring_colour
                                                    : blend(fill, outline, px.ring);
      line[i] = px.cov == 256 ? colour : blend(line[i], colour, px.cov);
    }
  }
}

void DiscCanvas::exact(double cx, double cy, double r, QRgb fill, QRgb outline) {
  rasterise(
      cx, cy, r, w_, h_,
      [&](int j, int i0, int i1) {
        std::uint32_t* line = bits_ + j * stride_;
        for (int i = i0; i <= i1; ++i) line[i] = fill;
      },
      [&](int i, int j, std::uint32_t cov, std::uint32_t ring) {
        std::uint32_t& p = bits_[j * stride_ + i];
        const std::uint32_t colour = ring ? blend(fill, outline, ring) : fill;
        p = cov == 256 ? colour : blend(p, colour, cov);
      });
}

}  // namespace sand::gui
