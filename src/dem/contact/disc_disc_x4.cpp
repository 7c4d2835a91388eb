// The four-pair disc kernel (disc_disc_x4.hpp): disc_disc_x2.hpp's steps on AVX2 registers.
// Each pair's partners are loaded as (x, y, vx, vy) and (spin, radius); the differences b - a of
// the first four are taken record by record, then transposed into lanes. The per-lane results
// go out in pair order (history, forces into the sums, the energy), as the scalar kernel writes
// them; lanes in the window of first touch or release take the scalar law, lanes far apart
// change nothing (a full group writes their history back as it read it, without a branch).
// Discs of several materials: each lane's parameters from the table, after the lanes far apart
// are known (they need none), the rest the same. Rolling resistance: each lane's rolling spring
// in the per-lane tail, in pair order, with the lane's values (disc_disc.hpp: rolling_step,
// which the scalar kernel calls too). Cohesion: the lanes of a bond take cohesion.hpp's law and
// energy in the lanes too, blended in by lane. Only the AVX2 instructions that round as their
// SSE2 and scalar forms do (add, sub, mul, div, sqrt, min, max, compares, blends; no fused
// multiply-add).
#include "contact/disc_disc_x4.hpp"

#include "contact/disc_disc.hpp"
#include "simd.hpp"
#include "simd_avx2.hpp"

namespace dem {

#if defined(SAND_X4)
namespace {

// All ones in lane l where bit l of `bits` is set.
SAND_AVX2 inline __m256d lane_mask(int bits) {
  const __m256i b = _mm256_set1_epi64x(bits), lanes = _mm256_set_epi64x(8, 4, 2, 1);
  return _mm256_castsi256_pd(_mm256_cmpeq_epi64(_mm256_and_si256(b, lanes), lanes));
}

// Four lanes of one parameter: `field` of each lane's pair parameters.
SAND_AVX2 inline __m256d lanes_of(const PairParams* const q[4], double PairParams::*field) {
  return _mm256_set_pd(q[3]->*field, q[2]->*field, q[1]->*field, q[0]->*field);
}

template <bool kDashpot, bool kFriction, bool kOne, bool kRolling, bool kCohesion>
SAND_AVX2 void disc_disc_range_x4(const HotBlock* hot, const BlockArrays& B, BlockPairs& P,
                                  const PairTable& table, double dt, std::size_t begin,
                                  std::size_t end, const PairScatter& out, KernelEnergy& e) {
  const auto [pi, pj, pft, pfn, pcn, pact] = pair_streams(P);
  const std::uint16_t* mat = B.material.data();
  [[maybe_unused]] double* pmr = P.mr.data();  // rolling springs (with kRolling)
  const PairParams pp = kOne ? table.disc_pair() : PairParams{};
  const PairScatter sink = out;
  const __m256d zero = _mm256_setzero_pd(), half = _mm256_set1_pd(0.5), one = _mm256_set1_pd(1.0);
  const __m256d sign = _mm256_set1_pd(-0.0), vdt = _mm256_set1_pd(dt);
  const __m256d half_dt = _mm256_set1_pd(0.5 * dt);
  // One material: its parameters in every lane, once; several: each lane's, per four pairs.
  __m256d kn = _mm256_set1_pd(pp.kn), kt = _mm256_set1_pd(pp.kt);
  __m256d mu = _mm256_set1_pd(pp.friction);
  __m256d inv_kn = _mm256_set1_pd(pp.inv_kn), inv_kt = _mm256_set1_pd(pp.inv_kt);
  __m256d half_kn = _mm256_set1_pd(0.5 * pp.kn);
  const __m256d minus_half = _mm256_set1_pd(-0.5);
  const PairParams* lane_pp[4] = {&pp, &pp, &pp, &pp};
  double diss = 0.0;
  int contacts = 0;
  for (std::size_t p = begin; p < end; p += 4) {
    // The lanes past the end of the range repeat the first pair, marked far (they write nothing).
    const bool full = p + 3 < end;
    std::size_t at[4];
    for (std::size_t l = 0; l < 4; ++l) at[l] = p + l < end ? p + l : p;
    if (p + kPrefetchPairs + 3 < end) {  // the partners of pairs a little ahead
      for (std::size_t l = 0; l < 4; ++l) prefetch_partner(hot, pj[p + kPrefetchPairs + l]);
    }
    int bi[4], bj[4];
    for (int l = 0; l < 4; ++l) bi[l] = pi[at[l]], bj[l] = pj[at[l]];
    // b - a of (x, y, vx, vy), record by record, then into lanes; (spin, radius) into lanes.
    __m256d dr[4];
    __m128d sa2[4], sb2[4];
    for (int l = 0; l < 4; ++l) {
      const HotBlock &a = hot[bi[l]], &b = hot[bj[l]];
      dr[l] = _mm256_sub_pd(_mm256_loadu_pd(&b.x), _mm256_loadu_pd(&a.x));
      sa2[l] = _mm_loadu_pd(&a.spin), sb2[l] = _mm_loadu_pd(&b.spin);
    }
    const __m256d t0 = _mm256_unpacklo_pd(dr[0], dr[1]), t1 = _mm256_unpackhi_pd(dr[0], dr[1]);
    const __m256d t2 = _mm256_unpacklo_pd(dr[2], dr[3]), t3 = _mm256_unpackhi_pd(dr[2], dr[3]);
    const __m256d dx = _mm256_permute2f128_pd(t0, t2, 0x20);
    const __m256d dvx = _mm256_permute2f128_pd(t0, t2, 0x31);
    const __m256d dy = _mm256_permute2f128_pd(t1, t3, 0x20);
    const __m256d dvy = _mm256_permute2f128_pd(t1, t3, 0x31);
    const __m256d a02 = _mm256_insertf128_pd(_mm256_castpd128_pd256(sa2[0]), sa2[2], 1);
    const __m256d a13 = _mm256_insertf128_pd(_mm256_castpd128_pd256(sa2[1]), sa2[3], 1);
    const __m256d b02 = _mm256_insertf128_pd(_mm256_castpd128_pd256(sb2[0]), sb2[2], 1);
    const __m256d b13 = _mm256_insertf128_pd(_mm256_castpd128_pd256(sb2[1]), sb2[3], 1);
    const __m256d sa = _mm256_unpacklo_pd(a02, a13), ra = _mm256_unpackhi_pd(a02, a13);
    const __m256d sb = _mm256_unpacklo_pd(b02, b13), rb = _mm256_unpackhi_pd(b02, b13);
    const __m256d rsum = _mm256_add_pd(ra, rb);
    const __m256d d2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
    // Not touching, and not within this step's window of touching: the scalar kernel's exit.
    const __m256d reach = _mm256_add_pd(
        rsum, _mm256_mul_pd(half_dt, _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(dvx, dvx),
                                                                  _mm256_mul_pd(dvy, dvy)))));
    const int far_mask = _mm256_movemask_pd(
        _mm256_and_pd(_mm256_cmp_pd(d2, _mm256_mul_pd(rsum, rsum), _CMP_GE_OQ),
                      _mm256_cmp_pd(d2, _mm256_mul_pd(reach, reach), _CMP_GE_OQ)));
    // Bit l: lane l writes nothing (far apart and not touching at the last step, or past the
    // end). A full group reads its four flags at once, and writes its history below with blends,
    // without a branch on which lanes are far: that follows the pile's geometry pair by pair (in
    // the benchmark piles a lane in six is far, and half the groups have one). Such branches cost
    // more in large piles: by our reading a pile of 1e4 discs lets the branch predictor learn
    // their pattern from step to step and a larger one does not (docs/performance.md, Scaling
    // with N: the kernel took 7.6-8.6 ns a pair at 1e4 discs and 9.2-10.7 from 4e4 to 1e6, with or
    // without its chunk's data brought into the L2 first). The same bits; bench_scaling 100
    // 1000000 --rounds 4, old and new in turn, three pairs: 1e4 41.69 / 41.23 / 40.67 -> 43.72 /
    // 36.79 / 43.00 M, 1e6 32.33 / 32.19 / 31.12 -> 35.88 / 31.83 / 34.60 M.
    int far = 0;
    if (full) {
      const int active = (pact[p] != 0) | (pact[p + 1] != 0) << 1 | (pact[p + 2] != 0) << 2 |
                         (pact[p + 3] != 0) << 3;
      far = far_mask & ~active;
    } else {
      for (int l = 0; l < 4; ++l)
        if ((p + static_cast<std::size_t>(l) >= end) || (((far_mask >> l) & 1) && !pact[at[l]]))
          far |= 1 << l;
    }
    if (far == 0xF) continue;
    if constexpr (!kOne) {
      for (int l = 0; l < 4; ++l) lane_pp[l] = &table(mat[bi[l]], mat[bj[l]]);
      kn = lanes_of(lane_pp, &PairParams::kn), kt = lanes_of(lane_pp, &PairParams::kt);
      mu = lanes_of(lane_pp, &PairParams::friction);
      inv_kn = lanes_of(lane_pp, &PairParams::inv_kn);
      inv_kt = lanes_of(lane_pp, &PairParams::inv_kt);
      half_kn = _mm256_mul_pd(half, kn);  // 0.5 * kn, as the scalar law rounds it
    }
    const __m256d d = _mm256_sqrt_pd(d2);
    const __m256d apart = _mm256_cmp_pd(d, zero, _CMP_GT_OQ);  // coincident centres: (1, 0)
    const __m256d inv = _mm256_div_pd(one, d);
    const __m256d nx = blend4(apart, _mm256_mul_pd(dx, inv), one);
    const __m256d ny = blend4(apart, _mm256_mul_pd(dy, inv), zero);
    const __m256d delta = _mm256_sub_pd(rsum, d);
    const __m256d hd = _mm256_mul_pd(half, delta);
    const __m256d li = _mm256_sub_pd(ra, hd), lj = _mm256_sub_pd(rb, hd);
    const __m256d vn = _mm256_add_pd(_mm256_mul_pd(dvx, nx), _mm256_mul_pd(dvy, ny));
    const __m256d vt = _mm256_sub_pd(
        _mm256_add_pd(_mm256_mul_pd(dvx, _mm256_xor_pd(ny, sign)), _mm256_mul_pd(dvy, nx)),
        _mm256_add_pd(_mm256_mul_pd(sa, li), _mm256_mul_pd(sb, lj)));
    __m256d cn, ft_old, fn_old;
    if (full) {
      cn = _mm256_loadu_pd(pcn + p), ft_old = _mm256_loadu_pd(pft + p);
      fn_old = _mm256_loadu_pd(pfn + p);
    } else {
      cn = _mm256_set_pd(pcn[at[3]], pcn[at[2]], pcn[at[1]], pcn[at[0]]);
      ft_old = _mm256_set_pd(pft[at[3]], pft[at[2]], pft[at[1]], pft[at[0]]);
      fn_old = _mm256_set_pd(pfn[at[3]], pfn[at[2]], pfn[at[1]], pfn[at[0]]);
    }
    // linear_cundall: the lasting contact's force in every lane, the scalar law where a lane is
    // in its window.
    const __m256d h = _mm256_mul_pd(_mm256_mul_pd(half, _mm256_andnot_pd(sign, vn)), vdt);
    __m256d fn;
    int lasting;
    if constexpr (kDashpot) {
      const __m256d shifted = _mm256_sub_pd(delta, _mm256_mul_pd(_mm256_mul_pd(cn, vn), inv_kn));
      const __m256d approaching = _mm256_cmp_pd(vn, zero, _CMP_LT_OQ);
      lasting =
          _mm256_movemask_pd(_mm256_cmp_pd(blend4(approaching, delta, shifted), h, _CMP_GE_OQ));
      fn = blend4(approaching, _mm256_sub_pd(_mm256_mul_pd(kn, delta), _mm256_mul_pd(cn, vn)),
                  _mm256_mul_pd(kn, shifted));
    } else {
      lasting = _mm256_movemask_pd(_mm256_cmp_pd(delta, h, _CMP_GE_OQ));
      fn = _mm256_mul_pd(kn, delta);
    }
    // Cohesion: bit l, lane l is a bond (touching at the last evaluation, of a cohesive pair).
    int bonded = 0;
    if constexpr (kCohesion)
      for (int l = 0; l < 4; ++l)
        if (!((far >> l) & 1) && pact[at[l]] && lane_pp[l]->cohesion > 0.0) bonded |= 1 << l;
    if (const int window = ~lasting & ~far & ~bonded & 0xF) {
      alignas(32) double l_delta[4], l_vn[4], l_vt[4], l_fn[4];
      _mm256_store_pd(l_delta, delta), _mm256_store_pd(l_vn, vn), _mm256_store_pd(l_vt, vt);
      _mm256_store_pd(l_fn, fn);
      for (int l = 0; l < 4; ++l)
        if ((window >> l) & 1)
          l_fn[l] = linear_cundall<kDashpot, kFriction>(*lane_pp[l], pcn[at[l]], l_delta[l],
                                                        l_vn[l], l_vt[l], pft[at[l]], dt)
                        .fn;
      fn = _mm256_load_pd(l_fn);
    }
    // The tangential spring's trial force, ft_old - kt vt dt (a bond caps it differently).
    [[maybe_unused]] const __m256d trial =
        _mm256_sub_pd(ft_old, _mm256_mul_pd(_mm256_mul_pd(kt, vt), vdt));
    __m256d ft = zero;
    if constexpr (kFriction) {
      const __m256d cap = _mm256_mul_pd(mu, fn);
      // std::max(-cap, std::min(ft, cap)) as in disc_disc_x2.hpp: MINPD(cap, ft), MAXPD(m, -cap).
      ft = _mm256_max_pd(_mm256_min_pd(cap, trial), _mm256_xor_pd(cap, sign));
    }
    __m256d touching =
        _mm256_or_pd(_mm256_cmp_pd(fn, zero, _CMP_GT_OQ), _mm256_cmp_pd(delta, zero, _CMP_GT_OQ));
    fn = _mm256_and_pd(touching, fn), ft = _mm256_and_pd(touching, ft);  // released: both 0
    // contact_dissipation, term by term in the same order.
    const __m256d dd = _mm256_mul_pd(_mm256_xor_pd(vn, sign), vdt);
    const __m256d d_from = _mm256_sub_pd(delta, dd);  // the overlap at the drift's start
    const __m256d d_new = _mm256_max_pd(delta, zero), d_old = _mm256_max_pd(d_from, zero);
    __m256d dis = _mm256_sub_pd(_mm256_mul_pd(_mm256_mul_pd(half, _mm256_add_pd(fn_old, fn)), dd),
                                _mm256_mul_pd(half_kn, _mm256_sub_pd(_mm256_mul_pd(d_new, d_new),
                                                                     _mm256_mul_pd(d_old, d_old))));
    if constexpr (kFriction)
      dis = _mm256_add_pd(
          dis,
          _mm256_sub_pd(
              _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(minus_half, _mm256_add_pd(ft_old, ft)), vt),
                            vdt),
              _mm256_mul_pd(_mm256_mul_pd(half, _mm256_sub_pd(_mm256_mul_pd(ft, ft),
                                                              _mm256_mul_pd(ft_old, ft_old))),
                            inv_kt)));
    if constexpr (kCohesion) {
      if (bonded) {  // cohesive_law and cohesive_dissipation in every lane, kept where bonded
        const __m256d c =
            kOne ? _mm256_set1_pd(pp.cohesion) : lanes_of(lane_pp, &PairParams::cohesion);
        __m256d fb = _mm256_mul_pd(kn, delta);
        if constexpr (kDashpot) fb = _mm256_sub_pd(fb, _mm256_mul_pd(cn, vn));
        // It holds unless fb < -C (so a NaN holds, as in the scalar test).
        const __m256d holds = _mm256_cmp_pd(fb, _mm256_xor_pd(c, sign), _CMP_NLT_UQ);
        __m256d tb = zero;
        if constexpr (kFriction) {
          const __m256d cap = _mm256_mul_pd(mu, _mm256_add_pd(fb, c));
          // |ft| > cap ? copysign(cap, ft) : ft
          const __m256d capped =
              _mm256_or_pd(_mm256_andnot_pd(sign, cap), _mm256_and_pd(sign, trial));
          tb = blend4(_mm256_cmp_pd(_mm256_andnot_pd(sign, trial), cap, _CMP_GT_OQ), capped, trial);
        }
        fb = _mm256_and_pd(holds, fb), tb = _mm256_and_pd(holds, tb);  // broken: both 0
        const __m256d e_new =
            _mm256_and_pd(holds, _mm256_mul_pd(_mm256_mul_pd(half_kn, delta), delta));
        __m256d db = _mm256_sub_pd(
            _mm256_add_pd(_mm256_mul_pd(_mm256_mul_pd(half, _mm256_add_pd(fn_old, fb)), dd),
                          _mm256_mul_pd(_mm256_mul_pd(half_kn, d_from), d_from)),
            e_new);
        if constexpr (kFriction)
          db = _mm256_add_pd(
              db,
              _mm256_sub_pd(
                  _mm256_mul_pd(
                      _mm256_mul_pd(_mm256_mul_pd(minus_half, _mm256_add_pd(ft_old, tb)), vt), vdt),
                  _mm256_mul_pd(_mm256_mul_pd(half, _mm256_sub_pd(_mm256_mul_pd(tb, tb),
                                                                  _mm256_mul_pd(ft_old, ft_old))),
                                inv_kt)));
        const __m256d is_bond = lane_mask(bonded);
        fn = blend4(is_bond, fb, fn), ft = blend4(is_bond, tb, ft);
        dis = blend4(is_bond, db, dis), touching = blend4(is_bond, holds, touching);
      }
    }
    const __m256d fx = _mm256_sub_pd(_mm256_mul_pd(fn, nx), _mm256_mul_pd(ft, ny));
    const __m256d fy = _mm256_add_pd(_mm256_mul_pd(fn, ny), _mm256_mul_pd(ft, nx));
    const __m256d ti = _mm256_mul_pd(_mm256_xor_pd(li, sign), ft);
    const __m256d tj = _mm256_mul_pd(_mm256_xor_pd(lj, sign), ft);
    const int touch = _mm256_movemask_pd(touching);
    alignas(32) double r_dis[4], r_fx[4], r_fy[4], r_ti[4], r_tj[4];
    _mm256_store_pd(r_dis, dis), _mm256_store_pd(r_fx, fx), _mm256_store_pd(r_fy, fy);
    _mm256_store_pd(r_ti, ti), _mm256_store_pd(r_tj, tj);
    [[maybe_unused]] alignas(32) double l_ra[4], l_rb[4], l_rs[4], l_wr[4], l_fnr[4];
    if constexpr (kRolling) {  // what each lane's rolling spring reads
      _mm256_store_pd(l_ra, ra), _mm256_store_pd(l_rb, rb), _mm256_store_pd(l_rs, rsum);
      _mm256_store_pd(l_wr, _mm256_sub_pd(sa, sb)), _mm256_store_pd(l_fnr, fn);
    }
    if (full) {  // all four lanes' history at once, a far lane's written back as it was read
      const __m256d kept = lane_mask(far);
      _mm256_storeu_pd(pft + p, blend4(kept, ft_old, ft));
      _mm256_storeu_pd(pfn + p, blend4(kept, fn_old, fn));
      const int active = touch & ~far;  // a far lane was not active, and stays so
      for (int l = 0; l < 4; ++l) pact[p + static_cast<std::size_t>(l)] = (active >> l) & 1;
    } else {
      alignas(32) double r_ft[4], r_fn[4];
      _mm256_store_pd(r_ft, ft), _mm256_store_pd(r_fn, fn);
      for (int l = 0; l < 4; ++l)
        if (!((far >> l) & 1))
          pact[at[l]] = (touch >> l) & 1, pft[at[l]] = r_ft[l], pfn[at[l]] = r_fn[l];
    }
    // Each lane's energy and forces, in pair order, as the scalar kernel adds them.
    for (int l = 0; l < 4; ++l) {
      if ((far >> l) & 1) continue;
      diss += r_dis[l];
      [[maybe_unused]] double mi = 0.0;  // rolling moment on i (its opposite on j)
      if constexpr (kRolling) {
        const PairParams& q = *lane_pp[l];
        if (q.rolling > 0.0)
          diss += rolling_step(q, B, bi[l], bj[l], l_ra[l], l_rb[l], l_rs[l], l_fnr[l], l_wr[l],
                               (touch >> l) & 1, pmr[at[l]], mi, dt);
      }
      if (!((touch >> l) & 1)) continue;
      ++contacts;
      if constexpr (kRolling)
        sink.add(bi[l], bj[l], r_fx[l], r_fy[l], r_ti[l] + mi, r_tj[l] - mi);
      else
        sink.add(bi[l], bj[l], r_fx[l], r_fy[l], r_ti[l], r_tj[l]);
    }
  }
  e.dissipated += diss;
  e.contacts += contacts;
}

}  // namespace

namespace {
template <bool kOne, bool kRolling, bool kCohesion>
PairRange pick(bool dashpot, bool friction) {
  if (dashpot)
    return friction ? disc_disc_range_x4<true, true, kOne, kRolling, kCohesion>
                    : disc_disc_range_x4<true, false, kOne, kRolling, kCohesion>;
  return friction ? disc_disc_range_x4<false, true, kOne, kRolling, kCohesion>
                  : disc_disc_range_x4<false, false, kOne, kRolling, kCohesion>;
}
template <bool kRolling, bool kCohesion>
PairRange pick(bool dashpot, bool friction, bool one) {
  return one ? pick<true, kRolling, kCohesion>(dashpot, friction)
             : pick<false, kRolling, kCohesion>(dashpot, friction);
}
}  // namespace

PairRange disc_disc_x4_kernel(bool dashpot, bool friction, bool one, bool rolling, bool cohesion) {
  if (!avx2_available()) return nullptr;
  if (rolling)
    return cohesion ? pick<true, true>(dashpot, friction, one)
                    : pick<true, false>(dashpot, friction, one);
  return cohesion ? pick<false, true>(dashpot, friction, one)
                  : pick<false, false>(dashpot, friction, one);
}
#else
PairRange disc_disc_x4_kernel(bool, bool, bool, bool, bool) {
  return nullptr;
}
#endif

}  // namespace dem
