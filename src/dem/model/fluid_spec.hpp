// FluidSpec: the pore fluid a scene may call for (scene:fluid{...}; effects/fluid.hpp runs it).
// Rationale: plain data, like the rest of the scene. The fluid fills y < level (a free surface
// at y = level, gravity along -y), has a density and a viscosity, and moves with a prescribed
// uniform velocity. It is one-way coupled: it pushes the blocks (buoyancy and drag) and the
// blocks do not move it. density = 0 means no fluid (the effect is off, as rolling = 0 is).
#pragma once
#include <cstdint>

#include "geometry/vec2.hpp"

namespace dem {

enum class DragLaw : std::uint8_t {
  Quadratic = 0,  // F = 1/2 rho Cd D L |u| u (a cylinder at moderate to high Reynolds number)
  Linear = 1,     // F = k mu L u (a creeping-flow law, coefficient k)
  Combined = 2,   // the sum of the two
};

struct FluidSpec {
  double level = 0.0;       // m, free surface: the fluid fills y < level
  double density = 1000.0;  // kg/m^3 (0: no fluid)
  double viscosity = 1e-3;  // Pa s, dynamic viscosity
  Vec2 velocity;            // m/s, the fluid's (uniform) velocity
  DragLaw drag = DragLaw::Quadratic;
  double cd = 1.2;                     // drag coefficient of the quadratic law (circular cylinder)
  double linear = 12.566370614359172;  // k of the linear law (4 pi, Lamb's cylinder factor)
  int source_line = 0;                 // script line of scene:fluid (for error messages)
};

const char* to_string(DragLaw d);

}  // namespace dem
