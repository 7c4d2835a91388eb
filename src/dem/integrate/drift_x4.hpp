// The drift's move of four blocks in AVX2 lanes (integrate/drift_blocks.hpp's operations, lane by
// lane): the four-lane drift (drift_blocks_x4.cpp) and the deferred kick's pass
// (kick_drift_x4.cpp) share it, so both write the same bits. Only for files built for AVX2.
#pragma once
#include "integrate/drift_blocks.hpp"
#include "integrate/leapfrog_x4.hpp"

#if defined(SAND_X4)
namespace dem {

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
