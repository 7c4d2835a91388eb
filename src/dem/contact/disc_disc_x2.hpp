// Disc-disc contacts two pairs at a time (SSE2, every x86-64 processor): the scene's common case
// (one material, no rolling resistance, no cohesion), the same arithmetic as disc_disc.hpp.
// Rationale: the scalar pair kernel executes ~186 instructions a candidate pair, and in a dense
// pile it is limited by how many it can issue, not by memory. Here each packed instruction does
// the work of two pairs: the partners' packed records (HotBlock) are loaded and transposed into
// lanes, geometry, the law's lasting-contact case, the Coulomb cap and the energy account run
// on both lanes, and each lane's forces are added to the block sums in pair order (the sums,
// the energy and the contact count come out bit-identical to disc_disc.hpp:
// tests/test_pair_kernel.cpp). Lanes off the common path fall back to the scalar law: a pair in
// the window of first touch or release (contact/linear_cundall.hpp) computes its normal force
// with linear_cundall, and a pair not touching and not about to leaves everything untouched,
// as the scalar kernel's early exit does.
#pragma once
#if defined(__SSE2__)
#include <emmintrin.h>

#include "contact/disc_disc.hpp"

namespace dem {

namespace x2 {
inline __m128d blend(__m128d mask, __m128d a, __m128d b) {  // mask ? a : b, lane by lane
  return _mm_or_pd(_mm_and_pd(mask, a), _mm_andnot_pd(mask, b));
}
inline double lane0(__m128d v) {
  return _mm_cvtsd_f64(v);
}
inline double lane1(__m128d v) {
  return _mm_cvtsd_f64(_mm_unpackhi_pd(v, v));
}
inline __m128d pack(double l0, double l1) {
  return _mm_set_pd(l1, l0);
}
}  // namespace x2

template <bool kDashpot, bool kFriction>
void disc_disc_range_x2(const HotBlock* hot, BlockPairs& P, const PairTable& table, double dt,
                        std::size_t begin, std::size_t end, const PairScatter& out,
                        KernelEnergy& e) {
  using namespace x2;
  const auto [pi, pj, pft, pfn, pcn, pact] = pair_streams(P);
  const PairParams pp = table.disc_pair();
  const PairScatter sink = out;
  const __m128d zero = _mm_setzero_pd(), half = _mm_set1_pd(0.5), one = _mm_set1_pd(1.0);
  const __m128d sign = _mm_set1_pd(-0.0), vdt = _mm_set1_pd(dt), half_dt = _mm_set1_pd(0.5 * dt);
  const __m128d kn = _mm_set1_pd(pp.kn), kt = _mm_set1_pd(pp.kt), mu = _mm_set1_pd(pp.friction);
  const __m128d inv_kn = _mm_set1_pd(pp.inv_kn), inv_kt = _mm_set1_pd(pp.inv_kt);
  const __m128d half_kn = _mm_set1_pd(0.5 * pp.kn), minus_half = _mm_set1_pd(-0.5);
  double diss = 0.0;
  int contacts = 0;
  for (std::size_t p = begin; p < end; p += 2) {
    // The second lane of the last pair of an odd range repeats the first, marked as far (it
    // writes nothing).
    const bool pair2 = p + 1 < end;
    const std::size_t q = pair2 ? p + 1 : p;
    if (p + kPrefetchPairs + 1 < end) {  // the partners of pairs a little ahead
      prefetch_partner(hot, pj[p + kPrefetchPairs]);
      prefetch_partner(hot, pj[p + kPrefetchPairs + 1]);
    }
    const int i0 = pi[p], j0 = pj[p], i1 = pi[q], j1 = pj[q];
    // The four records into lanes: (x, y), (vx, vy), (spin, radius) of each.
    const __m128d a0p = _mm_loadu_pd(&hot[i0].x), a1p = _mm_loadu_pd(&hot[i1].x);
    const __m128d a0v = _mm_loadu_pd(&hot[i0].vx), a1v = _mm_loadu_pd(&hot[i1].vx);
    const __m128d a0s = _mm_loadu_pd(&hot[i0].spin), a1s = _mm_loadu_pd(&hot[i1].spin);
    const __m128d b0p = _mm_loadu_pd(&hot[j0].x), b1p = _mm_loadu_pd(&hot[j1].x);
    const __m128d b0v = _mm_loadu_pd(&hot[j0].vx), b1v = _mm_loadu_pd(&hot[j1].vx);
    const __m128d b0s = _mm_loadu_pd(&hot[j0].spin), b1s = _mm_loadu_pd(&hot[j1].spin);
    const __m128d dx = _mm_sub_pd(_mm_unpacklo_pd(b0p, b1p), _mm_unpacklo_pd(a0p, a1p));
    const __m128d dy = _mm_sub_pd(_mm_unpackhi_pd(b0p, b1p), _mm_unpackhi_pd(a0p, a1p));
    const __m128d dvx = _mm_sub_pd(_mm_unpacklo_pd(b0v, b1v), _mm_unpacklo_pd(a0v, a1v));
    const __m128d dvy = _mm_sub_pd(_mm_unpackhi_pd(b0v, b1v), _mm_unpackhi_pd(a0v, a1v));
    const __m128d sa = _mm_unpacklo_pd(a0s, a1s), sb = _mm_unpacklo_pd(b0s, b1s);
    const __m128d ra = _mm_unpackhi_pd(a0s, a1s), rb = _mm_unpackhi_pd(b0s, b1s);
    const __m128d rsum = _mm_add_pd(ra, rb);
    const __m128d d2 = _mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy));
    // Not touching, and not within this step's window of touching: the scalar kernel's exit.
    const __m128d reach = _mm_add_pd(
        rsum,
        _mm_mul_pd(half_dt, _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(dvx, dvx), _mm_mul_pd(dvy, dvy)))));
    const int far_mask = _mm_movemask_pd(_mm_and_pd(_mm_cmpge_pd(d2, _mm_mul_pd(rsum, rsum)),
                                                    _mm_cmpge_pd(d2, _mm_mul_pd(reach, reach))));
    const bool far0 = (far_mask & 1) && !pact[p];
    const bool far1 = !pair2 || ((far_mask & 2) && !pact[q]);
    if (far0 && far1) continue;
    const __m128d d = _mm_sqrt_pd(d2);
    const __m128d apart = _mm_cmpgt_pd(d, zero);  // coincident centres: the normal (1, 0)
    const __m128d inv = _mm_div_pd(one, d);
    const __m128d nx = blend(apart, _mm_mul_pd(dx, inv), one);
    const __m128d ny = blend(apart, _mm_mul_pd(dy, inv), zero);
    const __m128d delta = _mm_sub_pd(rsum, d);
    const __m128d hd = _mm_mul_pd(half, delta);
    const __m128d li = _mm_sub_pd(ra, hd), lj = _mm_sub_pd(rb, hd);
    const __m128d vn = _mm_add_pd(_mm_mul_pd(dvx, nx), _mm_mul_pd(dvy, ny));
    const __m128d vt =
        _mm_sub_pd(_mm_add_pd(_mm_mul_pd(dvx, _mm_xor_pd(ny, sign)), _mm_mul_pd(dvy, nx)),
                   _mm_add_pd(_mm_mul_pd(sa, li), _mm_mul_pd(sb, lj)));
    const __m128d cn = pack(pcn[p], pcn[q]);
    const __m128d ft_old = pack(pft[p], pft[q]), fn_old = pack(pfn[p], pfn[q]);
    // linear_cundall: the lasting contact's force in both lanes, the scalar law where a lane is
    // in its window.
    const __m128d h = _mm_mul_pd(_mm_mul_pd(half, _mm_andnot_pd(sign, vn)), vdt);
    __m128d fn;
    int lasting;
    if constexpr (kDashpot) {
      const __m128d shifted = _mm_sub_pd(delta, _mm_mul_pd(_mm_mul_pd(cn, vn), inv_kn));
      const __m128d approaching = _mm_cmplt_pd(vn, zero);
      lasting = _mm_movemask_pd(_mm_cmpge_pd(blend(approaching, delta, shifted), h));
      fn = blend(approaching, _mm_sub_pd(_mm_mul_pd(kn, delta), _mm_mul_pd(cn, vn)),
                 _mm_mul_pd(kn, shifted));
    } else {
      lasting = _mm_movemask_pd(_mm_cmpge_pd(delta, h));
      fn = _mm_mul_pd(kn, delta);
    }
    if ((lasting & 1) == 0 && !far0) {
      const LinearCundallOut f = linear_cundall<kDashpot, kFriction>(
          pp, pcn[p], lane0(delta), lane0(vn), lane0(vt), pft[p], dt);
      fn = _mm_move_sd(fn, _mm_set_sd(f.fn));
    }
    if ((lasting & 2) == 0 && !far1) {
      const LinearCundallOut f = linear_cundall<kDashpot, kFriction>(
          pp, pcn[q], lane1(delta), lane1(vn), lane1(vt), pft[q], dt);
      fn = pack(lane0(fn), f.fn);
    }
    __m128d ft = zero;
    if constexpr (kFriction) {
      const __m128d trial = _mm_sub_pd(ft_old, _mm_mul_pd(_mm_mul_pd(kt, vt), vdt));
      const __m128d cap = _mm_mul_pd(mu, fn);
      // std::max(-cap, std::min(ft, cap)): min(ft, cap) is (cap < ft ? cap : ft), MINPD(cap, ft);
      // max(-cap, m) is (-cap < m ? m : -cap), MAXPD(m, -cap).
      ft = _mm_max_pd(_mm_min_pd(cap, trial), _mm_xor_pd(cap, sign));
    }
    const __m128d touching = _mm_or_pd(_mm_cmpgt_pd(fn, zero), _mm_cmpgt_pd(delta, zero));
    fn = _mm_and_pd(touching, fn), ft = _mm_and_pd(touching, ft);  // released: both 0
    // contact_dissipation, term by term in the same order.
    const __m128d dd = _mm_mul_pd(_mm_xor_pd(vn, sign), vdt);
    const __m128d d_new = _mm_max_pd(delta, zero), d_old = _mm_max_pd(_mm_sub_pd(delta, dd), zero);
    __m128d dis = _mm_sub_pd(
        _mm_mul_pd(_mm_mul_pd(half, _mm_add_pd(fn_old, fn)), dd),
        _mm_mul_pd(half_kn, _mm_sub_pd(_mm_mul_pd(d_new, d_new), _mm_mul_pd(d_old, d_old))));
    if constexpr (kFriction)
      dis = _mm_add_pd(
          dis, _mm_sub_pd(
                   _mm_mul_pd(_mm_mul_pd(_mm_mul_pd(minus_half, _mm_add_pd(ft_old, ft)), vt), vdt),
                   _mm_mul_pd(
                       _mm_mul_pd(half, _mm_sub_pd(_mm_mul_pd(ft, ft), _mm_mul_pd(ft_old, ft_old))),
                       inv_kt)));
    const __m128d fx = _mm_sub_pd(_mm_mul_pd(fn, nx), _mm_mul_pd(ft, ny));
    const __m128d fy = _mm_add_pd(_mm_mul_pd(fn, ny), _mm_mul_pd(ft, nx));
    const __m128d ti = _mm_mul_pd(_mm_xor_pd(li, sign), ft);
    const __m128d tj = _mm_mul_pd(_mm_xor_pd(lj, sign), ft);
    // Each lane's results, in pair order, as the scalar kernel writes them.
    alignas(16) double r_dis[2], r_ft[2], r_fn[2], r_fx[2], r_fy[2], r_ti[2], r_tj[2];
    _mm_store_pd(r_dis, dis), _mm_store_pd(r_ft, ft), _mm_store_pd(r_fn, fn);
    _mm_store_pd(r_fx, fx), _mm_store_pd(r_fy, fy), _mm_store_pd(r_ti, ti), _mm_store_pd(r_tj, tj);
    const int touch = _mm_movemask_pd(touching);
    const bool far[2] = {far0, far1};
    const std::size_t at[2] = {p, q};
    const int bi[2] = {i0, i1}, bj[2] = {j0, j1};
    for (int l = 0; l < 2; ++l) {
      if (far[l]) continue;
      const bool t = (touch >> l) & 1;
      diss += r_dis[l];
      pact[at[l]] = t, pft[at[l]] = r_ft[l], pfn[at[l]] = r_fn[l];
      if (!t) continue;
      ++contacts;
      sink.add(bi[l], bj[l], r_fx[l], r_fy[l], r_ti[l], r_tj[l]);
    }
  }
  e.dissipated += diss;
  e.contacts += contacts;
}

}  // namespace dem
#endif
