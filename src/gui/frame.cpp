// Capturing frames: copies of the block arrays, contacts as links, alive walls, run figures.
#include "frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/polygon.hpp"
#include "probe_values.hpp"

namespace sand::gui {

int Frame::index_of(int block_id) const {
  if (block_id >= 0 && block_id < static_cast<int>(id.size()) && id[block_id] == block_id)
    return block_id;
  const auto it = std::find(id.begin(), id.end(), block_id);
  return it == id.end() ? -1 : static_cast<int>(it - id.begin());
}

std::shared_ptr<const PolygonShapes> polygon_shapes(const dem::Simulation& sim) {
  auto shapes = std::make_shared<PolygonShapes>(sim.polygon_outlines());
  for (const auto& outline : *shapes)
    if (!outline.empty()) return shapes;
  return nullptr;
}

std::shared_ptr<const PolygonShapes> polygon_shapes(const dem::Scene& scene) {
  auto shapes = std::make_shared<PolygonShapes>(scene.blocks.size());
  bool any = false;
  for (std::size_t k = 0; k < scene.blocks.size(); ++k) {
    const dem::BlockSpec& b = scene.blocks[k];
    dem::ConvexPolygon poly;
    std::string why;
    if (b.kind != dem::BlockKind::Polygon ||
        !dem::make_convex_polygon(b.vertices, b.angle, poly, why))
      continue;
    (*shapes)[k] = std::move(poly.local);  // the body frame the engine would build
    any = true;
  }
  if (!any) return nullptr;
  return shapes;
}

FramePtr capture_frame(const dem::Simulation& sim, const FrameStats& st) {
  auto f = std::make_shared<Frame>();
  f->serial = st.serial, f->scene_serial = st.scene_serial, f->title = st.title;
  f->steps_per_second = st.steps_per_second, f->publish_seconds = st.publish_seconds;
  f->running = st.running, f->shapes = st.shapes;
  f->time = sim.time(), f->step = sim.steps(), f->dt = sim.dt();
  f->critical_dt = sim.critical_dt(), f->current_critical_dt = sim.current_critical_dt();
  f->energy = sim.energy();
  f->profile = sim.profile();
  f->cost = dem::cost_table(sim);
  f->max_overlap_ratio = sim.max_overlap_ratio();
  f->probes = capture_probes(sim);
  for (const dem::Material& m : sim.scene().materials) f->material_names.push_back(m.name);

  const dem::BlockArrays& B = sim.blocks();
  f->x = B.x, f->y = B.y, f->angle = B.angle, f->radius = B.radius, f->vx = B.vx, f->vy = B.vy;
  f->x0 = B.x0, f->y0 = B.y0, f->fx = B.fx, f->fy = B.fy;
  f->material = B.material, f->kind = B.kind, f->id = B.id;

  constexpr double inf = std::numeric_limits<double>::infinity();
  dem::Box box{{inf, inf}, {-inf, -inf}};
  auto grow = [&box](double x, double y, double r) {
    box.lo.x = std::min(box.lo.x, x - r), box.lo.y = std::min(box.lo.y, y - r);
    box.hi.x = std::max(box.hi.x, x + r), box.hi.y = std::max(box.hi.y, y + r);
  };
  for (std::size_t k = 0; k < B.size(); ++k)
    if (std::isfinite(B.x[k]) && std::isfinite(B.y[k])) grow(B.x[k], B.y[k], B.radius[k]);

  const dem::WallPieces& W = sim.walls();
  for (std::size_t id = 0; id < W.wall_lines.size(); ++id) {
    if (!sim.wall_alive(static_cast<int>(id))) continue;
    f->walls.push_back({static_cast<int>(id), W.wall_lines[id]});
    for (const dem::Vec2& p : W.wall_lines[id]) grow(p.x, p.y, 0.0);
  }
  if (!(box.lo.x <= box.hi.x)) box = {{-1, -1}, {1, 1}};
  f->bounds = box;

  // Contacts: ids back to indices (ids ascend with index unless re-ordered).
  const std::vector<dem::ContactInfo> cs = sim.contacts();
  int max_id = -1;
  for (std::int32_t i : B.id) max_id = std::max(max_id, static_cast<int>(i));
  std::vector<std::int32_t> at(static_cast<std::size_t>(max_id + 1), -1);
  for (std::size_t k = 0; k < B.size(); ++k) at[B.id[k]] = static_cast<std::int32_t>(k);
  f->links.reserve(cs.size());
  for (const dem::ContactInfo& c : cs) {
    if (c.a < 0 || c.a > max_id || at[c.a] < 0) continue;
    const int i = at[c.a];
    Link l;
    l.x1 = B.x[i], l.y1 = B.y[i], l.fn = c.fn, l.wall = c.wall;
    if (c.wall) {
      l.x2 = c.x, l.y2 = c.y;
    } else {
      if (c.b < 0 || c.b > max_id || at[c.b] < 0) continue;
      l.x2 = B.x[at[c.b]], l.y2 = B.y[at[c.b]];
    }
    f->max_fn = std::max(f->max_fn, c.fn);
    f->links.push_back(l);
  }
  f->contact_count = static_cast<int>(cs.size());
  return f;
}

}  // namespace sand::gui
