// Field-by-field scene comparison (see scene_compare.hpp).
#include "model/scene_compare.hpp"

#include <cstdio>

namespace dem {
namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

struct Cmp {
  std::string diff;
  void d(const std::string& what, double a, double b) {
    if (diff.empty() && !(a == b)) diff = what + ": " + num(a) + " vs " + num(b);
  }
  void v(const std::string& what, Vec2 a, Vec2 b) {
    d(what + ".x", a.x, b.x);
    d(what + ".y", a.y, b.y);
  }
  void i(const std::string& what, long long a, long long b) {
    if (diff.empty() && a != b) diff = what + ": " + std::to_string(a) + " vs " + std::to_string(b);
  }
  void s(const std::string& what, const std::string& a, const std::string& b) {
    if (diff.empty() && a != b) diff = what + ": '" + a + "' vs '" + b + "'";
  }
  void pts(const std::string& what, const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
    i(what + ".size", static_cast<long long>(a.size()), static_cast<long long>(b.size()));
    for (std::size_t k = 0; k < a.size() && k < b.size() && diff.empty(); ++k)
      v(what + "[" + std::to_string(k) + "]", a[k], b[k]);
  }
};

}  // namespace

std::string scene_difference(const Scene& a, const Scene& b) {
  Cmp c;
  const Settings &s = a.settings, &t = b.settings;
  c.v("settings.gravity", s.gravity, t.gravity);
  c.d("settings.dt", s.dt, t.dt);
  c.d("settings.dt_safety", s.dt_safety, t.dt_safety);
  c.d("settings.thickness", s.thickness, t.thickness);
  c.i("settings.damping", static_cast<int>(s.damping), static_cast<int>(t.damping));
  c.d("settings.damping_value", s.damping_value, t.damping_value);
  c.i("settings.search", static_cast<int>(s.search), static_cast<int>(t.search));
  c.i("settings.domain", s.domain.has_value(), t.domain.has_value());
  if (s.domain && t.domain) {
    c.v("settings.domain.lo", s.domain->lo, t.domain->lo);
    c.v("settings.domain.hi", s.domain->hi, t.domain->hi);
  }
  c.i("settings.seed", static_cast<long long>(s.seed), static_cast<long long>(t.seed));
  c.d("settings.margin", s.margin, t.margin);
  c.i("settings.reorder_every", s.reorder_every, t.reorder_every);

  c.i("materials.size", static_cast<long long>(a.materials.size()),
      static_cast<long long>(b.materials.size()));
  for (std::size_t k = 0; k < a.materials.size() && k < b.materials.size(); ++k) {
    const Material &m = a.materials[k], &n = b.materials[k];
    const std::string w = "materials[" + std::to_string(k) + "].";
    c.s(w + "name", m.name, n.name);
    c.d(w + "density", m.density, n.density);
    c.d(w + "kn", m.kn, n.kn);
    c.d(w + "kt", m.kt, n.kt);
    c.d(w + "friction", m.friction, n.friction);
    c.d(w + "restitution", m.restitution, n.restitution);
    c.d(w + "rolling", m.rolling, n.rolling);
    c.d(w + "cohesion", m.cohesion, n.cohesion);
    c.d(w + "rolling_damping", m.rolling_damping, n.rolling_damping);
  }
  c.i("fluid", a.fluid.has_value(), b.fluid.has_value());
  if (a.fluid && b.fluid) {
    const FluidSpec &f = *a.fluid, &g = *b.fluid;
    c.d("fluid.level", f.level, g.level);
    c.d("fluid.density", f.density, g.density);
    c.d("fluid.viscosity", f.viscosity, g.viscosity);
    c.v("fluid.velocity", f.velocity, g.velocity);
    c.i("fluid.drag", static_cast<int>(f.drag), static_cast<int>(g.drag));
    c.d("fluid.cd", f.cd, g.cd);
    c.d("fluid.linear", f.linear, g.linear);
  }
  const ProbeSpecs &pa = a.probes, &pb = b.probes;
  c.i("probes.stations.size", static_cast<long long>(pa.stations.size()),
      static_cast<long long>(pb.stations.size()));
  for (std::size_t k = 0; k < pa.stations.size() && k < pb.stations.size(); ++k) {
    const std::string w = "probes.stations[" + std::to_string(k) + "].";
    c.s(w + "name", pa.stations[k].name, pb.stations[k].name);
    c.v(w + "from", pa.stations[k].from, pb.stations[k].from);
    c.v(w + "to", pa.stations[k].to, pb.stations[k].to);
    c.d(w + "width", pa.stations[k].width, pb.stations[k].width);
    c.d(w + "layer", pa.stations[k].layer, pb.stations[k].layer);
  }
  c.i("probes.tracked.size", static_cast<long long>(pa.tracked.size()),
      static_cast<long long>(pb.tracked.size()));
  for (std::size_t k = 0; k < pa.tracked.size() && k < pb.tracked.size(); ++k)
    c.i("probes.tracked[" + std::to_string(k) + "]", pa.tracked[k], pb.tracked[k]);
  c.i("probes.front", pa.front, pb.front);
  if (pa.front && pb.front) {
    c.v("probes.front.origin", pa.front_spec.origin, pb.front_spec.origin);
    c.v("probes.front.direction", pa.front_spec.direction, pb.front_spec.direction);
    c.d("probes.front.percentile", pa.front_spec.percentile, pb.front_spec.percentile);
    c.d("probes.front.bin", pa.front_spec.bin, pb.front_spec.bin);
    c.d("probes.front.gap", pa.front_spec.gap, pb.front_spec.gap);
  }
  c.i("probes.segregation", pa.segregation, pb.segregation);
  if (pa.segregation && pb.segregation) {
    c.d("probes.segregation.split", pa.segregation_spec.split, pb.segregation_spec.split);
    c.i("probes.segregation.bands", pa.segregation_spec.bands, pb.segregation_spec.bands);
  }
  c.i("probes.every", pa.every, pb.every);

  c.i("blocks.size", static_cast<long long>(a.blocks.size()),
      static_cast<long long>(b.blocks.size()));
  for (std::size_t k = 0; k < a.blocks.size() && k < b.blocks.size() && c.diff.empty(); ++k) {
    const BlockSpec &p = a.blocks[k], &q = b.blocks[k];
    const std::string w = "blocks[" + std::to_string(k) + "].";
    c.i(w + "kind", static_cast<int>(p.kind), static_cast<int>(q.kind));
    c.v(w + "position", p.position, q.position);
    c.d(w + "radius", p.radius, q.radius);
    c.pts(w + "vertices", p.vertices, q.vertices);
    c.i(w + "material", p.material, q.material);
    c.d(w + "density", p.density, q.density);
    c.v(w + "velocity", p.velocity, q.velocity);
    c.d(w + "spin", p.spin, q.spin);
    c.d(w + "angle", p.angle, q.angle);
  }

  c.i("walls.size", static_cast<long long>(a.walls.size()), static_cast<long long>(b.walls.size()));
  for (std::size_t k = 0; k < a.walls.size() && k < b.walls.size() && c.diff.empty(); ++k) {
    const WallSpec &p = a.walls[k], &q = b.walls[k];
    const std::string w = "walls[" + std::to_string(k) + "].";
    c.i(w + "kind", static_cast<int>(p.kind), static_cast<int>(q.kind));
    c.pts(w + "points", p.points, q.points);
    c.i(w + "closed", p.closed, q.closed);
    if (p.kind == WallKind::Arc) {
      c.v(w + "center", p.center, q.center);
      c.d(w + "radius", p.radius, q.radius);
      c.d(w + "from", p.from_deg, q.from_deg);
      c.d(w + "to", p.to_deg, q.to_deg);
    }
    if (p.kind == WallKind::Spline) {
      c.i(w + "boundary.natural", p.boundary.natural, q.boundary.natural);
      if (!p.boundary.natural) {
        c.d(w + "boundary.start_angle", p.boundary.start_angle_deg, q.boundary.start_angle_deg);
        c.d(w + "boundary.end_angle", p.boundary.end_angle_deg, q.boundary.end_angle_deg);
      }
      c.d(w + "max_curvature", p.max_curvature, q.max_curvature);
    }
    c.i(w + "material", p.material, q.material);
    c.v(w + "velocity", p.velocity, q.velocity);
    c.d(w + "remove_at", p.remove_at, q.remove_at);
  }
  return c.diff;
}

}  // namespace dem
