// sand.scene{...} and the scene type: materials, walls, blocks, simulate() (SCENE-API.md).
// Rationale: each call reads its table strictly (args.hpp), fills a dem spec, and lets the
// engine validate it (Scene::add_*), so the rules live in one place; a dem::SceneError comes
// back as "FILE:LINE: what (key 'k')" at the line of the call.
#include <cmath>
#include <cstring>

#include "args.hpp"
#include "bindings.hpp"
#include "context.hpp"
#include "errors.hpp"
#include "model/polygon_spec.hpp"

namespace sand::lua::detail {

namespace {

constexpr double kDefaultLocalAlpha = 0.7;     // Cundall's (and PFC's) usual local damping
constexpr double kDefaultAdaptiveRatio = 0.5;  // damping power / |dE_k/dt| held by the servo

int call_line(lua_State* L) {
  return where(L).line;
}

// A material given as the id scene:material returned, or by name; absent: the first one.
int material_of(lua_State* L, const TableArgs& a, const dem::Scene& sc) {
  const int n = static_cast<int>(sc.materials.size());
  if (!a.has("material")) {
    if (n == 0)
      throw LuaError(std::string(a.where()) +
                     ": the scene has no material yet (call scene:material{...} first)");
    return 0;
  }
  const int i = a.index("material");
  long long id = 0;
  if (to_integer(L, i, id)) {
    if (id < 0 || id >= n)
      a.bad("material", "no material with id " + std::to_string(id) + " (the scene has " +
                            std::to_string(n) + ")");
    return static_cast<int>(id);
  }
  if (lua_type(L, i) == LUA_TSTRING) {
    const int k = sc.find_material(lua_tostring(L, i));
    if (k < 0) a.bad("material", "no material named '" + std::string(lua_tostring(L, i)) + "'");
    return k;
  }
  a.wrong("material", "a material (the id scene:material returned, or its name)");
}

void parse_damping(lua_State* L, const TableArgs& a, dem::Settings& s) {
  const int i = a.index("damping");
  std::string kind;
  bool table = false;
  if (lua_type(L, i) == LUA_TSTRING)
    kind = lua_tostring(L, i);
  else if (lua_type(L, i) == LUA_TTABLE)
    table = true;
  else
    a.wrong("damping", "a table {kind = ...} (or a kind name)");
  const TableArgs d(L, table ? i : 0, "damping", {"kind", "alpha", "c", "ratio"}, !table);
  if (table) kind = d.string("kind");
  auto only = [&](const char* allowed) {
    for (const char* k : {"alpha", "c", "ratio"})
      if (d.has(k) && std::strcmp(k, allowed) != 0)
        throw LuaError("key '" + std::string(k) + "' in damping does not apply to kind '" + kind +
                       "'");
  };
  if (kind == "none") {
    only("");
    s.damping = dem::DampingKind::None;
  } else if (kind == "local") {
    only("alpha");
    s.damping = dem::DampingKind::Local, s.damping_value = d.number("alpha", kDefaultLocalAlpha);
  } else if (kind == "viscous") {
    only("c");
    s.damping = dem::DampingKind::Viscous, s.damping_value = d.number("c");
  } else if (kind == "adaptive") {
    only("ratio");
    s.damping = dem::DampingKind::Adaptive,
    s.damping_value = d.number("ratio", kDefaultAdaptiveRatio);
  } else {
    throw LuaError(
        "key 'kind' in damping must be \"none\", \"local\", \"viscous\" or \"adaptive\", not \"" +
        kind + "\"");
  }
}

int scene_new(lua_State* L) {
  const TableArgs a(L, 1, "sand.scene",
                    {"gravity", "dt", "dt_safety", "thickness", "damping", "search", "domain",
                     "seed", "margin", "duration", "reorder_every"},
                    true);
  dem::Settings s;
  s.gravity = a.vec2("gravity", s.gravity);
  if (a.has("dt") && !(a.number("dt") > 0.0))
    a.bad("dt", "must be > 0 (leave it out for an automatic step)");
  s.dt = a.number("dt", 0.0);
  s.dt_safety = a.number("dt_safety", s.dt_safety);
  s.thickness = a.number("thickness", s.thickness);
  if (a.has("damping")) parse_damping(L, a, s);
  const std::string search = a.string("search", "nbs");
  if (search == "nbs")
    s.search = dem::SearchMethod::Nbs;
  else if (search == "all_pairs")
    s.search = dem::SearchMethod::AllPairs;
  else if (search == "grid")
    s.search = dem::SearchMethod::Grid;
  else
    a.bad("search", "must be \"nbs\", \"all_pairs\" or \"grid\", not \"" + search + "\"");
  if (a.has("domain")) {
    const std::vector<double> d = a.numbers("domain", 4);
    s.domain = dem::Box{{d[0], d[1]}, {d[2], d[3]}};
  }
  const long long seed = a.integer("seed", 0);
  if (seed < 0) a.bad("seed", "must be >= 0");
  s.seed = static_cast<std::uint64_t>(seed);
  if (a.has("margin") && !(a.number("margin") > 0.0)) a.bad("margin", "must be > 0");
  s.margin = a.number("margin", s.margin);
  const long long reorder = a.integer("reorder_every", 0);
  if (reorder < 0 || reorder > 1'000'000'000) a.bad("reorder_every", "must be >= 0");
  s.reorder_every = static_cast<int>(reorder);
  const double duration = a.number("duration", 0.0);
  if (!(duration >= 0.0) || !std::isfinite(duration)) a.bad("duration", "must be >= 0 (seconds)");
  {
    dem::Scene check;
    check.settings = s;
    check.validate();  // settings errors point at this call, not at simulate()
  }
  SceneBox* box = push_scene_box(L);  // [..., scene]
  box->scene = std::make_shared<dem::Scene>();
  box->scene->settings = s;
  box->duration = duration;
  {
    const Where w = where(L);
    box->file = w.file, box->line = w.line;
  }
  seed_math_random(L, seed);
  return 1;
}

int scene_material(lua_State* L) {
  SceneBox& sb = check_scene(L, 1, "scene:material");
  const TableArgs a(L, 2, "scene:material",
                    {"name", "density", "kn", "kt", "friction", "restitution", "rolling",
                     "cohesion", "rolling_damping"});
  dem::Material m;
  m.name = a.string("name", "");
  if (!m.name.empty() && sb.scene->find_material(m.name) >= 0)
    a.bad("name", "a material named '" + m.name + "' exists already");
  m.density = a.number("density");
  m.kn = a.number("kn");
  m.kt = a.number("kt", -1.0);
  if (a.has("kt") && !(m.kt > 0.0)) a.bad("kt", "must be > 0");
  m.friction = a.number("friction", m.friction);
  m.restitution = a.number("restitution", m.restitution);
  m.rolling = a.number("rolling", m.rolling);
  m.cohesion = a.number("cohesion", m.cohesion);
  m.rolling_damping = a.number("rolling_damping", m.rolling_damping);
  const int id = sb.scene->add_material(std::move(m));
  lua_pushinteger(L, id);
  return 1;
}

// Keys every wall call accepts, and the wall ready to be filled in.
#define SAND_WALL_KEYS "material", "velocity", "remove_at"
dem::WallSpec wall_common(lua_State* L, const TableArgs& a, const dem::Scene& sc,
                          dem::WallKind kind) {
  dem::WallSpec w;
  w.kind = kind;
  w.material = material_of(L, a, sc);
  w.velocity = a.vec2("velocity", {});
  w.remove_at = a.number("remove_at", w.remove_at);
  if (a.has("remove_at") && !(w.remove_at >= 0.0)) a.bad("remove_at", "must be a time >= 0 (s)");
  w.source_line = call_line(L);
  return w;
}

int add_wall(lua_State* L, dem::Scene& sc, dem::WallSpec w) {
  const int id = sc.add_wall(std::move(w));
  lua_pushinteger(L, id);
  return 1;
}

int scene_segment(lua_State* L) {
  SceneBox& sb = check_scene(L, 1, "scene:segment");
  const TableArgs a(L, 2, "scene:segment", {"from", "to", SAND_WALL_KEYS});
  dem::WallSpec w = wall_common(L, a, *sb.scene, dem::WallKind::Segment);
  w.points = {a.vec2("from"), a.vec2("to")};
  return add_wall(L, *sb.scene, std::move(w));
}

int scene_polyline(lua_State* L) {
  SceneBox& sb = check_scene(L, 1, "scene:polyline");
  const TableArgs a(L, 2, "scene:polyline", {"points", "closed", SAND_WALL_KEYS});
  dem::WallSpec w = wall_common(L, a, *sb.scene, dem::WallKind::Polyline);
  w.points = a.points("points");
  w.closed = a.boolean("closed", false);
  if (w.closed && w.points.size() < 3) a.bad("points", "a closed polyline needs at least 3 points");
  return add_wall(L, *sb.scene, std::move(w));
}

int scene_arc(lua_State* L) {
  SceneBox& sb = check_scene(L, 1, "scene:arc");
  const TableArgs a(L, 2, "scene:arc", {"center", "radius", "from", "to", SAND_WALL_KEYS});
  dem::WallSpec w = wall_common(L, a, *sb.scene, dem::WallKind::Arc);
  w.center = a.vec2("center");
  w.radius = a.number("radius");
  w.from_deg = a.number("from");
  w.to_deg = a.number("to");
  return add_wall(L, *sb.scene, std::move(w));
}

int scene_spline(lua_State* L) {
  SceneBox& sb = check_scene(L, 1, "scene:spline");
  const TableArgs a(L, 2, "scene:spline", {"points", "boundary", "max_curvature", SAND_WALL_KEYS});
  dem::WallSpec w = wall_common(L, a, *sb.scene, dem::WallKind::Spline);
  w.points = a.points("points");
  w.max_curvature = a.number("max_curvature", w.max_curvature);
  if (a.has("boundary")) {
    const int i = a.index("boundary");
    if (lua_type(L, i) == LUA_TSTRING) {
      if (std::strcmp(lua_tostring(L, i), "natural") != 0)
        a.bad("boundary", "must be \"natural\" or {start_angle = deg, end_angle = deg}");
    } else if (lua_type(L, i) == LUA_TTABLE) {
      const TableArgs b(L, i, "boundary", {"start_angle", "end_angle"});
      w.boundary.natural = false;
      w.boundary.start_angle_deg = b.number("start_angle");
      w.boundary.end_angle_deg = b.number("end_angle");
    } else {
      a.wrong("boundary", "\"natural\" or {start_angle = deg, end_angle = deg}");
    }
  }
  return add_wall(L, *sb.scene, std::move(w));
}

#define SAND_BLOCK_KEYS "material", "velocity", "spin", "angle", "density"
void block_common(lua_State* L, const TableArgs& a, const dem::Scene& sc, dem::BlockSpec& b) {
  b.material = material_of(L, a, sc);
  b.velocity = a.vec2("velocity", {});
  b.spin = a.number("spin", 0.0);
  b.angle = a.number("angle", 0.0);
  if (a.has("density") && !(a.number("density") > 0.0)) a.bad("density", "must be > 0 (kg/m^3)");
  b.density = a.number("density", -1.0);
  b.source_line = call_line(L);
}

int scene_disc(lua_State* L) {
  SceneBox& sb = check_scene(L, 1, "scene:disc");
  const TableArgs a(L, 2, "scene:disc", {"x", "y", "radius", SAND_BLOCK_KEYS});
  dem::BlockSpec b;
  b.kind = dem::BlockKind::Disc;
  b.position = {a.number("x"), a.number("y")};
  b.radius = a.number("radius");
  block_common(L, a, *sb.scene, b);
  const int id = sb.scene->add_block(std::move(b));
  lua_pushinteger(L, id);
  return 1;
}

int scene_polygon(lua_State* L) {
  SceneBox& sb = check_scene(L, 1, "scene:polygon");
  const TableArgs a(L, 2, "scene:polygon", {"vertices", SAND_BLOCK_KEYS});
  dem::BlockSpec b;
  b.kind = dem::BlockKind::Polygon;
  b.vertices = a.points("vertices");
  // The engine's own validation, here at the call so that the error names this line.
  const std::string wrong = dem::set_polygon_geometry(b);
  if (!wrong.empty()) a.bad("vertices", wrong);
  block_common(L, a, *sb.scene, b);
  const int id = sb.scene->add_block(std::move(b));
  lua_pushinteger(L, id);
  return 1;
}

int scene_simulate(lua_State* L) {
  SceneBox& sb = check_scene(L, 1, "scene:simulate");
  if (lua_gettop(L) > 1 && !lua_isnil(L, 2)) throw LuaError("scene:simulate takes no arguments");
  SimBox* box = push_sim_box(L);  // [..., sim]
  dem::SimulationOptions so;
  so.threads = context(L).opt.threads;
  box->sim = std::make_shared<dem::Simulation>(*sb.scene, so);
  adopt_simulation(L, box->sim);
  return 1;
}

int scene_counts(lua_State* L) {
  const SceneBox& sb = check_scene(L, 1, "scene:counts");
  lua_createtable(L, 0, 3);
  lua_pushinteger(L, static_cast<lua_Integer>(sb.scene->blocks.size()));
  lua_setfield(L, -2, "blocks");
  lua_pushinteger(L, static_cast<lua_Integer>(sb.scene->walls.size()));
  lua_setfield(L, -2, "walls");
  lua_pushinteger(L, static_cast<lua_Integer>(sb.scene->materials.size()));
  lua_setfield(L, -2, "materials");
  return 1;
}

int scene_len(lua_State* L) {
  lua_pushinteger(L, static_cast<lua_Integer>(check_scene(L, 1, "#scene").scene->blocks.size()));
  return 1;
}

int scene_index(lua_State* L) {  // [scene, key]
  lua_pushvalue(L, 2);
  if (lua_rawget(L, lua_upvalueindex(1)) != LUA_TNIL) return 1;
  if (lua_type(L, 2) == LUA_TSTRING)
    throw LuaError("scene has no method '" + std::string(lua_tostring(L, 2)) + "'");
  throw LuaError("scene has no such field");
}

int scene_newindex(lua_State*) {
  throw LuaError("a scene's methods and fields cannot be assigned");
}

int scene_tostring(lua_State* L) {
  const SceneBox* sb = test_scene(L, 1);
  if (!sb || !sb->scene) {
    lua_pushliteral(L, "scene (empty)");
    return 1;
  }
  lua_pushfstring(
      L, "scene (%d blocks, %d walls, %d materials)", static_cast<int>(sb->scene->blocks.size()),
      static_cast<int>(sb->scene->walls.size()), static_cast<int>(sb->scene->materials.size()));
  return 1;
}

}  // namespace

void register_scene(lua_State* L, int module) {
  static const luaL_Reg methods[] = {{"material", guarded<scene_material>},
                                     {"segment", guarded<scene_segment>},
                                     {"polyline", guarded<scene_polyline>},
                                     {"arc", guarded<scene_arc>},
                                     {"spline", guarded<scene_spline>},
                                     {"disc", guarded<scene_disc>},
                                     {"polygon", guarded<scene_polygon>},
                                     {"simulate", guarded<scene_simulate>},
                                     {"counts", guarded<scene_counts>},
                                     {"fluid", guarded<scene_fluid>},
                                     {nullptr, nullptr}};
  make_type(L, kSceneMeta, methods, guarded<scene_index>, guarded<scene_newindex>, scene_tostring,
            true);
  luaL_getmetatable(L, kSceneMeta);
  lua_pushcfunction(L, guarded<scene_len>);
  lua_setfield(L, -2, "__len");
  lua_pop(L, 1);
  lua_pushcfunction(L, guarded<scene_new>);
  lua_setfield(L, module, "scene");
}

}  // namespace sand::lua::detail
