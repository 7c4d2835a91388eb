// Effect checks: see effects_check.hpp. The rules, and why:
// - rolling_damping > 0 needs rolling > 0 (a dashpot on a spring that does not exist).
// - rolling and cohesion act on disc-disc and disc-wall contacts; the polygon contact law has
//   neither (a polygon resists rolling by its shape), so a polygon whose material asks for
//   them is refused rather than silently ignored.
// - the fluid: its surface is the line y = level, so gravity must point along -y; the linear
//   (and combined) drag law is proportional to the viscosity, so it needs viscosity > 0.
#include "model/effects_check.hpp"

#include <cmath>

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

void check_block_effects(const Scene& sc, const BlockSpec& b) {
  if (b.kind != BlockKind::Polygon || b.material < 0 ||
      b.material >= static_cast<int>(sc.materials.size()))
    return;
  const Material& m = sc.materials[b.material];
  require(m.rolling == 0.0,
          "material '" + m.name +
              "' has rolling > 0 (key 'rolling'), but rolling resistance acts "
              "on discs only: a polygon resists rolling by its shape",
          "material");
  require(m.cohesion == 0.0,
          "material '" + m.name +
              "' has cohesion > 0 (key 'cohesion'), but cohesion acts on "
              "discs only, not on polygons",
          "material");
}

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
  for (const BlockSpec& b : sc.blocks) check_block_effects(sc, b);
  if (sc.fluid) check_fluid(sc.settings, *sc.fluid);
}

}  // namespace dem
