// The drift's move of four blocks in AVX2 lanes (integrate/drift_blocks.hpp's operations, lane by
// lane): the four-lane drift (drift_blocks_x4.cpp) and the deferred kick's pass
// (kick_drift_x4.cpp) share it, so both write the same bits. Only for files built for AVX2.
#pragma once
#include "integrate/drift_blocks.hpp"
#include "integrate/leapfrog_x4.hpp"

#if defined(SAND_X4)
namespace dem {

// The pair loop's packed records k .. k + 3 (contact_lists.hpp: HotBlock, 6 doubles each) from
// the drift's lanes, written past the caches when `stream` (h0 then 16-byte aligned; the caller
// fences): the four-lane drift and the deferred kick's pass (through move_x4) share it, with
// drift_blocks.hpp's put_pd. The unpacks pair lanes 0 and 2 (lo) and 1 and 3 (hi) of each 128-bit
// half.
SAND_AVX2 inline void put_records_x4(double* h0, __m256d xk, __m256d yk, __m256d ux, __m256d uy,
                                     __m256d wk, __m256d r, bool stream) {
  const __m256d p_lo = _mm256_unpacklo_pd(xk, yk), p_hi = _mm256_unpackhi_pd(xk, yk);
  const __m256d v_lo = _mm256_unpacklo_pd(ux, uy), v_hi = _mm256_unpackhi_pd(ux, uy);
  const __m256d s_lo = _mm256_unpacklo_pd(wk, r), s_hi = _mm256_unpackhi_pd(wk, r);
  put_pd(h0, _mm256_castpd256_pd128(p_lo), stream);
  put_pd(h0 + 2, _mm256_castpd256_pd128(v_lo), stream);
  put_pd(h0 + 4, _mm256_castpd256_pd128(s_lo), stream);
  put_pd(h0 + 6, _mm256_castpd256_pd128(p_hi), stream);
  put_pd(h0 + 8, _mm256_castpd256_pd128(v_hi), stream);
  put_pd(h0 + 10, _mm256_castpd256_pd128(s_hi), stream);
  put_pd(h0 + 12, _mm256_extractf128_pd(p_lo, 1), stream);
  put_pd(h0 + 14, _mm256_extractf128_pd(v_lo, 1), stream);
  put_pd(h0 + 16, _mm256_extractf128_pd(s_lo, 1), stream);
  put_pd(h0 + 18, _mm256_extractf128_pd(p_hi, 1), stream);
  put_pd(h0 + 20, _mm256_extractf128_pd(v_hi, 1), stream);
  put_pd(h0 + 22, _mm256_extractf128_pd(s_hi, 1), stream);
}

// Blocks k .. k + 3, their velocities after the drift's half kick in v: the velocities stored,
// the positions and angles moved over dt (vdt), the pair loop's packed records written; vmax
// takes the squared speeds, vsum the positions (the finiteness check).
SAND_AVX2 inline void move_x4(const DriftArrays& a, std::size_t k, const KickedX4& v, __m256d vdt,
                              __m256d& vmax, __m256d& vsum) {
  store_x4(a.vx + k, a.vy + k, a.om + k, v);
  const __m256d ux = v.vx, uy = v.vy, wk = v.om;
  const __m256d xk = _mm256_add_pd(_mm256_loadu_pd(a.x + k), _mm256_mul_pd(ux, vdt));
  const __m256d yk = _mm256_add_pd(_mm256_loadu_pd(a.y + k), _mm256_mul_pd(uy, vdt));
  _mm256_storeu_pd(a.x + k, xk), _mm256_storeu_pd(a.y + k, yk);
  _mm256_storeu_pd(a.an + k, _mm256_add_pd(_mm256_loadu_pd(a.an + k), _mm256_mul_pd(wk, vdt)));
  // Records k .. k + 3: (x, y), (vx, vy), (spin, radius) each.
  put_records_x4(&a.hot[k].x, xk, yk, ux, uy, wk, _mm256_loadu_pd(a.radius + k), a.stream);
  const __m256d v2 = _mm256_add_pd(_mm256_mul_pd(ux, ux), _mm256_mul_pd(uy, uy));
  vmax = _mm256_max_pd(v2, vmax);  // a NaN speed is not kept: the positions' sum catches it
  vsum = _mm256_add_pd(vsum, _mm256_add_pd(xk, yk));
}

// After the last move_x4 of a range: the streamed records fenced, and the lanes' largest squared
// speed and positions' sum folded into the range's (vmax2, sum).
SAND_AVX2 inline void finish_moves_x4(const DriftArrays& a, __m256d vmax, __m256d vsum,
                                      double& vmax2_out, double& sum_out) {
  if (a.stream) _mm_sfence();  // the streamed lines before what follows
  alignas(32) double lanes[4];
  _mm256_store_pd(lanes, vmax);
  double vmax2 = lanes[0];
  for (int l = 1; l < 4; ++l) vmax2 = lanes[l] > vmax2 ? lanes[l] : vmax2;
  _mm256_store_pd(lanes, vsum);
  vmax2_out = vmax2;
  sum_out += (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]);
}

}  // namespace dem
#endif
