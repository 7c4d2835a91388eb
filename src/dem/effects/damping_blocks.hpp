// The damping stages' loops over a range of blocks (effects/damping.hpp has the laws), in a
// header so that tests/test_block_loops.cpp can hold the four-lane loops against these.
// Each loop adds the damping force to the blocks' forces and returns the power it absorbs over
// the range (W), summed block by block in index order: the four-lane loops (damping_x4.cpp)
// add their lanes' powers in that order too, so the totals are the same bits.
#pragma once
#include <cmath>
#include <cstddef>

#include "effects/damping.hpp"
#include "integrate/leapfrog.hpp"
#include "model/blocks.hpp"

namespace dem {

// The arrays the damping loops read and write, as values (passed by value).
struct DampArrays {
  double *fx, *fy, *tq;
  const double *vx, *vy, *om, *im, *ii, *mass;
  explicit DampArrays(BlockArrays& B)
      : fx(B.fx.data()),
        fy(B.fy.data()),
        tq(B.torque.data()),
        vx(B.vx.data()),
        vy(B.vy.data()),
        om(B.spin.data()),
        im(B.inv_mass.data()),
        ii(B.inv_inertia.data()),
        mass(B.mass.data()) {}
};

// -1, 0 or 1, without a branch: in a pile the velocities' signs are random, and the branches
// were mispredicted about half the time (the damping stage took 550 us a step at 40,000 discs).
inline double sgn(double v) {
  return static_cast<double>(static_cast<int>(v > 0.0) - static_cast<int>(v < 0.0));
}

// Power of a damping force (dx, dy, dt_) on block k at the step's instant: velocity Verlet
// applies the force half a kick either side of it, so its work over the step is the force
// times the synchronised velocity v = v_mid + F dt / 2m (F the total force, damping included).
inline double damping_power(const DampArrays& A, std::size_t k, double dx, double dy, double dt_,
                            double h) {
  double vx = A.vx[k], vy = A.vy[k], om = A.om[k];  // v after the half kick (leapfrog.hpp)
  half_kick(vx, vy, om, A.fx[k], A.fy[k], A.tq[k], A.im[k], A.ii[k], h);
  return dx * vx + dy * vy + dt_ * om;
}

// Local (Cundall) damping with coefficient a of blocks [b, e): -a |F| sign(v) per component.
// The powers are added to s (the sum so far) block by block.
inline double local_damping_blocks(const DampArrays A, double a, double h, std::size_t b,
                                   std::size_t e, double s = 0.0) {
  for (std::size_t k = b; k < e; ++k) {
    const double dx = -a * std::abs(A.fx[k]) * sgn(A.vx[k]);
    const double dy = -a * std::abs(A.fy[k]) * sgn(A.vy[k]);
    const double dt_ = -a * std::abs(A.tq[k]) * sgn(A.om[k]);
    A.fx[k] += dx, A.fy[k] += dy, A.tq[k] += dt_;
    s += -damping_power(A, k, dx, dy, dt_, h);
  }
  return s;
}

// Viscous damping with coefficient c (1/s) of blocks [b, e): F = -c m v, T = -c I omega.
inline double viscous_damping_blocks(const DampArrays A, double c, double h, std::size_t b,
                                     std::size_t e, double s = 0.0) {
  for (std::size_t k = b; k < e; ++k) {
    const double m = A.mass[k];
    const double inertia = A.ii[k] > 0.0 ? 1.0 / A.ii[k] : 0.0;
    const double dx = -c * m * A.vx[k], dy = -c * m * A.vy[k], dt_ = -c * inertia * A.om[k];
    A.fx[k] += dx, A.fy[k] += dy, A.tq[k] += dt_;
    s += -damping_power(A, k, dx, dy, dt_, h);
  }
  return s;
}

// The loops four blocks at a time (damping_x4.cpp, AVX2): the same bits; nullptr where the
// processor lacks AVX2 (the stages pick by simd.hpp's simd_lanes).
DampRange local_damping_x4_kernel();
DampRange viscous_damping_x4_kernel();

}  // namespace dem
