// Rolling resistance: the elastic-plastic spring-dashpot model ("type C" of Ai, Chen, Rotter &
// Ooi 2011, Powder Technology 206: 269-282), the one 2D sandpile studies use.
// In: the pair's parameters, R* = r1 r2 / (r1 + r2) (against a wall: r), the normal force fn,
// the relative rotation rate w_rel = w_i - w_j (rad/s; against a wall: w_i), the rolling
// moment carried from the last step M (N m, history), the rolling mode's inertia
// I_r = 1 / (1/(I_i + m_i r_i^2) + 1/(I_j + m_j r_j^2)) (only read with a dashpot), dt.
// Out: the new spring moment (history), the moment applied to i (its opposite acts on j), and
// the energy dissipated over the step (J).
//   spring   M_k += -k_r w_rel dt, k_r = 2.25 kn mu_r^2 R*^2 (Ai et al.'s stiffness; for a
//            disc on a wall the rolling mode's frequency is then 1.22 mu_r times the normal
//            mode's, so it never sets the time step for mu_r < 0.8),
//   limit    |M_k| <= mu_r R* fn (full mobilisation: it slides, plastically),
//   dashpot  M_d = -C_r w_rel, C_r = eta_r 2 sqrt(I_r k_r) (rolling_damping = eta_r, off by
//            default), acting only while the spring is below its limit (Ai's f = 0).
// With the limit reached, a disc on an incline rolls with a = 2/3 g (sin t - mu_r cos t).
#pragma once
#include <cmath>

#include "contact/pair_params.hpp"

namespace dem {

struct RollingOut {
  double spring = 0.0;      // N m, new spring moment (history)
  double moment = 0.0;      // N m, on block i (spring + dashpot)
  double dissipated = 0.0;  // J, this step
};

inline double rolling_stiffness(const PairParams& pp, double r_eff) {
  return 2.25 * pp.kn * pp.rolling * pp.rolling * r_eff * r_eff;
}

inline RollingOut rolling_resistance(const PairParams& pp, double r_eff, double fn, double w_rel,
                                     double m_old, double inertia_r, double dt) {
  RollingOut o;
  const double kr = rolling_stiffness(pp, r_eff);
  const double cap = pp.rolling * r_eff * (fn > 0.0 ? fn : 0.0);
  double m = m_old - kr * w_rel * dt;
  const bool slipping = std::abs(m) > cap;
  if (slipping) m = std::copysign(cap, m);
  o.spring = m;
  o.moment = m;
  // Work the bodies did on the spring (trapezoid, as the contact law books it), less the gain
  // of its energy m^2 / (2 k_r).
  o.dissipated = -0.5 * (m_old + m) * w_rel * dt - 0.5 * (m * m - m_old * m_old) / kr;
  if (pp.rolling_damping > 0.0 && !slipping) {
    const double md = -pp.rolling_damping * 2.0 * std::sqrt(inertia_r * kr) * w_rel;
    o.moment += md;
    o.dissipated += -md * w_rel * dt;
  }
  return o;
}

// Energy of a rolling spring (J).
inline double rolling_strain(const PairParams& pp, double r_eff, double m) {
  return pp.rolling > 0.0 ? 0.5 * m * m / rolling_stiffness(pp, r_eff) : 0.0;
}

}  // namespace dem
