#include "effects/wall_motion.hpp"

#include <cmath>

#include "contact/contact_stage.hpp"
#include "probe/energy.hpp"
#include "world.hpp"

namespace dem {

void MovingWalls::run(World& w) {
  // Work done on the blocks over the step by the wall contacts' forces (evaluated this step).
  const WallContacts& C = w.s.wall_contacts;
  double work = 0.0;
  for (std::size_t k = 0; k < C.size(); ++k) {
    if (!C.active[k]) continue;
    const Vec2 v = w.walls.wall_velocity[w.walls.groups[C.group[k]].wall];
    work += (C.fx[k] * v.x + C.fy[k] * v.y) * w.dt;
  }
  if (w.polygons) work += polygon_wall_power(w) * w.dt;
  w.s.energy.boundary_work += work;
  double vmax = 0.0;
  for (std::size_t id = 0; id < w.walls.wall_velocity.size(); ++id) {
    const Vec2 v = w.walls.wall_velocity[id];
    if (v.x == 0.0 && v.y == 0.0) continue;
    const Vec2 d = v * w.dt;
    w.s.wall_offset[id] += d;
    place_wall(w.walls, rest_, static_cast<int>(id), w.s.wall_offset[id]);
    vmax = std::max(vmax, norm(v));
  }
  w.travel += vmax * w.dt;
  if (!(w.moved + w.travel <= 0.5 * w.margin)) w.need_search = true;
}

void TimedWalls::run(World& w) {
  for (std::size_t id = 0; id < w.walls.wall_remove_at.size(); ++id)
    if (w.s.wall_alive[id] && w.s.time >= w.walls.wall_remove_at[id])
      kill_wall(w, static_cast<int>(id));
}

void kill_wall(World& w, int id) {
  // The normal springs pressed against it vanish with it: their energy is dissipated.
  WallContacts& C = w.s.wall_contacts;
  for (std::size_t k = 0; k < C.size(); ++k) {
    if (!C.active[k] || w.walls.groups[C.group[k]].wall != id) continue;
    w.s.energy.dissipated += wall_contact_strain(w, k);
    C.active[k] = 0, C.fn[k] = 0.0, C.ft[k] = 0.0;
    if (C.rolling_history) C.mr[k] = 0.0;  // its rolling spring too (counted in the strain)
  }
  if (w.polygons) release_polygon_wall(w, id);
  w.s.wall_alive[id] = 0;
  w.walls.wall_alive[id] = 0;
  w.need_search = true;
}

void DomainStage::run(World& w) {
  const Box& box = *w.scene.settings.domain;
  BlockArrays& B = w.s.blocks;
  for (std::size_t k = B.size(); k-- > 0;) {
    if (box.contains({B.x[k], B.y[k]})) continue;
    finish_pending_kick(w);  // the block leaves with its energy at the step's end
    remove_block_at(w, k);
  }
}

}  // namespace dem
