#include "effects/damping.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "integrate/leapfrog.hpp"
#include "parallel.hpp"
#include "world.hpp"

namespace dem {

namespace {

// Runs f(k) -> dissipated power for every block in the fixed block chunks (kBlockChunk,
// contact/pair_scatter.hpp); returns the total (W),
// summed chunk by chunk so the result does not depend on the thread count.
template <class F>
double chunked_power(std::size_t n, F&& f) {
  const std::ptrdiff_t chunks = static_cast<std::ptrdiff_t>((n + kBlockChunk - 1) / kBlockChunk);
  std::vector<double> part(chunks, 0.0);
#pragma omp parallel for schedule(static) if (static_cast <std::ptrdiff_t>(n) > kParallelBlocks)
  for (std::ptrdiff_t c = 0; c < chunks; ++c) {
    double s = 0.0;
    const std::size_t e = std::min(n, (c + 1) * kBlockChunk);
    for (std::size_t k = c * kBlockChunk; k < e; ++k) s += f(k);
    part[c] = s;
  }
  double total = 0.0;
  for (double p : part) total += p;
  return total;
}

// -1, 0 or 1, without a branch: in a pile the velocities' signs are random, and the branches
// were mispredicted about half the time (the damping stage took 550 us a step at 40,000 discs).
inline double sgn(double v) {
  return static_cast<double>(static_cast<int>(v > 0.0) - static_cast<int>(v < 0.0));
}

// The arrays the damping loops read and write, as values a lambda captures by copy.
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

// Power of a damping force (dx, dy, dt_) on block k at the step's instant: velocity Verlet
// applies the force half a kick either side of it, so its work over the step is the force
// times the synchronised velocity v = v_mid + F dt / 2m (F the total force, damping included).
inline double damping_power(const DampArrays& A, std::size_t k, double dx, double dy, double dt_,
                            double h) {
  double vx = A.vx[k], vy = A.vy[k], om = A.om[k];  // v after the half kick (leapfrog.hpp)
  half_kick(vx, vy, om, A.fx[k], A.fy[k], A.tq[k], A.im[k], A.ii[k], h);
  return dx * vx + dy * vy + dt_ * om;
}

// Viscous damping with coefficient c (1/s) on every block: F = -c m v, T = -c I omega, added to
// the forces; returns the power it absorbs (W). ViscousDamping and AdaptiveDamping share it.
double viscous_power(BlockArrays& B, double c, double h) {
  const DampArrays A(B);
  return chunked_power(B.size(), [A, c, h](std::size_t k) {
    const double m = A.mass[k];
    const double inertia = A.ii[k] > 0.0 ? 1.0 / A.ii[k] : 0.0;
    const double dx = -c * m * A.vx[k], dy = -c * m * A.vy[k], dt_ = -c * inertia * A.om[k];
    A.fx[k] += dx, A.fy[k] += dy, A.tq[k] += dt_;
    return -damping_power(A, k, dx, dy, dt_, h);
  });
}
}  // namespace

void LocalDamping::run(World& w) {
  BlockArrays& B = w.s.blocks;
  const DampArrays A(B);
  const double a = alpha_, h = 0.5 * w.dt;
  const double p = chunked_power(B.size(), [A, a, h](std::size_t k) {
    const double dx = -a * std::abs(A.fx[k]) * sgn(A.vx[k]);
    const double dy = -a * std::abs(A.fy[k]) * sgn(A.vy[k]);
    const double dt_ = -a * std::abs(A.tq[k]) * sgn(A.om[k]);
    A.fx[k] += dx, A.fy[k] += dy, A.tq[k] += dt_;
    return -damping_power(A, k, dx, dy, dt_, h);
  });
  w.s.energy.dissipated += p * w.dt;
}

void ViscousDamping::run(World& w) {
  w.s.energy.dissipated += viscous_power(w.s.blocks, c_, 0.5 * w.dt) * w.dt;
}

void AdaptiveDamping::run(World& w) {
  BlockArrays& B = w.s.blocks;
  // Twice the kinetic energy (mid-step velocities) and the power the current c absorbs.
  const double two_ke = chunked_power(B.size(), [&](std::size_t k) {
    const double inertia = B.inv_inertia[k] > 0.0 ? 1.0 / B.inv_inertia[k] : 0.0;
    return B.mass[k] * (B.vx[k] * B.vx[k] + B.vy[k] * B.vy[k]) + inertia * B.spin[k] * B.spin[k];
  });
  double& c = w.s.adaptive_c;
  const double c_max = 0.5 / w.dt;  // beyond this the explicit update would overshoot
  if (w.s.last_kinetic >= 0.0) {
    const double rate = std::abs(0.5 * two_ke - w.s.last_kinetic) / w.dt;  // |dE_k/dt|
    const double power = c * two_ke;
    if (power < ratio_ * rate)
      c = std::min(c_max, std::max(c * 1.05, 1e-3 / w.critical_dt));
    else
      c *= 0.95;
  }
  w.s.last_kinetic = 0.5 * two_ke;
  w.s.energy.dissipated += viscous_power(B, c, 0.5 * w.dt) * w.dt;
}

}  // namespace dem
