// The step's closing kick and the next step's drift in one pass over the blocks, for runs of
// several steps (Simulation::run) where nothing looks at the state between two steps.
// Rationale: the force gather with the kick (contact/force_gather.hpp) and the drift
// (integrate/drift_blocks.hpp) each stream the blocks' arrays; once the pile is out of cache
// they are bound by memory, and a block's velocities, forces and masses come from memory twice
// a step. Done in one pass, each block is gathered, kicked, kicked again and moved while its
// values are in registers: the same operations in the same order as the two passes, so the same
// bits. The pass leaves the forces of the step behind it in the blocks' sums only (the arrays fx,
// fy and torque keep the step before's, which nothing reads before the next gather writes them:
// the last step of a run closes with the gather, so a run ends with every array current).
#pragma once
#include <cstddef>

#include "contact/force_gather.hpp"
#include "integrate/drift_blocks.hpp"

namespace dem {

// KickDriftRange (integrate/leapfrog.hpp) runs blocks [b, e): gathered and kicked, then the drift
// (the next step's half kick, positions over dt); h = dt / 2 for both kicks. vmax2 and sum as the
// drift's; true when a value the closing kick left is not finite.

// The four-lane pass (integrate/kick_drift_x4.cpp, AVX2; scenes without polygons), or nullptr
// where the processor lacks AVX2: the kick is then not deferred (ForceStage).
KickDriftRange kick_drift_x4_kernel(bool gravity);

}  // namespace dem
