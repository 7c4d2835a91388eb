// The pore fluid's loop four blocks at a time (AVX2), picked at run time (simd.hpp).
// Rationale: below a debris flow's free surface nearly every block is a disc wholly in the
// fluid, whose law is a few products; the stage took 150-240 us of a 40,000-disc step one block
// at a time. Four such discs (or ones above the surface, which feel nothing) go through the
// lanes with fluid_block's operations in the same order, so the same bits; a group with a disc
// cut by the surface, a polygon or a value that is not finite goes through fluid_block.
// Compiled for AVX2 by a function attribute (simd_avx2.hpp).
#include "effects/fluid_blocks.hpp"
#include "simd.hpp"
#include "simd_avx2.hpp"

namespace dem {

#if defined(SAND_X4)
namespace {

SAND_AVX2 void fluid_range_x4(const FluidArrays a, std::size_t b, std::size_t e) {
  const __m256d zero = _mm256_setzero_pd(), two = _mm256_set1_pd(2.0);
  const __m256d pi = _mm256_set1_pd(kPi), level = _mm256_set1_pd(a.level);
  const __m256d neg_rho = _mm256_set1_pd(-a.rho), L = _mm256_set1_pd(a.L);
  const __m256d gx = _mm256_set1_pd(a.g.x), gy = _mm256_set1_pd(a.g.y);
  const __m256d vfx = _mm256_set1_pd(a.vf.x), vfy = _mm256_set1_pd(a.vf.y);
  const __m256d quad = _mm256_set1_pd(a.quad), lin = _mm256_set1_pd(a.lin);
  const __m256d dt = _mm256_set1_pd(a.dt);
  std::size_t k = b;
  for (; k + 4 <= e; k += 4) {
    const __m256d r = _mm256_loadu_pd(a.rad + k), y = _mm256_loadu_pd(a.y + k);
    const __m256d bottom = _mm256_sub_pd(y, r);
    const __m256d above = _mm256_cmp_pd(bottom, level, _CMP_GE_OQ);  // nothing to do
    // Wholly below: h = level - (y - r) >= 2 r and above 0 (submerged_disc_area's first cases).
    const __m256d h = _mm256_sub_pd(level, bottom);
    const __m256d sub = _mm256_mul_pd(_mm256_mul_pd(pi, r), r);
    const __m256d under =
        _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(h, zero, _CMP_GT_OQ),
                                    _mm256_cmp_pd(h, _mm256_mul_pd(two, r), _CMP_GE_OQ)),
                      _mm256_cmp_pd(sub, zero, _CMP_GT_OQ));
    const bool discs = (a.shape[k] & a.shape[k + 1] & a.shape[k + 2] & a.shape[k + 3]) < 0;
    const int simple = _mm256_movemask_pd(_mm256_or_pd(above, under));
    const int wet = _mm256_movemask_pd(under);
    if (!discs || simple != 0xF) {  // a polygon, a disc cut by the surface, NaN: one at a time
      for (std::size_t l = 0; l < 4; ++l) fluid_block(a, k + l);
      continue;
    }
    if (wet == 0) continue;                        // all four above the surface
    const __m256d frac = _mm256_div_pd(sub, sub);  // sub / area: the same product
    const __m256d sb = _mm256_mul_pd(_mm256_mul_pd(neg_rho, sub), L);
    const __m256d fbx = _mm256_mul_pd(gx, sb), fby = _mm256_mul_pd(gy, sb);
    const __m256d vx = _mm256_loadu_pd(a.vx + k), vy = _mm256_loadu_pd(a.vy + k);
    const __m256d ux = _mm256_sub_pd(vx, vfx), uy = _mm256_sub_pd(vy, vfy);
    const __m256d speed =
        _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(ux, ux), _mm256_mul_pd(uy, uy)));
    const __m256d diameter = _mm256_mul_pd(two, r);
    const __m256d c = _mm256_mul_pd(
        _mm256_add_pd(_mm256_mul_pd(_mm256_mul_pd(quad, diameter), speed), lin), frac);
    const __m256d neg_c = _mm256_xor_pd(c, _mm256_set1_pd(-0.0));
    const __m256d fdx = _mm256_mul_pd(ux, neg_c), fdy = _mm256_mul_pd(uy, neg_c);
    const __m256d fx = _mm256_loadu_pd(a.fx + k), fy = _mm256_loadu_pd(a.fy + k);
    const __m256d tq0 = _mm256_loadu_pd(a.tq + k);
    // cross(lever, fb) with the lever (0, 0) of a disc: 0 fb.y - 0 fb.x, as fluid_block has it
    const __m256d tq = _mm256_sub_pd(_mm256_mul_pd(zero, fby), _mm256_mul_pd(zero, fbx));
    _mm256_storeu_pd(a.fx + k, blend4(under, _mm256_add_pd(fx, _mm256_add_pd(fbx, fdx)), fx));
    _mm256_storeu_pd(a.fy + k, blend4(under, _mm256_add_pd(fy, _mm256_add_pd(fby, fdy)), fy));
    _mm256_storeu_pd(a.tq + k, blend4(under, _mm256_add_pd(tq0, tq), tq0));
    const __m256d diss = _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(c, speed), speed), dt);
    const __m256d fb_v = _mm256_add_pd(_mm256_mul_pd(fbx, vx), _mm256_mul_pd(fby, vy));
    const __m256d fd_vf = _mm256_add_pd(_mm256_mul_pd(fdx, vfx), _mm256_mul_pd(fdy, vfy));
    const __m256d work = _mm256_mul_pd(
        _mm256_add_pd(_mm256_add_pd(fb_v, _mm256_mul_pd(tq, _mm256_loadu_pd(a.spin + k))), fd_vf),
        dt);
    _mm256_storeu_pd(a.diss + k, blend4(under, diss, _mm256_loadu_pd(a.diss + k)));
    _mm256_storeu_pd(a.work + k, blend4(under, work, _mm256_loadu_pd(a.work + k)));
  }
  fluid_blocks(a, k, e);
}

}  // namespace

FluidRange fluid_blocks_x4_kernel() {
  return avx2_available() ? fluid_range_x4 : nullptr;
}
#else
FluidRange fluid_blocks_x4_kernel() {
  return nullptr;
}
#endif

}  // namespace dem
