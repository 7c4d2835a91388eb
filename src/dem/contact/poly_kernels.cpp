// Instantiations of the polygon kernels for the contact stage, and the per-step world vertices.
#include "contact/poly_kernels.hpp"

#include <omp.h>

#include "block_ranges.hpp"
#include "contact/poly_pairs.hpp"
#include "contact/poly_wall.hpp"
#include "world.hpp"

namespace dem {

namespace {
template <bool D, bool F>
void pairs_kernel(World& w, std::size_t b, std::size_t e, KernelEnergy& en) {
  poly_pairs_range<D, F>(w.s.blocks, w.s.shapes, w.poly_world.data(), w.s.poly_pairs, w.table, w.dt,
                         b, e, en);
}
template <bool D, bool F>
void walls_kernel(World& w, std::size_t b, std::size_t e, KernelEnergy& en) {
  poly_wall_range<D, F>(w.s.blocks, w.s.shapes, w.poly_world.data(), w.s.poly_walls, w.walls,
                        w.table, w.dt, b, e, en);
}
}  // namespace

ContactKernel pick_poly_pairs_kernel(bool d, bool f) {
  if (d) return f ? pairs_kernel<true, true> : pairs_kernel<true, false>;
  return f ? pairs_kernel<false, true> : pairs_kernel<false, false>;
}

ContactKernel pick_poly_walls_kernel(bool d, bool f) {
  if (d) return f ? walls_kernel<true, true> : walls_kernel<true, false>;
  return f ? walls_kernel<false, true> : walls_kernel<false, false>;
}

void update_poly_world(World& w) {
  const BlockArrays& B = w.s.blocks;
  const ShapeStore& S = w.s.shapes;
  w.poly_world.resize(S.local.size());
  Vec2* out = w.poly_world.data();
  const BlockRanges ranges = block_ranges(w);  // each block's vertices are its own
#pragma omp parallel num_threads(ranges.count) if (ranges.count > 1)
  for_my_ranges(ranges, omp_get_thread_num(), omp_get_num_threads(),
                [&](std::size_t b, std::size_t e) {
                  for (std::size_t k = b; k < e; ++k) {
                    const int s = B.shape[k];
                    if (s < 0) continue;
                    double sn, cs;
                    sin_cos(B.angle[k], sn, cs);
                    const Vec2 c{B.x[k], B.y[k]};
                    for (int v = S.offset[s]; v < S.offset[s + 1]; ++v)
                      out[v] = c + rotate(S.local[v], sn, cs);
                  }
                });
}

}  // namespace dem
