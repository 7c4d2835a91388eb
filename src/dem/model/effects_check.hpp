// Checks of the optional effects (rolling resistance, cohesion, pore fluid): each value on its
// own, and the combinations that would be meaningless or that the engine does not model. Every
// error names both keys, so a script author sees what clashes with what.
#pragma once
#include "model/scene.hpp"

namespace dem {

void check_material_effects(const Material& m);
void check_fluid(const Settings& s, const FluidSpec& f);
// All of the above for a whole scene (Scene::validate calls it).
void check_effects(const Scene& sc);

}  // namespace dem
