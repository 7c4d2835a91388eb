// The damping loops four blocks at a time (AVX2), picked at run time (simd.hpp):
// damping_blocks.hpp's operations lane by lane, and each lane's power added to the range's sum
// in block order, so the same bits.
// Rationale: on the 40,000-disc pile with local damping the stage took 110 us of a 1,030 us
// step (two threads), issuing one block's arithmetic per iteration. Compiled for AVX2 by a
// function attribute (simd_avx2.hpp); the blocks left over (fewer than four) take the scalar
// loop.
#include "effects/damping_blocks.hpp"
#include "integrate/leapfrog_x4.hpp"
#include "simd.hpp"

namespace dem {

#if defined(SAND_X4)
namespace {

SAND_AVX2 inline __m256d sgn4(__m256d v) {  // sgn lane by lane: (v > 0) - (v < 0)
  const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
  return _mm256_sub_pd(_mm256_and_pd(_mm256_cmp_pd(v, zero, _CMP_GT_OQ), one),
                       _mm256_and_pd(_mm256_cmp_pd(v, zero, _CMP_LT_OQ), one));
}

// Adds the damping forces (dx, dy, dt_) of blocks k..k+3 and returns their powers' sum added to
// s lane by lane, in block order.
SAND_AVX2 inline double add_damping(const DampArrays& A, std::size_t k, __m256d dx, __m256d dy,
                                    __m256d dt_, __m256d h, double s) {
  const __m256d fx = _mm256_add_pd(_mm256_loadu_pd(A.fx + k), dx);
  const __m256d fy = _mm256_add_pd(_mm256_loadu_pd(A.fy + k), dy);
  const __m256d tq = _mm256_add_pd(_mm256_loadu_pd(A.tq + k), dt_);
  _mm256_storeu_pd(A.fx + k, fx), _mm256_storeu_pd(A.fy + k, fy), _mm256_storeu_pd(A.tq + k, tq);
  const KickedX4 v = half_kick_x4(A.vx + k, A.vy + k, A.om + k, fx, fy, tq,
                                  _mm256_loadu_pd(A.im + k), _mm256_loadu_pd(A.ii + k), h);
  const __m256d power = _mm256_add_pd(
      _mm256_add_pd(_mm256_mul_pd(dx, v.vx), _mm256_mul_pd(dy, v.vy)), _mm256_mul_pd(dt_, v.om));
  alignas(32) double p[4];
  _mm256_store_pd(p, power);
  for (int l = 0; l < 4; ++l) s += -p[l];
  return s;
}

SAND_AVX2 double local_range_x4(const DampArrays A, double a, double h, std::size_t b,
                                std::size_t e) {
  const __m256d neg_a = _mm256_set1_pd(-a), vh = _mm256_set1_pd(h), sign = _mm256_set1_pd(-0.0);
  double s = 0.0;
  std::size_t k = b;
  for (; k + 4 <= e; k += 4) {  // -a |F| sgn(v), as ((-a) |F|) sgn(v)
    const __m256d dx =
        _mm256_mul_pd(_mm256_mul_pd(neg_a, _mm256_andnot_pd(sign, _mm256_loadu_pd(A.fx + k))),
                      sgn4(_mm256_loadu_pd(A.vx + k)));
    const __m256d dy =
        _mm256_mul_pd(_mm256_mul_pd(neg_a, _mm256_andnot_pd(sign, _mm256_loadu_pd(A.fy + k))),
                      sgn4(_mm256_loadu_pd(A.vy + k)));
    const __m256d dt_ =
        _mm256_mul_pd(_mm256_mul_pd(neg_a, _mm256_andnot_pd(sign, _mm256_loadu_pd(A.tq + k))),
                      sgn4(_mm256_loadu_pd(A.om + k)));
    s = add_damping(A, k, dx, dy, dt_, vh, s);
  }
  return local_damping_blocks(A, a, h, k, e, s);  // the blocks left over, on the same sum
}

SAND_AVX2 double viscous_range_x4(const DampArrays A, double c, double h, std::size_t b,
                                  std::size_t e) {
  const __m256d neg_c = _mm256_set1_pd(-c), vh = _mm256_set1_pd(h);
  const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
  double s = 0.0;
  std::size_t k = b;
  for (; k + 4 <= e; k += 4) {  // -c m v, -c I w, as ((-c) m) v
    const __m256d m = _mm256_loadu_pd(A.mass + k), ii = _mm256_loadu_pd(A.ii + k);
    // 1 / ii where ii > 0, else 0 (the division's lanes with ii <= 0 are discarded)
    const __m256d inertia =
        _mm256_and_pd(_mm256_cmp_pd(ii, zero, _CMP_GT_OQ), _mm256_div_pd(one, ii));
    const __m256d cm = _mm256_mul_pd(neg_c, m);
    const __m256d dx = _mm256_mul_pd(cm, _mm256_loadu_pd(A.vx + k));
    const __m256d dy = _mm256_mul_pd(cm, _mm256_loadu_pd(A.vy + k));
    const __m256d dt_ = _mm256_mul_pd(_mm256_mul_pd(neg_c, inertia), _mm256_loadu_pd(A.om + k));
    s = add_damping(A, k, dx, dy, dt_, vh, s);
  }
  return viscous_damping_blocks(A, c, h, k, e, s);
}

}  // namespace

DampRange local_damping_x4_kernel() {
  return avx2_available() ? local_range_x4 : nullptr;
}
DampRange viscous_damping_x4_kernel() {
  return avx2_available() ? viscous_range_x4 : nullptr;
}
#else
DampRange local_damping_x4_kernel() {
  return nullptr;
}
DampRange viscous_damping_x4_kernel() {
  return nullptr;
}
#endif

}  // namespace dem
