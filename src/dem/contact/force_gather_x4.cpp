// The force gather four blocks at a time (AVX2), picked at run time (simd.hpp):
// force_gather.hpp's operations lane by lane, so the same bits.
// Rationale: as for the drift (integrate/drift_blocks_x4.cpp), with the pile in cache the loop is
// bound by the instructions it issues. Four blocks without wall contacts go through the lanes;
// a group of four where one touches a wall, and the blocks left over, go through the two-lane
// loop (which takes each wall-touching block alone, in order).
#include "contact/force_gather.hpp"
#include "integrate/leapfrog_x4.hpp"
#include "simd.hpp"

namespace dem {

#if defined(SAND_X4)
namespace {

// Blocks [first, last); true when a kicked value is not finite.
template <bool kGravity, bool kKick>
SAND_AVX2 bool gather_range_x4(const World& w, const GatherArrays a, double gx, double gy, double h,
                               std::size_t first, std::size_t last) {
  bool bad = false;
  std::size_t k = first;
  const __m256d vgx = _mm256_set1_pd(gx), vgy = _mm256_set1_pd(gy), vh = _mm256_set1_pd(h);
  __m256d probe = _mm256_setzero_pd();  // (v - v) summed: 0 while every value is finite
  while (k + 4 <= last) {
    if (a.woff[k] != a.woff[k + 4]) {  // a wall contact among the four: the two-lane loop
      bad |= gather_blocks<kGravity, false, kKick, true>(w, a, gx, gy, h, k, k + 4);
      k += 4;
      continue;
    }
    // sums[k .. k + 3]: twelve doubles in a row, into lanes (fx), (fy), (tq), two blocks per
    // 128-bit half as in the two-lane loop.
    const double* s = &a.sums[k].fx;
    const __m128d a01 = _mm_loadu_pd(s), a23 = _mm_loadu_pd(s + 2), a45 = _mm_loadu_pd(s + 4);
    const __m128d b01 = _mm_loadu_pd(s + 6), b23 = _mm_loadu_pd(s + 8);
    const __m128d b45 = _mm_loadu_pd(s + 10);
    __m256d sx = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_shuffle_pd(a01, a23, 0b10)),
                                      _mm_shuffle_pd(b01, b23, 0b10), 1);
    __m256d sy = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_shuffle_pd(a01, a45, 0b01)),
                                      _mm_shuffle_pd(b01, b45, 0b01), 1);
    const __m256d st = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_shuffle_pd(a23, a45, 0b10)),
                                            _mm_shuffle_pd(b23, b45, 0b10), 1);
    if constexpr (kGravity) {
      const __m256d m = _mm256_loadu_pd(a.mass + k);
      sx = _mm256_add_pd(sx, _mm256_mul_pd(m, vgx)), sy = _mm256_add_pd(sy, _mm256_mul_pd(m, vgy));
    }
    _mm256_storeu_pd(a.fx + k, sx), _mm256_storeu_pd(a.fy + k, sy), _mm256_storeu_pd(a.tq + k, st);
    if constexpr (kKick) {
      const __m256d im = _mm256_loadu_pd(a.im + k), ii = _mm256_loadu_pd(a.ii + k);
      const KickedX4 v = half_kick_x4(a.vx + k, a.vy + k, a.om + k, sx, sy, st, im, ii, vh);
      store_x4(a.vx + k, a.vy + k, a.om + k, v);
      probe = _mm256_add_pd(probe, finite_probe_x4(v));
    }
    k += 4;
  }
  // NaN compares not equal: some lane's value was not finite.
  bad |= probe_failed_x4(probe);
  if (k < last) bad |= gather_blocks<kGravity, false, kKick, true>(w, a, gx, gy, h, k, last);
  return bad;
}

}  // namespace

GatherRange gather_blocks_x4_kernel(bool gravity, bool kick) {
  if (!avx2_available()) return nullptr;
  if (gravity) return kick ? gather_range_x4<true, true> : gather_range_x4<true, false>;
  return kick ? gather_range_x4<false, true> : gather_range_x4<false, false>;
}
#else
GatherRange gather_blocks_x4_kernel(bool, bool) {
  return nullptr;
}
#endif

}  // namespace dem
