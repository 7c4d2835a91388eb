// ContactStage: evaluates every candidate pair (geometry + law) in fixed chunks, in parallel;
// disc pairs add their forces into the blocks' sums as they go (contact/pair_scatter.hpp).
// ForceStage: adds to those sums each block's other contact forces in a fixed order (disc
// walls, then polygon partners ascending and polygon wall features, in list order) and gravity
// when the scene has it. When no effect stage comes between the forces and the kick (no fluid,
// no damping), it does the kick in the same pass (integrate/leapfrog.hpp): the forces are used
// where they are made, and the blocks' velocities and forces are read once instead of twice. The
// kernels are picked once, when the pipeline is built, from what the scene enables (dashpot,
// friction, gravity).
#pragma once
#include <string>

#include "contact/effect_kernels.hpp"
#include "stage.hpp"
#include "world.hpp"

namespace dem {

struct GatherArrays;  // contact/force_gather.hpp
// A force gather over blocks [first, last); true when a kicked value is not finite
// (contact/force_gather.hpp).
using GatherRange = bool (*)(const World& w, const GatherArrays a, double gx, double gy, double h,
                             std::size_t first, std::size_t last);

// The contact stage's cut for `team` threads over the `cb` block chunks, from this step's pair
// counts (w.pair_chunk) or, once timed, the chunks' smoothed times (w.chunk_cost): into
// w.chunk_cut, w.block_cut and w.wall_cut (contact_stage.cpp). Last step's cut stays while its
// longest range is within kCutSlack of the best cut's.
inline constexpr double kCutSlack = 0.03;
void cut_work(World& w, std::size_t cb, int team);

// A chunk's smoothed time after a step that took `time` (s): the cost so far (negative: none
// yet) moved a quarter of the way, a time over twice the cost counting as twice it, so that a
// thread held up once (the machine is shared) does not move the cut far for the steps after.
inline double smoothed_chunk_cost(double cost, double time) {
  if (cost < 0.0) return time;
  return 0.75 * cost + 0.25 * (time < 2.0 * cost ? time : 2.0 * cost);
}

class ContactStage final : public Stage {
 public:
  explicit ContactStage(const World& w);
  const char* name() const override { return name_.c_str(); }
  const char* category() const override { return "contacts"; }
  void run(World& w) override;

 private:
  std::string name_ = "contacts";  // "contacts + rolling resistance + cohesion" when they run
  PairKernel pairs_ = nullptr;     // picked once; runs one block chunk (contact/pair_scatter.hpp)
  void (*walls_)(World&, std::size_t, std::size_t, struct KernelEnergy&) = nullptr;
  // Polygon kernels (contact/poly_kernels.hpp); null in a scene without polygons.
  void (*poly_pairs_)(World&, std::size_t, std::size_t, struct KernelEnergy&) = nullptr;
  void (*poly_walls_)(World&, std::size_t, std::size_t, struct KernelEnergy&) = nullptr;
};

class ForceStage final : public Stage {
 public:
  ForceStage(const World& w, bool kick);
  const char* name() const override { return name_.c_str(); }
  const char* category() const override { return "forces"; }
  void run(World& w) override;
  void prime(World& w) override;  // the forces only

 private:
  bool gravity_ = false;
  bool polygons_ = false;
  bool kick_ = false;
  // The kick may wait for the next drift (World::defer_kick): with the kick, four lanes, no
  // polygons (integrate/kick_drift.hpp).
  bool defers_ = false;
  // The four-block gathers (with and without the kick) where the processor has AVX2
  // (contact/force_gather.hpp); nullptr: the two-block loop.
  GatherRange x4_kick_ = nullptr, x4_forces_ = nullptr;
  std::string name_;  // "forces", "forces + gravity", with " + kick" when it kicks
};

// The gather and kick the force stage left to the next drift (World::kick_pending), done now: for
// a stage after the forces that needs the state whole in a step that left its kick
// (DomainStage, before it removes a block). Nothing when none is pending.
void finish_pending_kick(World& w);

inline constexpr std::size_t kChunk = 2048;  // pairs per fixed chunk (energy sums)

}  // namespace dem
