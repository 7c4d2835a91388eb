// Colouring blocks: by speed (a perceptual map), by material, or by stratigraphy band.
// Rationale: colours are computed once per drawn frame into a small table plus one index per
// block, so the painter path can draw all blocks of one colour in one batch, and the legend
// shows exactly the scale that was used.
#pragma once
#include <QColor>
#include <cstdint>
#include <vector>

#include "draw_options.hpp"
#include "frame.hpp"

namespace sand::gui {

struct Colouring {
  std::vector<QRgb> table;                  // the colours in use
  std::vector<std::uint16_t> index;         // by block index, into table
  double speed_max = 0.0;                   // m/s, top of the speed scale
  double strata_lo = 0.0, strata_hi = 0.0;  // m, range of y0 cut into bands
};

inline constexpr int kSpeedBins = 64;

QRgb speed_colour(double t);  // t in [0, 1]
QRgb material_colour(int material);
QRgb strata_colour(int band);
// A robust top of scale: the 98th percentile of |(a, b)| over (a sample of) the blocks.
double robust_max(const std::vector<double>& a, const std::vector<double>& b);
Colouring colour_blocks(const Frame& f, const DrawOptions& o);
// Stratigraphy band of a block whose initial height is y0 (0 = lowest).
int strata_band(double y0, double lo, double hi, int bands);

}  // namespace sand::gui
