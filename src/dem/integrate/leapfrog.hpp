// Velocity Verlet (kick-drift-kick leapfrog), split into two stages around the force stages:
//   drift: v += F/m dt/2; x += v dt          (v is now the mid-step velocity)
//   ... search, contacts, forces at the new positions, effects (using the mid-step velocity) ...
//   kick:  v += F/m dt/2                     (v synchronised with x again)
// Rationale: second order, symplectic for conservative forces, and positions, velocities and
// forces are synchronised at the end of every step, so energies, checkpoints and edits between
// steps see one consistent state. The drift also measures how far the farthest block has moved
// from where the last search saw it (more than half the margin: a new search). The kick checks
// that every
// value stayed finite and names the first block that did not.
#pragma once
#include "stage.hpp"

namespace dem {

class DriftStage final : public Stage {
 public:
  const char* name() const override { return "drift"; }
  const char* category() const override { return "integration"; }
  void run(World& w) override;
};

class KickStage final : public Stage {
 public:
  const char* name() const override { return "kick"; }
  const char* category() const override { return "integration"; }
  void run(World& w) override;
};

}  // namespace dem
