// Effect checks: see effects_check.hpp. The rules, and why:
// - rolling_damping > 0 needs rolling > 0 (a dashpot on a spring that does not exist).
// - rolling and cohesion act on disc-disc and disc-wall contacts; the polygon contact law has
//   neither (a polygon resists rolling by its shape), so a material with them that only
//   polygons use (no disc, no wall) would act on nothing: refused when the scene is simulated.
//   (A material shared with discs or walls is fine: polygon contacts just ignore it.)
// - the fluid: its surface is the line y = level, so gravity must point along -y; the linear
//   (and combined) drag law is proportional to the viscosity, so it needs viscosity > 0.
#include "model/effects_check.hpp"

#include <cmath>
#include <vector>

namespace dem {

namespace {
void require(bool ok, const std::string& what, const std::string& key) {
  if (!ok) throw SceneError(what, key);
}
bool finite(Vec2 v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}
}  // namespace

const char* to_string(DragLaw d) {
  switch (d) {
    case DragLaw::Quadratic:
      return "quadratic";
    case DragLaw::Linear:
      return "linear";
    case DragLaw::Combined:
      return "combined";
  }
  return "?";
}

void check_material_effects(const Material& m) {
  require(std::isfinite(m.rolling_damping) && m.rolling_damping >= 0.0,
          "rolling_damping must be >= 0 (a fraction of critical damping)", "rolling_damping");
  require(m.rolling_damping == 0.0 || m.rolling > 0.0,
          "rolling_damping > 0 needs rolling > 0 (it damps the rolling spring)", "rolling_damping");
}

namespace {
// A material with rolling or cohesion that only polygons use: the coefficient would act on
// nothing (a wall or a disc of that material makes it meaningful: it mixes into their contacts).
void check_polygon_only(const Scene& sc) {
  const std::size_t n = sc.materials.size();
  std::vector<char> polygon(n, 0), other(n, 0);
  for (const BlockSpec& b : sc.blocks)
    if (b.material >= 0 && static_cast<std::size_t>(b.material) < n)
      (b.kind == BlockKind::Polygon ? polygon : other)[b.material] = 1;
  for (const WallSpec& w : sc.walls)
    if (w.material >= 0 && static_cast<std::size_t>(w.material) < n) other[w.material] = 1;
  for (std::size_t k = 0; k < n; ++k) {
    if (!polygon[k] || other[k]) continue;
    const Material& m = sc.materials[k];
    require(
        m.rolling == 0.0,
        "material '" + m.name +
            "' has rolling > 0 (key 'rolling') but only polygons use it "
            "(key 'material'): rolling resistance acts on disc contacts only, a polygon resists "
            "rolling by its shape",
        "rolling");
    require(m.cohesion == 0.0,
            "material '" + m.name +
                "' has cohesion > 0 (key 'cohesion') but only polygons use "
                "it (key 'material'): cohesion acts on disc contacts only",
            "cohesion");
  }
}
}  // namespace

void check_fluid(const Settings& s, const FluidSpec& f) {
  require(std::isfinite(f.level), "fluid level must be finite (m)", "level");
  require(std::isfinite(f.density) && f.density >= 0.0, "fluid density must be >= 0 (kg/m^3)",
          "density");
  require(std::isfinite(f.viscosity) && f.viscosity >= 0.0, "fluid viscosity must be >= 0 (Pa s)",
          "viscosity");
  require(finite(f.velocity), "fluid velocity must be finite", "velocity");
  require(std::isfinite(f.cd) && f.cd > 0.0, "drag coefficient cd must be > 0", "cd");
  require(std::isfinite(f.linear) && f.linear > 0.0, "linear drag coefficient must be > 0",
          "linear");
  if (f.density == 0.0) return;  // no fluid
  require(f.drag == DragLaw::Quadratic || f.viscosity > 0.0,
          std::string("drag = \"") + to_string(f.drag) +
              "\" is proportional to the viscosity: it needs viscosity > 0",
          "viscosity");
  require(s.gravity.x == 0.0,
          "the fluid's surface is the line y = level, so gravity must point along -y (key "
          "'gravity' of sand.scene has an x component)",
          "level");
}

void check_effects(const Scene& sc) {
  for (const Material& m : sc.materials) check_material_effects(m);
  check_polygon_only(sc);
  if (sc.fluid) check_fluid(sc.settings, *sc.fluid);
}

}  // namespace dem
