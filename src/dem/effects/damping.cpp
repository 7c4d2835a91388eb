#include "effects/damping.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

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

inline double sgn(double v) {
  return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
}

// Power of a damping force (dx, dy, dt_) on block k at the step's instant: velocity Verlet
// applies the force half a kick either side of it, so its work over the step is the force
// times the synchronised velocity v = v_mid + F dt / 2m (F the total force, damping included).
inline double damping_power(const BlockArrays& B, std::size_t k, double dx, double dy, double dt_,
                            double h) {
  const double vx = B.vx[k] + B.fx[k] * B.inv_mass[k] * h;
  const double vy = B.vy[k] + B.fy[k] * B.inv_mass[k] * h;
  const double om = B.spin[k] + B.torque[k] * B.inv_inertia[k] * h;
  return dx * vx + dy * vy + dt_ * om;
}
}  // namespace

void LocalDamping::run(World& w) {
  BlockArrays& B = w.s.blocks;
  const double a = alpha_, h = 0.5 * w.dt;
  const double p = chunked_power(B.size(), [&](std::size_t k) {
    const double dx = -a * std::abs(B.fx[k]) * sgn(B.vx[k]);
    const double dy = -a * std::abs(B.fy[k]) * sgn(B.vy[k]);
    const double dt_ = -a * std::abs(B.torque[k]) * sgn(B.spin[k]);
    B.fx[k] += dx, B.fy[k] += dy, B.torque[k] += dt_;
    return -damping_power(B, k, dx, dy, dt_, h);
  });
  w.s.energy.dissipated += p * w.dt;
}

void ViscousDamping::run(World& w) {
  BlockArrays& B = w.s.blocks;
  const double c = c_, h = 0.5 * w.dt;
  const double p = chunked_power(B.size(), [&](std::size_t k) {
    const double m = B.mass[k];
    const double inertia = B.inv_inertia[k] > 0.0 ? 1.0 / B.inv_inertia[k] : 0.0;
    const double dx = -c * m * B.vx[k], dy = -c * m * B.vy[k], dt_ = -c * inertia * B.spin[k];
    B.fx[k] += dx, B.fy[k] += dy, B.torque[k] += dt_;
    return -damping_power(B, k, dx, dy, dt_, h);
  });
  w.s.energy.dissipated += p * w.dt;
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
  const double cc = c, h = 0.5 * w.dt;
  const double p = chunked_power(B.size(), [&](std::size_t k) {
    const double m = B.mass[k];
    const double inertia = B.inv_inertia[k] > 0.0 ? 1.0 / B.inv_inertia[k] : 0.0;
    const double dx = -cc * m * B.vx[k], dy = -cc * m * B.vy[k], dt_ = -cc * inertia * B.spin[k];
    B.fx[k] += dx, B.fy[k] += dy, B.torque[k] += dt_;
    return -damping_power(B, k, dx, dy, dt_, h);
  });
  w.s.energy.dissipated += p * w.dt;
}

}  // namespace dem
