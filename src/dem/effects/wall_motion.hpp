// Time-dependent walls: stages that exist only when some wall moves or has a removal time.
// - MovingWalls: moves each moving wall by v dt per step (exactly as prescribed, whatever
//   the contact forces) and books the work it does on the blocks as boundary work; the walls'
//   travel consumes the search margin like the blocks' does. A wall is placed at its offset
//   from the walls as compiled (place_wall), never translated step by step, so a restart from
//   a checkpoint (which stores the offsets) continues bit-identically.
// - TimedWalls: removes a wall (a gate) when the time reaches its `remove_at`.
#pragma once
#include "stage.hpp"
#include "world.hpp"

namespace dem {

class MovingWalls final : public Stage {
 public:
  explicit MovingWalls(WallPieces rest) : rest_(std::move(rest)) {}
  const char* name() const override { return "moving walls"; }
  const char* category() const override { return "effects"; }
  void run(World& w) override;

 private:
  WallPieces rest_;  // the walls as compiled, at offset 0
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
