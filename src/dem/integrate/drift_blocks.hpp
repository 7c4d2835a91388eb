// The drift's loop over a range of blocks (integrate/leapfrog.hpp has the scheme), in a header so
// that tests/test_block_loops.cpp can hold the two-lane loop against the scalar one.
// Rationale: on one thread the loop was bound by the instructions it issued (a block an
// iteration, scalar), not by memory: two blocks a step in SSE2 lanes (every x86-64), the scalar
// loop's operations in the same order, give the same bits in fewer instructions. The drift also
// writes the pair loop's packed record of each block (HotBlock) from the values in hand.
#pragma once
#include <cstddef>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "contact/contact_lists.hpp"
#include "integrate/leapfrog.hpp"

namespace dem {

// The drift's arrays, as locals: the loop stores doubles through these, and pointers reached
// through a lambda's captured references were read again every iteration.
struct DriftArrays {
  double *x, *y, *vx, *vy, *an, *om;
  const double *fx, *fy, *tq, *im, *ii, *radius;
  HotBlock* hot;  // the contact stage's packed copy, written here as the blocks move
  // The records written past the caches (non-temporal stores): worth it once they outgrow a
  // core's L2 (kStreamHotBytes).
  bool stream;
};
static_assert(sizeof(HotBlock) == 6 * sizeof(double), "the lanes store a record as 6 doubles");

// From this size of the packed copy on, the drift writes it with non-temporal stores: a normal
// store first reads each line it writes (the copy is written whole, never read here), and once
// the copy is out of a core's L2 that read is wasted traffic. Measured with both ways alternating
// in one process on the tiled piles (docs/performance.md): 1e4 discs (0.48 MB) +0.1 and +2 %,
// 4e4 -1.9 %, 1e5 -4 to -6 %, 1e6 -2.7 % on one thread; -3 to -6 % on two.
inline constexpr std::size_t kStreamHotBytes = std::size_t{1} << 20;

#if defined(__SSE2__)
inline void put_pd(double* p, __m128d v, bool stream) {  // p 16-byte aligned when streaming
  if (stream)
    _mm_stream_pd(p, v);
  else
    _mm_storeu_pd(p, v);
}
#endif

// The drift of blocks [b, e): the half kick, then the positions, and each block's packed record
// for the pair loop (contact_lists.hpp: HotBlock) from the values in hand, which saves the
// contact stage a pass over six arrays. vmax2 takes the largest squared speed, sum the
// positions' sum (only its finiteness is read: any order will do).
template <bool kLanes>
void drift_blocks(const DriftArrays a, double h, double dt, std::size_t b, std::size_t e,
                  double& vmax2_out, double& sum_out) {
  double vmax2 = vmax2_out, sum = sum_out;
  std::size_t k = b;
#if defined(__SSE2__)
  if constexpr (kLanes) {
    // Two blocks at a time, the scalar loop's operations lane by lane.
    const __m128d vh = _mm_set1_pd(h), vdt = _mm_set1_pd(dt);
    __m128d vmax = _mm_set1_pd(vmax2), vsum = _mm_setzero_pd();
    for (; k + 2 <= e; k += 2) {
      const KickedX2 v =
          half_kick_x2(a.vx + k, a.vy + k, a.om + k, _mm_loadu_pd(a.fx + k), _mm_loadu_pd(a.fy + k),
                       _mm_loadu_pd(a.tq + k), _mm_loadu_pd(a.im + k), _mm_loadu_pd(a.ii + k), vh);
      store_x2(a.vx + k, a.vy + k, a.om + k, v);
      const __m128d ux = v.vx, uy = v.vy, wk = v.om;
      const __m128d xk = _mm_add_pd(_mm_loadu_pd(a.x + k), _mm_mul_pd(ux, vdt));
      const __m128d yk = _mm_add_pd(_mm_loadu_pd(a.y + k), _mm_mul_pd(uy, vdt));
      _mm_storeu_pd(a.x + k, xk), _mm_storeu_pd(a.y + k, yk);
      _mm_storeu_pd(a.an + k, _mm_add_pd(_mm_loadu_pd(a.an + k), _mm_mul_pd(wk, vdt)));
      const __m128d r = _mm_loadu_pd(a.radius + k);
      double* h0 = &a.hot[k].x;  // records k and k + 1, twelve doubles in a row
      put_pd(h0, _mm_unpacklo_pd(xk, yk), a.stream);
      put_pd(h0 + 2, _mm_unpacklo_pd(ux, uy), a.stream);
      put_pd(h0 + 4, _mm_unpacklo_pd(wk, r), a.stream);
      put_pd(h0 + 6, _mm_unpackhi_pd(xk, yk), a.stream);
      put_pd(h0 + 8, _mm_unpackhi_pd(ux, uy), a.stream);
      put_pd(h0 + 10, _mm_unpackhi_pd(wk, r), a.stream);
      const __m128d v2 = _mm_add_pd(_mm_mul_pd(ux, ux), _mm_mul_pd(uy, uy));
      vmax = _mm_max_pd(v2, vmax);  // a NaN speed is not kept: the positions' sum catches it
      vsum = _mm_add_pd(vsum, _mm_add_pd(xk, yk));
    }
    if (a.stream) _mm_sfence();  // the streamed lines before what follows
    alignas(16) double lanes[2];
    _mm_store_pd(lanes, vmax);
    vmax2 = lanes[0] > lanes[1] ? lanes[0] : lanes[1];
    _mm_store_pd(lanes, vsum);
    sum += lanes[0] + lanes[1];
  }
#endif
  for (; k < e; ++k) {
    double ux = a.vx[k], uy = a.vy[k], wk = a.om[k];
    half_kick(ux, uy, wk, a.fx[k], a.fy[k], a.tq[k], a.im[k], a.ii[k], h);  // finite: the sum's
    a.vx[k] = ux, a.vy[k] = uy, a.om[k] = wk;
    const double xk = a.x[k] + ux * dt, yk = a.y[k] + uy * dt;
    a.x[k] = xk, a.y[k] = yk, a.an[k] += wk * dt;
    a.hot[k] = {xk, yk, ux, uy, wk, a.radius[k]};
    const double v2 = ux * ux + uy * uy;
    vmax2 = v2 > vmax2 ? v2 : vmax2;
    sum += xk + yk;
  }
  vmax2_out = vmax2, sum_out = sum;
}

// The drift four blocks at a time (integrate/drift_blocks_x4.cpp, AVX2): the same bits as
// drift_blocks; nullptr where the processor lacks AVX2 (DriftStage picks by simd.hpp's
// simd_lanes).
DriftRange drift_blocks_x4_kernel();

}  // namespace dem
