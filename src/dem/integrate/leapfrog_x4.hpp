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

// The pair loop's packed records k .. k + 3 (contact_lists.hpp: HotBlock, 6 doubles each) from
// the drift's lanes, written past the caches when `stream` (h0 then 16-byte aligned; the caller
// fences): the four-lane drift and the deferred kick's pass (kick_drift_x4.cpp) share it. The
// unpacks pair lanes 0 and 2 (lo) and 1 and 3 (hi) of each 128-bit half.
SAND_AVX2 inline void put_x2(double* p, __m128d v, bool stream) {
  if (stream)
    _mm_stream_pd(p, v);
  else
    _mm_storeu_pd(p, v);
}
SAND_AVX2 inline void put_records_x4(double* h0, __m256d xk, __m256d yk, __m256d ux, __m256d uy,
                                     __m256d wk, __m256d r, bool stream) {
  const __m256d p_lo = _mm256_unpacklo_pd(xk, yk), p_hi = _mm256_unpackhi_pd(xk, yk);
  const __m256d v_lo = _mm256_unpacklo_pd(ux, uy), v_hi = _mm256_unpackhi_pd(ux, uy);
  const __m256d s_lo = _mm256_unpacklo_pd(wk, r), s_hi = _mm256_unpackhi_pd(wk, r);
  put_x2(h0, _mm256_castpd256_pd128(p_lo), stream);
  put_x2(h0 + 2, _mm256_castpd256_pd128(v_lo), stream);
  put_x2(h0 + 4, _mm256_castpd256_pd128(s_lo), stream);
  put_x2(h0 + 6, _mm256_castpd256_pd128(p_hi), stream);
  put_x2(h0 + 8, _mm256_castpd256_pd128(v_hi), stream);
  put_x2(h0 + 10, _mm256_castpd256_pd128(s_hi), stream);
  put_x2(h0 + 12, _mm256_extractf128_pd(p_lo, 1), stream);
  put_x2(h0 + 14, _mm256_extractf128_pd(v_lo, 1), stream);
  put_x2(h0 + 16, _mm256_extractf128_pd(s_lo, 1), stream);
  put_x2(h0 + 18, _mm256_extractf128_pd(p_hi, 1), stream);
  put_x2(h0 + 20, _mm256_extractf128_pd(v_hi, 1), stream);
  put_x2(h0 + 22, _mm256_extractf128_pd(s_hi, 1), stream);
}

}  // namespace dem
#endif
