// half_kick (leapfrog.hpp) four blocks at a time in AVX2 lanes, the same operations lane by lane
// (the same bits): the four-lane drift and force gather share it, as the two-lane loops share
// half_kick_x2. Only for files built for AVX2 (simd_avx2.hpp: every function here carries the
// attribute).
#pragma once
#include "simd_avx2.hpp"

#if defined(SAND_X4)
namespace dem {

struct KickedX4 {
  __m256d vx, vy, om;
};
SAND_AVX2 inline KickedX4 half_kick_x4(const double* vx, const double* vy, const double* om,
                                       __m256d fx, __m256d fy, __m256d tq, __m256d im, __m256d ii,
                                       __m256d h) {
  return {_mm256_add_pd(_mm256_loadu_pd(vx), _mm256_mul_pd(_mm256_mul_pd(fx, im), h)),
          _mm256_add_pd(_mm256_loadu_pd(vy), _mm256_mul_pd(_mm256_mul_pd(fy, im), h)),
          _mm256_add_pd(_mm256_loadu_pd(om), _mm256_mul_pd(_mm256_mul_pd(tq, ii), h))};
}
SAND_AVX2 inline void store_x4(double* vx, double* vy, double* om, const KickedX4& v) {
  _mm256_storeu_pd(vx, v.vx), _mm256_storeu_pd(vy, v.vy), _mm256_storeu_pd(om, v.om);
}
// finite_sum lane by lane: 0 in a lane while its three values are finite, NaN otherwise.
SAND_AVX2 inline __m256d finite_probe_x4(const KickedX4& v) {
  return _mm256_add_pd(_mm256_add_pd(_mm256_sub_pd(v.vx, v.vx), _mm256_sub_pd(v.vy, v.vy)),
                       _mm256_sub_pd(v.om, v.om));
}
// True when a lane of the probes' sum is not 0: some kicked value was not finite.
SAND_AVX2 inline bool probe_failed_x4(__m256d probe) {
  return _mm256_movemask_pd(_mm256_cmp_pd(probe, _mm256_setzero_pd(), _CMP_NEQ_UQ)) != 0;
}

}  // namespace dem
#endif
