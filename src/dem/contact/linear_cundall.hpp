// LinearCundall: Cundall & Strack's linear contact law (the "law" part of a contact).
// In: overlap delta at the step's time (m), normal relative velocity vn (m/s, > 0 separating;
// the mid-step velocity), tangential relative velocity of the contact point vt (m/s), the
// previous tangential force (N), dt (s).
// Out: normal force fn >= 0 (never pulls: kn*delta - cn*vn clamped at zero), tangential force ft
// (incremental spring, capped by Coulomb friction mu*fn), and the energy dissipated over the
// step by the dashpot, the clamp and frictional slip (J).
//
// Contact onset and release are resolved inside the step: the force applied is the average of
// the (kinked) law over the step's window [t - dt/2, t + dt/2] with the overlap moving at the
// current rate, so the instant of first touch and the instant the force reaches zero need not
// fall on a step. Plain velocity Verlet samples the kink once per step and misses the
// restitution of e = 0.3 by ~64 omega*dt percent and gains or loses ~(omega dt)^2 of the energy
// in each elastic collision; averaging integrates the kink exactly for steady approach.
#pragma once
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "contact/pair_params.hpp"

namespace dem {

struct LinearCundallOut {
  double fn = 0.0;
  double ft = 0.0;
  double dissipated = 0.0;
};

// Window averages of max(0, d + w s) and of [d + w s > 0] for s in [-dt/2, dt/2]; h = |w| dt/2.
inline double window_mean(double d, double h) {
  if (d >= h) return d;
  if (d <= -h) return 0.0;
  const double b = d + h;
  return b * b / (4.0 * h);
}
inline double window_fraction(double d, double h) {
  if (d >= h) return 1.0;
  if (d <= -h) return 0.0;
  return (d + h) / (2.0 * h);
}

// x < y ? a : b without a branch (compilers turn the ternary into a jump when they guess it is
// predictable; on a random condition that jump is mispredicted half the time). With SSE2 the
// comparison's mask stays in the vector registers (no round trip through the integer ones).
inline double select_less(double x, double y, double a, double b) {
#if defined(__SSE2__)
  const __m128d m = _mm_cmplt_sd(_mm_set_sd(x), _mm_set_sd(y));
  return _mm_cvtsd_f64(_mm_or_pd(_mm_and_pd(m, _mm_set_sd(a)), _mm_andnot_pd(m, _mm_set_sd(b))));
#else
  const std::uint64_t m = 0 - static_cast<std::uint64_t>(x < y);
  return std::bit_cast<double>((std::bit_cast<std::uint64_t>(a) & m) |
                               (std::bit_cast<std::uint64_t>(b) & ~m));
#endif
}

template <bool kDashpot, bool kFriction>
inline LinearCundallOut linear_cundall(const PairParams& pp, double cn, double delta, double vn,
                                       double vt, double ft_old, double dt) {
  LinearCundallOut o;
  const double h = 0.5 * std::abs(vn) * dt;
  double fn;
  if constexpr (kDashpot) {
    // Approaching: spring plus dashpot while touching. Separating: kn*delta - cn*vn, clamped,
    // i.e. a spring shifted by cn vn / kn. A lasting contact (overlap beyond the window in
    // both forms, the common case in a dense pack) takes the branch-free path: the sign of vn
    // is random there, and a branch on it is mispredicted half the time. Same values either way.
    const double shifted = delta - cn * vn * pp.inv_kn;
    const bool approaching = vn < 0.0;
    if (select_less(vn, 0.0, delta, shifted) >= h)
      fn = select_less(vn, 0.0, pp.kn * delta - cn * vn, pp.kn * shifted);
    else if (approaching)
      fn = pp.kn * window_mean(delta, h) + cn * -vn * window_fraction(delta, h);
    else
      fn = pp.kn * window_mean(shifted, h);
  } else {
    fn = pp.kn * window_mean(delta, h);
  }
  o.fn = fn;
  if constexpr (kFriction) {
    const double ft = ft_old - pp.kt * vt * dt;
    const double cap = pp.friction * fn;
    o.ft = std::max(-cap, std::min(ft, cap));  // Coulomb's cap, without a branch
  }
  return o;
}

// Energy dissipated by one contact over the drift that just ended (J): the work the bodies did
// on it, with the trapezoid of the previous and the new force (exactly how velocity Verlet
// applies a force, half a kick on each side of its instant), less the increase of its springs'
// energy. Zero for a purely elastic contact; the dashpot, the clamp, Coulomb slip, and springs
// released when the contact ends all show up here. delta is the new overlap, vn and vt the
// normal and tangential relative velocities over the drift.
inline double contact_dissipation(const PairParams& pp, double fn_old, double fn_new, double ft_old,
                                  double ft_new, double delta, double vn, double vt, double dt,
                                  bool friction) {
  const double dd = -vn * dt;  // overlap increase over the drift
  const double d_new = delta > 0.0 ? delta : 0.0;
  const double d_old = delta - dd > 0.0 ? delta - dd : 0.0;
  double diss = 0.5 * (fn_old + fn_new) * dd - 0.5 * pp.kn * (d_new * d_new - d_old * d_old);
  if (friction)
    diss +=
        -0.5 * (ft_old + ft_new) * vt * dt - 0.5 * (ft_new * ft_new - ft_old * ft_old) * pp.inv_kt;
  return diss;
}

}  // namespace dem
