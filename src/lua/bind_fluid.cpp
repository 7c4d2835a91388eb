// scene:fluid{...}: the pore fluid (dem/model/fluid_spec.hpp, dem/effects/fluid.hpp).
// Keys: level (m, required), density (kg/m^3, default 1000; 0: no fluid), viscosity (Pa s,
// default 1e-3), velocity ({vx, vy}, default {0, 0}), drag ("quadratic" | "linear" |
// "combined", default "quadratic"), cd (quadratic drag coefficient, default 1.2), linear (the
// linear law's k, default 4 pi). A second call replaces the fluid.
#include <cmath>

#include "args.hpp"
#include "bindings.hpp"
#include "context.hpp"
#include "errors.hpp"

namespace sand::lua::detail {

int scene_fluid(lua_State* L) {
  SceneBox& sb = check_scene(L, 1, "scene:fluid");
  const TableArgs a(L, 2, "scene:fluid",
                    {"level", "density", "viscosity", "velocity", "drag", "cd", "linear"});
  dem::FluidSpec f;
  f.level = a.number("level");
  f.density = a.number("density", f.density);
  f.viscosity = a.number("viscosity", f.viscosity);
  f.velocity = a.vec2("velocity", {});
  const std::string drag = a.string("drag", "quadratic");
  if (drag == "quadratic")
    f.drag = dem::DragLaw::Quadratic;
  else if (drag == "linear")
    f.drag = dem::DragLaw::Linear;
  else if (drag == "combined")
    f.drag = dem::DragLaw::Combined;
  else
    a.bad("drag", "must be \"quadratic\", \"linear\" or \"combined\", not \"" + drag + "\"");
  if (a.has("cd") && f.drag == dem::DragLaw::Linear)
    a.bad("cd", "is the quadratic law's coefficient; it does not apply to drag = \"linear\"");
  if (a.has("linear") && f.drag == dem::DragLaw::Quadratic)
    a.bad("linear", "is the linear law's coefficient; it does not apply to drag = \"quadratic\"");
  f.cd = a.number("cd", f.cd);
  f.linear = a.number("linear", f.linear);
  f.source_line = where(L).line;
  sb.scene->set_fluid(f);  // validates (a SceneError comes back with this line)
  return 0;
}

}  // namespace sand::lua::detail
