// The drift four blocks at a time (AVX2), picked at run time (simd.hpp): drift_blocks.hpp's
// operations lane by lane, so the same bits.
// Rationale: on one thread, with the pile in cache, the drift is bound by the instructions it
// issues (drift_blocks.hpp); four lanes issue half the two-lane loop's. Compiled for AVX2 by a
// function attribute (simd_avx2.hpp); the blocks left over (fewer than four) go through the
// two-lane loop.
#include "integrate/drift_blocks.hpp"
#include "integrate/leapfrog_x4.hpp"
#include "simd.hpp"

namespace dem {

#if defined(SAND_X4)
namespace {

SAND_AVX2 inline void put2(double* p, __m128d v, bool stream) {  // p 16-byte aligned: streaming
  if (stream)
    _mm_stream_pd(p, v);
  else
    _mm_storeu_pd(p, v);
}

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
    store_x4(a.vx + k, a.vy + k, a.om + k, v);
    const __m256d ux = v.vx, uy = v.vy, wk = v.om;
    const __m256d xk = _mm256_add_pd(_mm256_loadu_pd(a.x + k), _mm256_mul_pd(ux, vdt));
    const __m256d yk = _mm256_add_pd(_mm256_loadu_pd(a.y + k), _mm256_mul_pd(uy, vdt));
    _mm256_storeu_pd(a.x + k, xk), _mm256_storeu_pd(a.y + k, yk);
    _mm256_storeu_pd(a.an + k, _mm256_add_pd(_mm256_loadu_pd(a.an + k), _mm256_mul_pd(wk, vdt)));
    const __m256d r = _mm256_loadu_pd(a.radius + k);
    // Records k .. k + 3: (x, y), (vx, vy), (spin, radius) each. The unpacks pair lanes 0 and 2
    // (lo) and 1 and 3 (hi) of each 128-bit half.
    const __m256d p_lo = _mm256_unpacklo_pd(xk, yk), p_hi = _mm256_unpackhi_pd(xk, yk);
    const __m256d v_lo = _mm256_unpacklo_pd(ux, uy), v_hi = _mm256_unpackhi_pd(ux, uy);
    const __m256d s_lo = _mm256_unpacklo_pd(wk, r), s_hi = _mm256_unpackhi_pd(wk, r);
    double* h0 = &a.hot[k].x;  // twenty-four doubles in a row
    put2(h0, _mm256_castpd256_pd128(p_lo), a.stream);
    put2(h0 + 2, _mm256_castpd256_pd128(v_lo), a.stream);
    put2(h0 + 4, _mm256_castpd256_pd128(s_lo), a.stream);
    put2(h0 + 6, _mm256_castpd256_pd128(p_hi), a.stream);
    put2(h0 + 8, _mm256_castpd256_pd128(v_hi), a.stream);
    put2(h0 + 10, _mm256_castpd256_pd128(s_hi), a.stream);
    put2(h0 + 12, _mm256_extractf128_pd(p_lo, 1), a.stream);
    put2(h0 + 14, _mm256_extractf128_pd(v_lo, 1), a.stream);
    put2(h0 + 16, _mm256_extractf128_pd(s_lo, 1), a.stream);
    put2(h0 + 18, _mm256_extractf128_pd(p_hi, 1), a.stream);
    put2(h0 + 20, _mm256_extractf128_pd(v_hi, 1), a.stream);
    put2(h0 + 22, _mm256_extractf128_pd(s_hi, 1), a.stream);
    const __m256d v2 = _mm256_add_pd(_mm256_mul_pd(ux, ux), _mm256_mul_pd(uy, uy));
    vmax = _mm256_max_pd(v2, vmax);  // a NaN speed is not kept: the positions' sum catches it
    vsum = _mm256_add_pd(vsum, _mm256_add_pd(xk, yk));
  }
  if (a.stream) _mm_sfence();  // the streamed lines before what follows
  alignas(32) double lanes[4];
  _mm256_store_pd(lanes, vmax);
  double vmax2 = lanes[0];
  for (int l = 1; l < 4; ++l) vmax2 = lanes[l] > vmax2 ? lanes[l] : vmax2;
  _mm256_store_pd(lanes, vsum);
  vmax2_out = vmax2;
  sum_out += (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]);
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
