// The drift four blocks at a time (AVX2), picked at run time (simd.hpp): drift_blocks.hpp's
// operations lane by lane, so the same bits.
// Rationale: on one thread, with the pile in cache, the drift is bound by the instructions it
// issues (drift_blocks.hpp); four lanes issue half the two-lane loop's. Compiled for AVX2 by a
// function attribute (simd_avx2.hpp); the blocks left over (fewer than four) go through the
// two-lane loop.
#include "integrate/drift_x4.hpp"
#include "simd.hpp"

namespace dem {

#if defined(SAND_X4)
namespace {

SAND_AVX2 void drift_range_x4(const DriftArrays a, double h, double dt, std::size_t b,
                              std::size_t e, double& vmax2_out, double& sum_out) {
  std::size_t k = b;
  const __m256d vh = _mm256_set1_pd(h), vdt = _mm256_set1_pd(dt);
  __m256d vmax = _mm256_set1_pd(vmax2_out), vsum = _mm256_setzero_pd();
  for (; k + 4 <= e; k += 4) {
    const __m256d im = _mm256_loadu_pd(a.im + k);
    const KickedX4 v = half_kick_x4(a.vx + k, a.vy + k, a.om + k, _mm256_loadu_pd(a.fx + k),
                                    _mm256_loadu_pd(a.fy + k), _mm256_loadu_pd(a.tq + k), im,
                                    _mm256_loadu_pd(a.ii + k), vh);
    move_x4(a, k, v, vdt, vmax, vsum);
  }
  finish_moves_x4(a, vmax, vsum, vmax2_out, sum_out);
  drift_blocks<true>(a, h, dt, k, e, vmax2_out, sum_out);  // the rest: two lanes, then one
}

}  // namespace

DriftRange drift_blocks_x4_kernel() {
  return avx2_available() ? drift_range_x4 : nullptr;
}
#else
DriftRange drift_blocks_x4_kernel() {
  return nullptr;
}
#endif

}  // namespace dem
