// Time-dependent walls: stages that exist only when some wall moves or has a removal time.
// - MovingWalls: moves each moving wall by v dt per step (exactly as prescribed, whatever the
//   contact forces), placing it at its compiled position + its offset so that a restart from
//   a checkpoint rebuilds it bit-identically; books the work it does on the blocks as boundary
//   work; the walls' travel consumes the search margin like the blocks' does.
// - TimedWalls: removes a wall (a gate) when the time reaches its `remove_at`.
#pragma once
#include "stage.hpp"
#include "world.hpp"

namespace dem {

class MovingWalls final : public Stage {
 public:
  const char* name() const override { return "moving walls"; }
  const char* category() const override { return "effects"; }
  void run(World& w) override;
};

class TimedWalls final : public Stage {
 public:
  const char* name() const override { return "timed walls"; }
  const char* category() const override { return "effects"; }
  void run(World& w) override;
};

// Removes blocks outside the scene's domain, counting their energy as removed.
class DomainStage final : public Stage {
 public:
  const char* name() const override { return "domain"; }
  const char* category() const override { return "effects"; }
  void run(World& w) override;
};

// Removes wall `id` now (its pressed springs' energy is counted as dissipated).
void kill_wall(World& w, int id);

}  // namespace dem
