// The simulation type (sim:run, sim:blocks, ...), sand.read_checkpoint and sand.clock.
// Rationale: sim:run hands the steps to the engine with a C++ callback (ScriptOptions::after_step
// for sand-run's outputs and caps, the cancel flag); the Lua VM does not run meanwhile, so the
// instruction budget only counts the script itself. An instability comes back as a Lua error
// whose message starts with "unstable:", recorded so that, if the script does not catch it,
// the runner can report it as such (ScriptError::unstable, sand-run exit status 3).
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "args.hpp"
#include "bindings.hpp"
#include "context.hpp"
#include "errors.hpp"
#include "sandbox.hpp"

namespace sand::lua::detail {

namespace {

namespace fs = std::filesystem;

// A checkpoint path from a script: relative, without "..", inside `base` ("" = current folder).
std::string confined(const std::string& rel, const std::string& base, const char* what) {
  const fs::path p(rel);
  if (rel.empty() || p.is_absolute() || p.has_root_name() || p.has_root_directory())
    throw LuaError(std::string(what) +
                   ": the path must be relative (inside the script's folder or --out), not '" +
                   rel + "'");
  for (const fs::path& part : p)
    if (part == "..")
      throw LuaError(std::string(what) + ": the path may not contain '..' ('" + rel + "')");
  return base.empty() ? rel : (fs::path(base) / p).string();
}

std::string path_arg(lua_State* L, int idx, const char* what) {
  if (lua_type(L, idx) != LUA_TSTRING)
    throw LuaError(std::string(what) + " expects a path (a string)");
  std::size_t n = 0;
  const char* s = lua_tolstring(L, idx, &n);
  return std::string(s, n);
}

int sim_run(lua_State* L) {
  SimBox& box = check_sim(L, 1, "sim:run");
  const TableArgs a(L, 2, "sim:run", {"time", "steps"});
  dem::Simulation& sim = *box.sim;
  std::uint64_t n = 0;
  if (a.has("time") == a.has("steps"))
    throw LuaError("sim:run takes one of {time = seconds} or {steps = count}");
  if (a.has("steps")) {
    const long long s = a.integer("steps");
    if (s < 0) a.bad("steps", "must be >= 0");
    n = static_cast<std::uint64_t>(s);
  } else {
    const double t = a.number("time");
    if (!(t >= 0.0) || !std::isfinite(t)) a.bad("time", "must be a time >= 0 (s)");
    const double steps = std::ceil(t / sim.dt() * (1.0 - 1e-12));
    if (steps > 1e18) a.bad("time", "is too many steps of dt = " + std::to_string(sim.dt()) + " s");
    n = static_cast<std::uint64_t>(steps);
  }
  Context& c = context(L);
  std::string cancelled;
  {
    const Where w = where(L);
    cancelled = (w.line > 0 ? w.file + ":" + std::to_string(w.line) + ": " : std::string()) +
                "script cancelled";
  }
  c.ran = true;
  c.last_run = box.sim;
  bool stop = false;
  if (c.opt.steps_left) {
    const std::uint64_t left = c.opt.steps_left(sim);
    if (n > left) n = left, stop = true;
  }
  std::string unstable;
  // What the callback reads: the cancel flag, and after_step as it says (looks_at).
  std::function<bool(std::uint64_t)> looks = [](std::uint64_t) { return false; };
  if (c.opt.after_step) looks = c.opt.looks_at;  // unset: every step
  try {
    sim.run(
        n,
        [&]() {
          if (c.opt.cancel && c.opt.cancel->load(std::memory_order_relaxed)) {
            set_fatal(c, Fatal::Cancel, cancelled.c_str());
            return false;
          }
          if (c.opt.after_step && !c.opt.after_step(sim)) {
            stop = true;
            return false;
          }
          return true;
        },
        looks);
  } catch (const dem::UnstableError& e) {
    unstable = e.what();
  }
  if (!unstable.empty()) {
    const Where w = where(L);
    c.unstable_msg = unstable, c.unstable_sim = box.sim, c.unstable_file = w.file,
    c.unstable_line = w.line;
    throw LuaError(unstable, false);
  }
  if (stop) {
    c.stop_sim = box.sim;
    set_fatal(c, Fatal::Cap, "stopped at the cap");
  }
  if (c.fatal != Fatal::None) throw LuaError(c.fatal_msg, false);
  return 0;
}

void push_block(lua_State* L, const dem::BlockArrays& B, std::size_t k) {
  lua_createtable(L, 0, 10);
  auto num = [&](const char* name, double v) {
    lua_pushnumber(L, v);
    lua_setfield(L, -2, name);
  };
  lua_pushinteger(L, B.id[k]);
  lua_setfield(L, -2, "id");
  lua_pushstring(L,
                 B.kind[k] == static_cast<std::uint8_t>(dem::BlockKind::Disc) ? "disc" : "polygon");
  lua_setfield(L, -2, "kind");
  num("x", B.x[k]), num("y", B.y[k]), num("vx", B.vx[k]), num("vy", B.vy[k]);
  num("angle", B.angle[k]), num("spin", B.spin[k]), num("mass", B.mass[k]),
      num("radius", B.radius[k]);
}

int sim_blocks(lua_State* L) {
  const dem::BlockArrays& B = check_sim(L, 1, "sim:blocks").sim->blocks();
  lua_createtable(L, static_cast<int>(B.size()), 0);
  for (std::size_t k = 0; k < B.size(); ++k) {
    push_block(L, B, k);
    lua_rawseti(L, -2, static_cast<lua_Integer>(k + 1));
  }
  return 1;
}

int sim_block(lua_State* L) {
  const dem::Simulation& sim = *check_sim(L, 1, "sim:block").sim;
  long long id = 0;
  if (!to_integer(L, 2, id)) throw LuaError("sim:block expects a block id (an integer)");
  const int k = id < 0 || id > 0x7fffffff ? -1 : sim.index_of(static_cast<int>(id));
  if (k < 0)
    lua_pushnil(L);  // removed (or never existed)
  else
    push_block(L, sim.blocks(), static_cast<std::size_t>(k));
  return 1;
}

int id_arg(lua_State* L, const char* what) {
  long long id = 0;
  if (!to_integer(L, 2, id) || id < 0 || id > 0x7fffffff)
    throw LuaError(std::string(what) + " expects an id (an integer >= 0)");
  return static_cast<int>(id);
}

int sim_remove_wall(lua_State* L) {
  check_sim(L, 1, "sim:remove_wall").sim->remove_wall(id_arg(L, "sim:remove_wall"));
  return 0;
}

int sim_remove_block(lua_State* L) {
  check_sim(L, 1, "sim:remove_block").sim->remove_block(id_arg(L, "sim:remove_block"));
  return 0;
}

int sim_energy(lua_State* L) {
  const dem::Energy e = check_sim(L, 1, "sim:energy").sim->energy();
  lua_createtable(L, 0, 7);
  const std::pair<const char*, double> fields[] = {
      {"kinetic", e.kinetic},       {"potential", e.potential},         {"strain", e.strain},
      {"dissipated", e.dissipated}, {"boundary_work", e.boundary_work}, {"removed", e.removed},
      {"total", e.total()}};
  for (const auto& [name, v] : fields) {
    lua_pushnumber(L, v);
    lua_setfield(L, -2, name);
  }
  return 1;
}

int sim_contacts(lua_State* L) {
  SimBox& box = check_sim(L, 1, "sim:contacts");
  box.contacts = box.sim->contacts();
  lua_createtable(L, static_cast<int>(box.contacts.size()), 0);
  for (std::size_t k = 0; k < box.contacts.size(); ++k) {
    const dem::ContactInfo& c = box.contacts[k];
    lua_createtable(L, 0, 9);
    lua_pushinteger(L, c.a), lua_setfield(L, -2, "a");
    lua_pushinteger(L, c.b), lua_setfield(L, -2, "b");
    lua_pushboolean(L, c.wall), lua_setfield(L, -2, "wall");
    const std::pair<const char*, double> fields[] = {{"x", c.x},   {"y", c.y},   {"fn", c.fn},
                                                     {"ft", c.ft}, {"nx", c.nx}, {"ny", c.ny}};
    for (const auto& [name, v] : fields) lua_pushnumber(L, v), lua_setfield(L, -2, name);
    lua_rawseti(L, -2, static_cast<lua_Integer>(k + 1));
  }
  return 1;
}

int sim_effects(lua_State* L) {
  SimBox& box = check_sim(L, 1, "sim:effects");
  box.names = box.sim->effects();
  lua_createtable(L, static_cast<int>(box.names.size()), 0);
  for (std::size_t k = 0; k < box.names.size(); ++k) {
    lua_pushstring(L, box.names[k].c_str());
    lua_rawseti(L, -2, static_cast<lua_Integer>(k + 1));
  }
  return 1;
}

int sim_write_checkpoint(lua_State* L) {
  const SimBox& box = check_sim(L, 1, "sim:write_checkpoint");
  const Context& c = context(L);
  const std::string base = c.opt.out_dir.empty() ? c.script_dir : c.opt.out_dir;
  const std::string path =
      confined(path_arg(L, 2, "sim:write_checkpoint"), base, "sim:write_checkpoint");
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) fs::create_directories(parent);
  box.sim->write_checkpoint(path);
  return 0;
}

int read_checkpoint(lua_State* L) {
  const Context& c = context(L);
  const std::string rel = path_arg(L, 1, "sand.read_checkpoint");
  // Looked for in --out first (where the script wrote it), then beside the script.
  std::string path = confined(rel, c.script_dir, "sand.read_checkpoint");
  if (!c.opt.out_dir.empty()) {
    const std::string in_out = confined(rel, c.opt.out_dir, "sand.read_checkpoint");
    std::error_code ec;
    if (fs::exists(in_out, ec)) path = in_out;
  }
  SimBox* box = push_sim_box(L);  // [..., sim]
  box->sim = std::make_shared<dem::Simulation>(dem::Simulation::read_checkpoint(path));
  adopt_simulation(L, box->sim);
  return 1;
}

int clock(lua_State* L) {
  const auto t = std::chrono::steady_clock::now().time_since_epoch();
  lua_pushnumber(L, std::chrono::duration<double>(t).count());
  return 1;
}

// Read-only fields, then methods; anything else is an error.
int sim_index(lua_State* L) {  // [sim, key]
  const dem::Simulation& sim = *check_sim(L, 1, "sim").sim;
  lua_pushvalue(L, 2);
  if (lua_rawget(L, lua_upvalueindex(1)) != LUA_TNIL) return 1;  // a method
  if (lua_type(L, 2) != LUA_TSTRING) throw LuaError("a simulation has no such field");
  const std::string k = lua_tostring(L, 2);
  if (k == "time")
    lua_pushnumber(L, sim.time());
  else if (k == "steps")
    lua_pushinteger(L, static_cast<lua_Integer>(sim.steps()));
  else if (k == "dt")
    lua_pushnumber(L, sim.dt());
  else if (k == "critical_dt")
    lua_pushnumber(L, sim.critical_dt());
  else if (k == "margin")
    lua_pushnumber(L, sim.margin());
  else if (k == "block_count")
    lua_pushinteger(L, static_cast<lua_Integer>(sim.blocks().size()));
  else if (k == "contact_count")
    lua_pushinteger(L, sim.contact_count());
  else if (k == "max_overlap_ratio")
    lua_pushnumber(L, sim.max_overlap_ratio());
  else
    throw LuaError("a simulation has no field or method '" + k + "'");
  return 1;
}

int sim_newindex(lua_State* L) {
  const std::string k = lua_type(L, 2) == LUA_TSTRING ? lua_tostring(L, 2) : "?";
  throw LuaError("sim." + k + " is read-only");
}

int sim_tostring(lua_State* L) {
  const SimBox* b = test_sim(L, 1);
  if (!b || !b->sim) {
    lua_pushliteral(L, "simulation (empty)");
    return 1;
  }
  lua_pushfstring(L, "simulation (%I blocks, step %I, t = %f s)",
                  static_cast<lua_Integer>(b->sim->blocks().size()),
                  static_cast<lua_Integer>(b->sim->steps()),
                  static_cast<lua_Number>(b->sim->time()));
  return 1;
}

}  // namespace

void register_sim(lua_State* L, int module) {
  static const luaL_Reg methods[] = {{"run", guarded<sim_run>},
                                     {"blocks", guarded<sim_blocks>},
                                     {"block", guarded<sim_block>},
                                     {"remove_wall", guarded<sim_remove_wall>},
                                     {"remove_block", guarded<sim_remove_block>},
                                     {"energy", guarded<sim_energy>},
                                     {"contacts", guarded<sim_contacts>},
                                     {"effects", guarded<sim_effects>},
                                     {"write_checkpoint", guarded<sim_write_checkpoint>},
                                     {nullptr, nullptr}};
  make_type(L, kSimMeta, methods, guarded<sim_index>, guarded<sim_newindex>, sim_tostring, false);
  lua_pushcfunction(L, guarded<read_checkpoint>);
  lua_setfield(L, module, "read_checkpoint");
  lua_pushcfunction(L, clock);
  lua_setfield(L, module, "clock");
}

}  // namespace sand::lua::detail
