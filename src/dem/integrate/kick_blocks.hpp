// The kick's loop over a range of blocks (KickStage, integrate/leapfrog.hpp: v += F/m dt/2, the
// spin likewise), in a header so that tests/test_block_loops.cpp can hold the two-lane loop
// against the scalar one. KickStage runs when an effect stage (damping, a pore fluid) sits
// between the forces and the kick; otherwise the force gather kicks (contact/force_gather.hpp).
// Rationale: as in the drift, the scalar loop was bound by the instructions it issued; two blocks
// a step in SSE2 lanes, the scalar operations in the same order, give the same bits.
#pragma once
#include <cstddef>

#include "integrate/leapfrog.hpp"

namespace dem {

// The kick's arrays, as locals (passed by value).
struct KickArrays {
  double *vx, *vy, *om;
  const double *fx, *fy, *tq, *im, *ii;
};

// The kick of blocks [b, e); true when a velocity or spin it left is not finite.
template <bool kLanes>
bool kick_blocks(const KickArrays a, double h, std::size_t b, std::size_t e) {
  bool bad = false;
  std::size_t k = b;
#if defined(__SSE2__)
  if constexpr (kLanes) {
    const __m128d vh = _mm_set1_pd(h);
    __m128d probe = _mm_setzero_pd();  // (v - v) summed: 0 while every value is finite
    for (; k + 2 <= e; k += 2) {
      const KickedX2 v =
          half_kick_x2(a.vx + k, a.vy + k, a.om + k, _mm_loadu_pd(a.fx + k), _mm_loadu_pd(a.fy + k),
                       _mm_loadu_pd(a.tq + k), _mm_loadu_pd(a.im + k), _mm_loadu_pd(a.ii + k), vh);
      store_x2(a.vx + k, a.vy + k, a.om + k, v);
      probe = _mm_add_pd(probe, finite_probe_x2(v));
    }
    bad = probe_failed_x2(probe);
  }
#endif
  for (; k < e; ++k)
    bad |= !half_kick(a.vx[k], a.vy[k], a.om[k], a.fx[k], a.fy[k], a.tq[k], a.im[k], a.ii[k], h);
  return bad;
}

// The kick four blocks at a time (integrate/kick_blocks_x4.cpp, AVX2): the same bits as
// kick_blocks; nullptr where the processor lacks AVX2 (KickStage picks by simd.hpp's simd_lanes).
KickRange kick_blocks_x4_kernel();

}  // namespace dem
