// Internal to sand_lua: the types the `sand` module exposes, one register_<type> each.
// Rationale: a scene and a simulation are full userdata holding a shared_ptr, so a script may
// keep them as long as it likes and the runner can hand them on after the state is closed.
// Their metatables are locked (__metatable) and unknown fields are errors, never nil.
// Boxes are pushed *before* the C++ object is built (an empty shared_ptr is safe to collect),
// so a Lua error while pushing can never leak it.
#pragma once
#include <lua.hpp>
#include <memory>
#include <string>
#include <vector>

#include "model/scene.hpp"
#include "probe/probe_set.hpp"
#include "simulation.hpp"

namespace sand::lua::detail {

struct SceneBox {
  std::shared_ptr<dem::Scene> scene;
  double duration = 0.0;  // s, default run time for sand-run (0: none)
  std::string file;       // where sand.scene was called
  int line = 0;
};

struct SimBox {
  std::shared_ptr<dem::Simulation> sim;
  // Scratch kept in the box, not on the C++ stack, while results are pushed (errors.hpp).
  std::vector<dem::ContactInfo> contacts;
  std::vector<std::string> names;
  std::vector<dem::DepositBin> deposit;  // sim:probe scratch (bind_probes.cpp)
  dem::StationSample station;
  dem::SegregationSample segregation;
};

void register_scene(lua_State* L, int module);     // sand.scene and the scene type
void register_generate(lua_State* L, int module);  // sand.generate
void register_sim(lua_State* L, int module);       // the simulation type, read_checkpoint, clock
int scene_fluid(lua_State* L);                     // scene:fluid{...} (bind_fluid.cpp)
void register_output(lua_State* L, int module);    // sand.write_csv, sand.plot
void register_probes(lua_State* L);  // scene:station/track/front, sim:probe (after the two above)

SceneBox* push_scene_box(lua_State* L);  // [..., scene] with an empty box
SimBox* push_sim_box(lua_State* L);      // [..., sim] with an empty box
// The box at idx, or a LuaError saying what `where` expected.
SceneBox& check_scene(lua_State* L, int idx, const char* where);
SimBox& check_sim(lua_State* L, int idx, const char* where);
SceneBox* test_scene(lua_State* L, int idx);
SimBox* test_sim(lua_State* L, int idx);

// A simulation built by the script: starts it off (threads, the on_simulation callback).
void adopt_simulation(lua_State* L, const std::shared_ptr<dem::Simulation>& sim);

// Creates the locked metatable `meta`: __index is index (with the methods table as upvalue).
void make_type(lua_State* L, const char* meta, const luaL_Reg* methods, lua_CFunction index,
               lua_CFunction newindex, lua_CFunction tostring, bool scene);

// Seeds math.random (the original randomseed kept in the registry).
void seed_math_random(lua_State* L, long long seed);

}  // namespace sand::lua::detail
