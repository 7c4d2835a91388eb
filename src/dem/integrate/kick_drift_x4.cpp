// The closing kick and the next drift in one pass (integrate/kick_drift.hpp), four blocks at a
// time in AVX2 lanes: the four-lane gather's operations (contact/force_gather_x4.cpp), then the
// four-lane drift's (integrate/drift_blocks_x4.cpp), lane by lane, so the same bits as the two
// passes. A group of four with a wall contact takes the two-lane gather (which writes its forces
// and kicked velocities) and then the same four-lane drift; the blocks left over (fewer than
// four) take the two-lane gather and the two-lane drift. The same bits again: the loops of each
// width compute the same values, and each block's depend on its own only.
#include "integrate/drift_x4.hpp"
#include "integrate/kick_drift.hpp"
#include "simd.hpp"

namespace dem {

#if defined(SAND_X4)
namespace {

template <bool kGravity>
SAND_AVX2 bool kick_drift_range_x4(const World& w, const GatherArrays g, const DriftArrays a,
                                   double gx, double gy, double h, double dt, std::size_t first,
                                   std::size_t last, double& vmax2_out, double& sum_out) {
  bool bad = false;
  std::size_t k = first;
  const __m256d vgx = _mm256_set1_pd(gx), vgy = _mm256_set1_pd(gy), vh = _mm256_set1_pd(h);
  const __m256d vdt = _mm256_set1_pd(dt);
  __m256d probe = _mm256_setzero_pd();  // the closing kick's (v - v), summed
  __m256d vmax = _mm256_set1_pd(vmax2_out), vsum = _mm256_setzero_pd();
  while (k + 4 <= last) {
    __m256d sx, sy, st;  // the four blocks' forces
    KickedX4 v1;         // and their velocities after the closing kick
    const __m256d im = _mm256_loadu_pd(g.im + k), ii = _mm256_loadu_pd(g.ii + k);
    if (g.woff[k] != g.woff[k + 4]) {
      // A wall contact among the four: the two-lane gather (each wall-touching block alone, in
      // order), which writes the forces and the kicked velocities; the drift takes them back.
      bad |= gather_blocks<kGravity, false, true, true>(w, g, gx, gy, h, k, k + 4);
      sx = _mm256_loadu_pd(g.fx + k), sy = _mm256_loadu_pd(g.fy + k);
      st = _mm256_loadu_pd(g.tq + k);
      v1 = {_mm256_loadu_pd(g.vx + k), _mm256_loadu_pd(g.vy + k), _mm256_loadu_pd(g.om + k)};
    } else {
      // The gather (force_gather_x4.cpp): sums[k .. k + 3] into lanes, gravity, the kick.
      const double* s = &g.sums[k].fx;
      const __m128d a01 = _mm_loadu_pd(s), a23 = _mm_loadu_pd(s + 2), a45 = _mm_loadu_pd(s + 4);
      const __m128d b01 = _mm_loadu_pd(s + 6), b23 = _mm_loadu_pd(s + 8);
      const __m128d b45 = _mm_loadu_pd(s + 10);
      sx = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_shuffle_pd(a01, a23, 0b10)),
                                _mm_shuffle_pd(b01, b23, 0b10), 1);
      sy = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_shuffle_pd(a01, a45, 0b01)),
                                _mm_shuffle_pd(b01, b45, 0b01), 1);
      st = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_shuffle_pd(a23, a45, 0b10)),
                                _mm_shuffle_pd(b23, b45, 0b10), 1);
      if constexpr (kGravity) {
        const __m256d m = _mm256_loadu_pd(g.mass + k);
        sx = _mm256_add_pd(sx, _mm256_mul_pd(m, vgx)),
        sy = _mm256_add_pd(sy, _mm256_mul_pd(m, vgy));
      }
      v1 = half_kick_x4(g.vx + k, g.vy + k, g.om + k, sx, sy, st, im, ii, vh);
      probe = _mm256_add_pd(probe, finite_probe_x4(v1));
    }
    // The drift (drift_blocks_x4.cpp) from the kicked velocities and the same forces.
    const KickedX4 v{_mm256_add_pd(v1.vx, _mm256_mul_pd(_mm256_mul_pd(sx, im), vh)),
                     _mm256_add_pd(v1.vy, _mm256_mul_pd(_mm256_mul_pd(sy, im), vh)),
                     _mm256_add_pd(v1.om, _mm256_mul_pd(_mm256_mul_pd(st, ii), vh))};
    move_x4(a, k, v, vdt, vmax, vsum);
    k += 4;
  }
  finish_moves_x4(a, vmax, vsum, vmax2_out, sum_out);
  bad |= probe_failed_x4(probe);
  if (k < last) {  // the rest: the two passes on these blocks
    bad |= gather_blocks<kGravity, false, true, true>(w, g, gx, gy, h, k, last);
    drift_blocks<true>(a, h, dt, k, last, vmax2_out, sum_out);
  }
  return bad;
}

}  // namespace

KickDriftRange kick_drift_x4_kernel(bool gravity) {
  if (!avx2_available()) return nullptr;
  return gravity ? kick_drift_range_x4<true> : kick_drift_range_x4<false>;
}
#else
KickDriftRange kick_drift_x4_kernel(bool) {
  return nullptr;
}
#endif

}  // namespace dem
