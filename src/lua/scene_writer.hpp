// Writing a dem::Scene as a readable Lua scene script (the SCENE-API.md calls).
// Rationale: the workbench saves scenes in the same language users write them in, so a saved
// scene can be read, diffed, edited by hand and run by `sand-run`. Numbers are written in the
// shortest form that reads back to the same double (at most 17 significant digits), so
// write -> load -> write gives the same text and the loaded scene equals the written one field
// by field. No Qt here: sand-run and tests use it too.
#pragma once
#include <string>

#include "model/scene.hpp"

namespace sand::lua {

// The scene as a script that ends with `return scene`. `title` goes into the header comment.
std::string write_scene_lua(const dem::Scene& scene, const std::string& title = {});

// The shortest decimal text that reads back to exactly `v` ("0.1", "1e-05", "2650").
std::string lua_number(double v);

}  // namespace sand::lua
