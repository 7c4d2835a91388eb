// The force stage's loop over a range of blocks (contact/contact_stage.hpp: ForceStage), in a
// header so that tests/test_block_loops.cpp can hold the two-lane loop against the scalar one.
// Each block's force is its disc pairs' sum, then its wall contacts, its polygon partners and
// wall features in list order, then gravity; the kick follows in the same pass when asked.
// Rationale: on one thread the loop was bound by the instructions it issued (one block an
// iteration, its arrays' pointers reloaded from the stack), not by memory. Blocks without wall
// contacts, in a scene without polygons (the common case: only the bed's blocks touch a wall),
// go two at a time in SSE2 lanes with the scalar loop's operations in the same order, so forces
// and velocities are the same bits.
#pragma once
#include <cstdint>

#include "contact/contact_stage.hpp"
#include "integrate/leapfrog.hpp"
#include "world.hpp"

namespace dem {

// The loop's arrays as locals, passed by value: one struct the compiler keeps in registers.
struct GatherArrays {
  const std::int32_t* woff;  // n + 1, into the wall contacts (sorted by block)
  const std::uint8_t* ca;    // wall contact active
  const BlockForce* sums;    // the disc pairs' sums
  const double *cfx, *cfy, *ctq;
  double *fx, *fy, *tq;
  const double *mass, *im, *ii;
  double *vx, *vy, *om;
};

// The gather's arrays in `w` (force_stage.cpp; the deferred kick of integrate/kick_drift.hpp).
GatherArrays gather_arrays(World& w);

// Block k, alone: its sums in the stage's order (above). True when the kick left a value that is
// not finite.
template <bool kGravity, bool kPolygons, bool kKick>
bool gather_one(const World& w, const GatherArrays& a, double gx, double gy, double h,
                std::size_t k) {
  double sx = a.sums[k].fx, sy = a.sums[k].fy, st = a.sums[k].tq;
  for (std::int32_t q = a.woff[k]; q < a.woff[k + 1]; ++q) {
    if (!a.ca[q]) continue;
    sx += a.cfx[q], sy += a.cfy[q], st += a.ctq[q];
  }
  if constexpr (kPolygons) {
    const PolyIncidence& J = w.poly_incidence;
    const PairForce* qf = w.s.poly_pairs.force.data();
    for (std::int32_t q = J.offset[k]; q < J.offset[k + 1]; ++q) {
      const std::int32_t e = J.entry[q];
      const PairForce& f = qf[e >> 1];
      const double sign = (e & 1) ? 1.0 : -1.0;
      sx += sign * f.fx, sy += sign * f.fy, st += (&f.ti)[e & 1];
    }
    const PolyWallContacts& W = w.s.poly_walls;
    for (std::int32_t q = J.wall_offset[k]; q < J.wall_offset[k + 1]; ++q) {
      if (!W.active[q]) continue;
      sx += W.fx[q], sy += W.fy[q], st += W.tq[q];
    }
  }
  if constexpr (kGravity) sx += a.mass[k] * gx, sy += a.mass[k] * gy;
  a.fx[k] = sx, a.fy[k] = sy, a.tq[k] = st;
  if constexpr (kKick)  // the kick stage's arithmetic (leapfrog.hpp)
    return !half_kick(a.vx[k], a.vy[k], a.om[k], sx, sy, st, a.im[k], a.ii[k], h);
  return false;
}

// Blocks [first, last); true when a kicked value is not finite.
template <bool kGravity, bool kPolygons, bool kKick, bool kLanes>
bool gather_blocks(const World& w, const GatherArrays a, double gx, double gy, double h,
                   std::size_t first, std::size_t last) {
  bool bad = false;
  std::size_t k = first;
#if defined(__SSE2__)
  if constexpr (kLanes && !kPolygons) {
    const __m128d vgx = _mm_set1_pd(gx), vgy = _mm_set1_pd(gy), vh = _mm_set1_pd(h);
    __m128d probe = _mm_setzero_pd();  // (v - v) summed: 0 while every value is finite
    while (k + 2 <= last) {
      if (a.woff[k] != a.woff[k + 2]) {  // k or k + 1 touches a wall: k alone, in order
        bad |= gather_one<kGravity, kPolygons, kKick>(w, a, gx, gy, h, k);
        ++k;
        continue;
      }
      // sums[k], sums[k + 1]: six doubles in a row, into lanes (fx), (fy), (tq).
      const double* s = &a.sums[k].fx;
      const __m128d s01 = _mm_loadu_pd(s), s23 = _mm_loadu_pd(s + 2), s45 = _mm_loadu_pd(s + 4);
      __m128d sx = _mm_shuffle_pd(s01, s23, 0b10);  // fx_k, fx_k+1
      __m128d sy = _mm_shuffle_pd(s01, s45, 0b01);  // fy_k, fy_k+1
      const __m128d st = _mm_shuffle_pd(s23, s45, 0b10);
      if constexpr (kGravity) {
        const __m128d m = _mm_loadu_pd(a.mass + k);
        sx = _mm_add_pd(sx, _mm_mul_pd(m, vgx)), sy = _mm_add_pd(sy, _mm_mul_pd(m, vgy));
      }
      _mm_storeu_pd(a.fx + k, sx), _mm_storeu_pd(a.fy + k, sy), _mm_storeu_pd(a.tq + k, st);
      if constexpr (kKick) {
        const __m128d im = _mm_loadu_pd(a.im + k), ii = _mm_loadu_pd(a.ii + k);
        const KickedX2 v = half_kick_x2(a.vx + k, a.vy + k, a.om + k, sx, sy, st, im, ii, vh);
        store_x2(a.vx + k, a.vy + k, a.om + k, v);
        probe = _mm_add_pd(probe, finite_probe_x2(v));
      }
      k += 2;
    }
    bad |= probe_failed_x2(probe);
  }
#endif
  for (; k < last; ++k) bad |= gather_one<kGravity, kPolygons, kKick>(w, a, gx, gy, h, k);
  return bad;
}

// The gather four blocks at a time (contact/force_gather_x4.cpp, AVX2; scenes without polygons):
// the same bits as gather_blocks; nullptr where the processor lacks AVX2 (ForceStage picks by
// simd.hpp's simd_lanes).
GatherRange gather_blocks_x4_kernel(bool gravity, bool kick);

}  // namespace dem
