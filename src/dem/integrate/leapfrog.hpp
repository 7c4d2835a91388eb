// Velocity Verlet (kick-drift-kick leapfrog), split into two stages around the force stages:
//   drift: v += F/m dt/2; x += v dt          (v is now the mid-step velocity)
//   ... search, contacts, forces at the new positions, effects (using the mid-step velocity) ...
//   kick:  v += F/m dt/2                     (v synchronised with x again)
// Rationale: second order, symplectic for conservative forces, and positions, velocities and
// forces are synchronised at the end of every step, so energies, checkpoints and edits between
// steps see one consistent state. The drift writes the pair loop's packed record of each block
// as it moves it (integrate/drift_blocks.hpp), and measures how far the farthest block has moved
// from where the last search saw it (more than half the margin: a new search). The drift checks
// that the positions stayed finite, the kick the velocities and spins, and both name the first
// block that did not. Without an effect stage between the forces and the kick, the force stage
// does the kick in its own pass (contact/contact_stage.hpp) and KickStage is not in the pipeline.
// Within a run of several steps that nothing looks at between them, that kick may wait for the
// next drift, which then does both in one pass (integrate/kick_drift.hpp): the same bits.
#pragma once
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <cstddef>

#include "stage.hpp"

namespace dem {

struct World;
struct DriftArrays;  // integrate/drift_blocks.hpp
// A drift loop over blocks [b, e) (integrate/drift_blocks.hpp).
using DriftRange = void (*)(const DriftArrays a, double h, double dt, std::size_t b, std::size_t e,
                            double& vmax2, double& sum);
struct GatherArrays;  // contact/force_gather.hpp
// The closing kick and the next drift in one pass (integrate/kick_drift.hpp).
using KickDriftRange = bool (*)(const World& w, const GatherArrays g, const DriftArrays d,
                                double gx, double gy, double h, double dt, std::size_t b,
                                std::size_t e, double& vmax2, double& sum);
struct KickArrays;  // integrate/kick_blocks.hpp
// A kick loop over blocks [b, e); true when a value it left is not finite.
using KickRange = bool (*)(const KickArrays a, double h, std::size_t b, std::size_t e);

// True when all three are finite: x - x is 0 for finite x and NaN otherwise, so one test of the
// sum covers NaN and infinity.
inline bool finite_sum(double a, double b, double c) {
  const double probe = (a - a) + (b - b) + (c - c);
  return probe == 0.0;
}

// The kick's half step for one block (v += F/m dt/2, spin += T/I dt/2): KickStage and the force
// stage's pass with the kick (contact/contact_stage.cpp) share it, so both compute the same bits.
// False when a result is not finite.
inline bool half_kick(double& vx, double& vy, double& om, double fx, double fy, double tq,
                      double im, double ii, double h) {
  vx += fx * im * h, vy += fy * im * h, om += tq * ii * h;
  return finite_sum(vx, vy, om);
}

#if defined(__SSE2__)
// half_kick for blocks k and k + 1 in SSE2 lanes, the same operations lane by lane (the same
// bits): the drift, the force gather and the kick stage's two-block loops share it.
struct KickedX2 {
  __m128d vx, vy, om;
};
inline KickedX2 half_kick_x2(const double* vx, const double* vy, const double* om, __m128d fx,
                             __m128d fy, __m128d tq, __m128d im, __m128d ii, __m128d h) {
  return {_mm_add_pd(_mm_loadu_pd(vx), _mm_mul_pd(_mm_mul_pd(fx, im), h)),
          _mm_add_pd(_mm_loadu_pd(vy), _mm_mul_pd(_mm_mul_pd(fy, im), h)),
          _mm_add_pd(_mm_loadu_pd(om), _mm_mul_pd(_mm_mul_pd(tq, ii), h))};
}
inline void store_x2(double* vx, double* vy, double* om, const KickedX2& v) {
  _mm_storeu_pd(vx, v.vx), _mm_storeu_pd(vy, v.vy), _mm_storeu_pd(om, v.om);
}
// finite_sum lane by lane: 0 in a lane while its three values are finite, NaN otherwise.
inline __m128d finite_probe_x2(const KickedX2& v) {
  return _mm_add_pd(_mm_add_pd(_mm_sub_pd(v.vx, v.vx), _mm_sub_pd(v.vy, v.vy)),
                    _mm_sub_pd(v.om, v.om));
}
// True when some lane of the probes' sum is not 0 (NaN compares not equal).
inline bool probe_failed_x2(__m128d probe) {
  return _mm_movemask_pd(_mm_cmpneq_pd(probe, _mm_setzero_pd())) != 0;
}
#endif

// Throws UnstableError naming the first block with a position, velocity or spin that is not
// finite (called once a loop has seen a sign of one); returns if there is none. With
// `velocities_first`, a block's velocities and spin are named before its position: the kick's
// failure, found after the pass that kicked and then moved the blocks (integrate/kick_drift.hpp).
void throw_if_not_finite(const World& w, bool velocities_first = false);

class DriftStage final : public Stage {
 public:
  DriftStage();
  const char* name() const override { return "drift"; }
  const char* category() const override { return "integration"; }
  void run(World& w) override;

 private:
  // The four-block loop where the processor has AVX2 (integrate/drift_blocks_x4.cpp), picked
  // when the pipeline is built; nullptr: the two-block loop.
  DriftRange x4_ = nullptr;
  // With the last step's kick left to this drift (World::kick_pending): the one pass that does
  // both (integrate/kick_drift.hpp), with and without gravity.
  KickDriftRange kick_drift_[2] = {nullptr, nullptr};
};

class KickStage final : public Stage {
 public:
  KickStage();  // picks the loop's width (simd.hpp: simd_lanes)
  const char* name() const override { return "kick"; }
  const char* category() const override { return "integration"; }
  void run(World& w) override;

 private:
  KickRange x4_ = nullptr;  // the four-lane loop, or nullptr: the two-lane loop
};

}  // namespace dem
