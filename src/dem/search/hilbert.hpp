// Hilbert curve index of a cell: the key the spatial re-ordering (reorder_stage.hpp) sorts by.
// Rationale: a space-filling curve keeps cells that are near in the plane near along the curve,
// at every scale and whatever the domain's aspect ratio (a row-major order would put the two
// rows of a neighbourhood a whole domain width apart in a long run-out). Hilbert's curve has no
// long jumps between consecutive cells (Morton's Z-order has), so runs of blocks along it are
// compact patches. The standard iterative xy -> d conversion, on a 2^bits x 2^bits grid.
#pragma once
#include <cstdint>
#include <utility>

namespace dem {

// d in [0, 4^bits) of cell (x, y), x, y < 2^bits, bits <= 32.
inline std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y, int bits) {
  std::uint64_t d = 0;
  for (int b = bits - 1; b >= 0; --b) {
    const std::uint32_t s = std::uint32_t{1} << b;
    const std::uint32_t rx = (x & s) ? 1u : 0u, ry = (y & s) ? 1u : 0u;
    d += (std::uint64_t{s} * s) * ((3u * rx) ^ ry);
    if (ry == 0) {  // rotate the quadrant (only the bits below s matter from here on)
      if (rx == 1) x = ~x, y = ~y;
      std::swap(x, y);
    }
  }
  return d;
}

}  // namespace dem
