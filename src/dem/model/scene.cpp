// Scene assembly and validation: every check that can be made before simulating.
#include "model/scene.hpp"

#include <cmath>

#include "model/effects_check.hpp"

namespace dem {
namespace {
bool finite(Vec2 v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}
void require(bool ok, const std::string& what, const std::string& key) {
  if (!ok) throw SceneError(what, key);
}
}  // namespace

int Scene::add_material(Material m) {
  require(std::isfinite(m.density) && m.density > 0.0, "material density must be > 0", "density");
  require(std::isfinite(m.kn) && m.kn > 0.0, "material kn must be > 0", "kn");
  require(m.kt < 0.0 ? true : std::isfinite(m.kt) && m.kt > 0.0, "material kt must be > 0", "kt");
  require(std::isfinite(m.friction) && m.friction >= 0.0, "friction must be >= 0", "friction");
  require(std::isfinite(m.restitution) && m.restitution > 0.0 && m.restitution <= 1.0,
          "restitution must be in (0, 1]", "restitution");
  require(std::isfinite(m.rolling) && m.rolling >= 0.0, "rolling must be >= 0", "rolling");
  require(std::isfinite(m.cohesion) && m.cohesion >= 0.0, "cohesion must be >= 0", "cohesion");
  check_material_effects(m);
  if (m.name.empty()) m.name = "material" + std::to_string(materials.size() + 1);
  materials.push_back(std::move(m));
  return static_cast<int>(materials.size()) - 1;
}

int Scene::add_block(BlockSpec b) {
  require(std::isfinite(b.position.x), "block position must be finite", "x");
  require(std::isfinite(b.position.y), "block position must be finite", "y");
  require(finite(b.velocity), "block velocity must be finite", "velocity");
  require(std::isfinite(b.spin), "block spin must be finite", "spin");
  require(std::isfinite(b.angle), "block angle must be finite", "angle");
  if (b.kind == BlockKind::Disc)
    require(std::isfinite(b.radius) && b.radius > 0.0, "disc radius must be > 0", "radius");
  require(b.material >= 0 && b.material < static_cast<int>(materials.size()),
          "block material does not exist", "material");
  require(b.density < 0.0 || std::isfinite(b.density), "density must be finite", "density");
  blocks.push_back(std::move(b));
  return static_cast<int>(blocks.size()) - 1;
}

int Scene::add_wall(WallSpec w) {
  for (const Vec2& p : w.points) require(finite(p), "wall points must be finite", "points");
  require(w.material >= 0 && w.material < static_cast<int>(materials.size()),
          "wall material does not exist", "material");
  require(finite(w.velocity), "wall velocity must be finite", "velocity");
  switch (w.kind) {
    case WallKind::Segment:
      require(w.points.size() == 2, "a segment needs two points", "from");
      require(norm2(w.points[1] - w.points[0]) > 0.0, "segment has zero length", "to");
      break;
    case WallKind::Polyline:
    case WallKind::Spline: {
      const std::string key = "points";
      require(w.points.size() >= 2, "needs at least two points", key);
      for (size_t i = 1; i < w.points.size(); ++i)
        require(norm2(w.points[i] - w.points[i - 1]) > 0.0,
                "points " + std::to_string(i) + " and " + std::to_string(i + 1) + " coincide", key);
      if (w.kind == WallKind::Spline)
        require(std::isfinite(w.max_curvature) && w.max_curvature > 0.0,
                "max_curvature must be > 0", "max_curvature");
      break;
    }
    case WallKind::Arc:
      require(finite(w.center), "arc centre must be finite", "center");
      require(std::isfinite(w.radius) && w.radius > 0.0, "arc radius must be > 0", "radius");
      require(std::isfinite(w.from_deg) && std::isfinite(w.to_deg), "arc angles must be finite",
              "from");
      require(w.to_deg != w.from_deg, "arc has zero sweep", "to");
      break;
  }
  walls.push_back(std::move(w));
  return static_cast<int>(walls.size()) - 1;
}

void Scene::set_fluid(FluidSpec f) {
  check_fluid(settings, f);
  fluid = f;
}

int Scene::find_material(const std::string& name) const {
  for (size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == name) return static_cast<int>(i);
  return -1;
}

void Scene::validate() const {
  const Settings& s = settings;
  require(finite(s.gravity), "gravity must be finite", "gravity");
  require(std::isfinite(s.dt) && s.dt >= 0.0, "dt must be > 0", "dt");
  require(std::isfinite(s.dt_safety) && s.dt_safety > 0.0 && s.dt_safety <= 1.0,
          "dt_safety must be in (0, 1]", "dt_safety");
  require(std::isfinite(s.thickness) && s.thickness > 0.0, "thickness must be > 0", "thickness");
  require(std::isfinite(s.damping_value) && s.damping_value >= 0.0,
          "damping parameter must be >= 0", "damping");
  if (s.damping == DampingKind::Local)
    require(s.damping_value < 1.0, "local damping alpha must be < 1", "alpha");
  if (s.domain) {
    require(finite(s.domain->lo) && finite(s.domain->hi) && s.domain->hi.x > s.domain->lo.x &&
                s.domain->hi.y > s.domain->lo.y,
            "domain must be {x0, y0, x1, y1} with x1 > x0 and y1 > y0", "domain");
  }
  if (!blocks.empty() || !walls.empty())
    require(!materials.empty(), "the scene has blocks or walls but no material", "material");
  check_effects(*this);
}

std::string to_string(DampingKind k) {
  switch (k) {
    case DampingKind::None:
      return "none";
    case DampingKind::Local:
      return "local";
    case DampingKind::Viscous:
      return "viscous";
    case DampingKind::Adaptive:
      return "adaptive";
  }
  return "?";
}

std::string to_string(SearchMethod m) {
  switch (m) {
    case SearchMethod::Nbs:
      return "nbs";
    case SearchMethod::AllPairs:
      return "all_pairs";
    case SearchMethod::Grid:
      return "grid";
  }
  return "?";
}

}  // namespace dem
