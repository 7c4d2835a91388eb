// The kick four blocks at a time (AVX2), picked at run time (simd.hpp): kick_blocks.hpp's
// operations lane by lane, so the same bits.
// Rationale: the kick stage runs when an effect (damping, a pore fluid) sits between the forces
// and the kick, and like the drift it is bound by the instructions it issues; four lanes issue
// half the two-lane loop's. Compiled for AVX2 by a function attribute (simd_avx2.hpp); the
// blocks left over (fewer than four) go through the two-lane loop.
#include "integrate/kick_blocks.hpp"
#include "integrate/leapfrog_x4.hpp"
#include "simd.hpp"

namespace dem {

#if defined(SAND_X4)
namespace {

SAND_AVX2 bool kick_range_x4(const KickArrays a, double h, std::size_t b, std::size_t e) {
  const __m256d vh = _mm256_set1_pd(h);
  __m256d probe = _mm256_setzero_pd();  // (v - v) summed: 0 while every value is finite
  std::size_t k = b;
  for (; k + 4 <= e; k += 4) {
    const KickedX4 v = half_kick_x4(a.vx + k, a.vy + k, a.om + k, _mm256_loadu_pd(a.fx + k),
                                    _mm256_loadu_pd(a.fy + k), _mm256_loadu_pd(a.tq + k),
                                    _mm256_loadu_pd(a.im + k), _mm256_loadu_pd(a.ii + k), vh);
    store_x4(a.vx + k, a.vy + k, a.om + k, v);
    probe = _mm256_add_pd(probe, finite_probe_x4(v));
  }
  const bool bad = probe_failed_x4(probe);
  return kick_blocks<true>(a, h, k, e) || bad;
}

}  // namespace

KickRange kick_blocks_x4_kernel() {
  return avx2_available() ? kick_range_x4 : nullptr;
}
#else
KickRange kick_blocks_x4_kernel() {
  return nullptr;
}
#endif

}  // namespace dem
