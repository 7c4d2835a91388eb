#include "effects/damping.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "block_ranges.hpp"
#include "contact/pair_scatter.hpp"
#include "effects/damping_blocks.hpp"
#include "simd.hpp"
#include "world.hpp"

namespace dem {

namespace {

// Runs f(b, e) -> dissipated power for each fixed block chunk [b, e) (kBlockChunk,
// contact/pair_scatter.hpp); returns the total (W), summed chunk by chunk so the result does
// not depend on the thread count. Each thread takes the chunks of its blocks in the other
// per-block loops (block_ranges.hpp), on as many threads as the contact stage.
template <class F>
double chunked_power(World& w, F&& f) {
  const std::size_t n = w.s.blocks.size();
  std::vector<double> part((n + kBlockChunk - 1) / kBlockChunk, 0.0);
  const BlockRanges ranges = block_ranges(w);
#pragma omp parallel num_threads(ranges.count) if (ranges.count > 1)
  for_my_chunks(
      ranges, kBlockChunk, omp_get_thread_num(), omp_get_num_threads(),
      [&](std::size_t c) { part[c] = f(c * kBlockChunk, std::min(n, (c + 1) * kBlockChunk)); });
  double total = 0.0;
  for (double p : part) total += p;
  return total;
}

// The widest loop this processor runs (damping_blocks.hpp: the same bits either way).
DampRange pick(DampRange x4, DampRange scalar) {
  return simd_lanes() >= 4 && x4 ? x4 : scalar;
}
DampRange local_scalar() {
  return [](const DampArrays A, double a, double h, std::size_t b, std::size_t e) {
    return local_damping_blocks(A, a, h, b, e);
  };
}
DampRange viscous_scalar() {
  return [](const DampArrays A, double c, double h, std::size_t b, std::size_t e) {
    return viscous_damping_blocks(A, c, h, b, e);
  };
}

// Viscous damping with coefficient c (1/s) on every block: F = -c m v, T = -c I omega, added to
// the forces; returns the power it absorbs (W). ViscousDamping and AdaptiveDamping share it.
double viscous_power(World& w, DampRange loop, double c, double h) {
  const DampArrays A(w.s.blocks);
  return chunked_power(
      w, [A, loop, c, h](std::size_t b, std::size_t e) { return loop(A, c, h, b, e); });
}
}  // namespace

LocalDamping::LocalDamping(double alpha)
    : alpha_(alpha), loop_(pick(local_damping_x4_kernel(), local_scalar())) {}
ViscousDamping::ViscousDamping(double c)
    : c_(c), loop_(pick(viscous_damping_x4_kernel(), viscous_scalar())) {}
AdaptiveDamping::AdaptiveDamping(double ratio)
    : ratio_(ratio), loop_(pick(viscous_damping_x4_kernel(), viscous_scalar())) {}

void LocalDamping::run(World& w) {
  BlockArrays& B = w.s.blocks;
  const DampArrays A(B);
  const double a = alpha_, h = 0.5 * w.dt;
  const DampRange loop = loop_;
  const double p = chunked_power(
      w, [A, loop, a, h](std::size_t b, std::size_t e) { return loop(A, a, h, b, e); });
  w.s.energy.dissipated += p * w.dt;
}

void ViscousDamping::run(World& w) {
  w.s.energy.dissipated += viscous_power(w, loop_, c_, 0.5 * w.dt) * w.dt;
}

void AdaptiveDamping::run(World& w) {
  BlockArrays& B = w.s.blocks;
  // Twice the kinetic energy (mid-step velocities) and the power the current c absorbs.
  const double two_ke = chunked_power(w, [&](std::size_t b, std::size_t e) {
    double sum = 0.0;
    for (std::size_t k = b; k < e; ++k) {
      const double inertia = B.inv_inertia[k] > 0.0 ? 1.0 / B.inv_inertia[k] : 0.0;
      sum += B.mass[k] * (B.vx[k] * B.vx[k] + B.vy[k] * B.vy[k]) + inertia * B.spin[k] * B.spin[k];
    }
    return sum;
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
  w.s.energy.dissipated += viscous_power(w, loop_, c, 0.5 * w.dt) * w.dt;
}

}  // namespace dem
