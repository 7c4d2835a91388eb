// Cohesion: a linear tensile strength between touching blocks (PFC's "linear contact bond" in
// its simplest form).
// - A bond forms when two blocks (or a disc and a wall) of a cohesive pair (cohesion C > 0,
//   mixed by the smaller value) touch.
// - While it holds, the normal law is not clamped at zero: fn = kn delta (- cn vn with a
//   dashpot) may pull, down to -C; the tangential spring is capped by mu (fn + C) (Mohr-Coulomb
//   with the tensile strength as its intercept), so a bond at zero load still resists shear.
// - It breaks when the pull would exceed C (fn < -C): the contact ends, its springs' energy is
//   dissipated, and the pair is an ordinary, non-pulling contact until it touches again.
// A bond reaches C / kn beyond touching (plus what the dashpot adds while it stretches): the
// simulation widens its search margin to at least twice the largest C / kn, so a bonded pair
// always stays among the candidate pairs until it breaks.
#pragma once
#include <cmath>

#include "contact/linear_cundall.hpp"

namespace dem {

struct CohesiveOut {
  double fn = 0.0, ft = 0.0;  // N (fn < 0: pulling)
  bool bonded = false;        // false: the bond broke this step
};

template <bool kDashpot, bool kFriction>
inline CohesiveOut cohesive_law(const PairParams& pp, double cn, double delta, double vn, double vt,
                                double ft_old, double dt) {
  CohesiveOut o;
  double fn = pp.kn * delta;
  if constexpr (kDashpot) fn -= cn * vn;
  if (fn < -pp.cohesion) return o;  // broken
  o.bonded = true;
  o.fn = fn;
  if constexpr (kFriction) {
    const double ft = ft_old - pp.kt * vt * dt;
    const double cap = pp.friction * (fn + pp.cohesion);
    o.ft = std::abs(ft) > cap ? std::copysign(cap, ft) : ft;
  }
  return o;
}

// Energy dissipated over the drift by a contact that was bonded at its start (J): as
// contact_dissipation, with the normal spring's energy 1/2 kn delta^2 on both sides of zero
// while bonded, and none once it broke (released: dissipated).
inline double cohesive_dissipation(const PairParams& pp, double fn_old, double fn_new,
                                   double ft_old, double ft_new, double delta, double vn, double vt,
                                   double dt, bool bonded_now, bool friction) {
  const double dd = -vn * dt;
  const double d_old = delta - dd;
  const double e_new = bonded_now ? 0.5 * pp.kn * delta * delta : 0.0;
  double diss = 0.5 * (fn_old + fn_new) * dd + 0.5 * pp.kn * d_old * d_old - e_new;
  if (friction)
    diss +=
        -0.5 * (ft_old + ft_new) * vt * dt - 0.5 * (ft_new * ft_new - ft_old * ft_old) * pp.inv_kt;
  return diss;
}

}  // namespace dem
