// Frames of a scene description (see scene_frame.hpp).
#include "scene_frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sand::gui {

dem::WallPieces compile_scene_walls(const dem::Scene& scene) {
  // As Simulation does: the shortest spline piece is tied to the smallest block; the piece
  // length for the search (irrelevant to the drawn line) to the largest.
  double r_min = std::numeric_limits<double>::infinity(), r_max = 0.0;
  for (const dem::BlockSpec& b : scene.blocks)
    if (std::isfinite(b.radius) && b.radius > 0)
      r_min = std::min(r_min, b.radius), r_max = std::max(r_max, b.radius);
  if (!std::isfinite(r_min)) r_min = 0.0, r_max = 0.05;
  return dem::compile_walls(scene.walls, std::max(4.0 * r_max, 1e-3), r_min);
}

FramePtr scene_frame(const dem::Scene& scene, std::uint64_t serial, std::uint64_t scene_serial,
                     const std::string& title) {
  auto f = std::make_shared<Frame>();
  f->serial = serial, f->scene_serial = scene_serial, f->title = title;
  f->dt = scene.settings.dt;
  for (const dem::Material& m : scene.materials) f->material_names.push_back(m.name);
  const std::size_t n = scene.blocks.size();
  for (auto* v :
       {&f->x, &f->y, &f->angle, &f->radius, &f->vx, &f->vy, &f->x0, &f->y0, &f->fx, &f->fy})
    v->resize(n);
  f->material.resize(n), f->kind.resize(n), f->id.resize(n);
  constexpr double inf = std::numeric_limits<double>::infinity();
  dem::Box box{{inf, inf}, {-inf, -inf}};
  auto grow = [&box](dem::Vec2 p, double r) {
    box.lo.x = std::min(box.lo.x, p.x - r), box.lo.y = std::min(box.lo.y, p.y - r);
    box.hi.x = std::max(box.hi.x, p.x + r), box.hi.y = std::max(box.hi.y, p.y + r);
  };
  for (std::size_t k = 0; k < n; ++k) {
    const dem::BlockSpec& b = scene.blocks[k];
    f->x[k] = f->x0[k] = b.position.x, f->y[k] = f->y0[k] = b.position.y;
    f->angle[k] = b.angle, f->radius[k] = b.radius;
    f->vx[k] = b.velocity.x, f->vy[k] = b.velocity.y;
    f->material[k] = static_cast<std::uint16_t>(std::max(0, b.material));
    f->kind[k] = static_cast<std::uint8_t>(b.kind);
    f->id[k] = static_cast<std::int32_t>(k);
    grow(b.position, b.radius);
  }
  f->shapes = polygon_shapes(scene);
  const dem::WallPieces wp = compile_scene_walls(scene);
  for (std::size_t w = 0; w < wp.wall_lines.size(); ++w) {
    f->walls.push_back({static_cast<int>(w), wp.wall_lines[w]});
    for (const dem::Vec2& p : wp.wall_lines[w]) grow(p, 0.0);
  }
  if (!(box.lo.x <= box.hi.x)) box = {{-1, -1}, {1, 1}};
  f->bounds = box;
  return f;
}

}  // namespace sand::gui
