// sand.generate{...}: the disc and polygon generators (dem::generate_discs,
// dem::generate_polygons) seen from Lua.
// Rationale: the packing itself is engine code (model/generate.hpp: deterministic, fast, no
// Lua); this file only reads the table. `radii` (a list) lets scripts/sizes.lua hand over
// distributions by mass or by number computed in Lua; the engine then places them in order.
#include "args.hpp"
#include "bindings.hpp"
#include "errors.hpp"
#include "model/generate.hpp"
#include "model/generate_polygons.hpp"

namespace sand::lua::detail {

namespace {

// {min = a, max = b} at idx.
void read_range(lua_State* L, int idx, const char* key, double& lo, double& hi) {
  const TableArgs r(L, idx, key, {"min", "max"});
  lo = r.number("min");
  hi = r.number("max");
}

int generate(lua_State* L) {
  const TableArgs a(L, 1, "sand.generate",
                    {"scene", "region", "radius", "radii", "layout", "material", "seed", "density",
                     "count", "velocity", "shape", "vertices"});
  if (!a.has("scene")) a.missing("scene");
  SceneBox* sb = test_scene(L, a.index("scene"));
  if (!sb || !sb->scene) a.wrong("scene", "a scene (from sand.scene)");
  dem::Scene& scene = *sb->scene;
  dem::GenerateSpec g;
  const std::vector<double> region = a.numbers("region", 4);
  g.region = {{region[0], region[1]}, {region[2], region[3]}};
  if (a.has("radius") == a.has("radii")) {
    if (a.has("radius")) throw LuaError("sand.generate takes either 'radius' or 'radii', not both");
    a.missing("radius");
  }
  if (a.has("radius")) {
    const int i = a.index("radius");
    if (lua_type(L, i) == LUA_TNUMBER)
      g.r_min = g.r_max = lua_tonumber(L, i);
    else if (lua_type(L, i) == LUA_TTABLE)
      read_range(L, i, "radius", g.r_min, g.r_max);
    else
      a.wrong("radius", "a number or {min = ..., max = ...}");
  } else {
    const int i = a.index("radii");
    if (lua_type(L, i) != LUA_TTABLE) a.wrong("radii", "a list of radii {r1, r2, ...}");
    const lua_Unsigned n = lua_rawlen(L, i);
    g.radii.reserve(n);
    for (lua_Unsigned k = 1; k <= n; ++k) {
      lua_rawgeti(L, i, static_cast<lua_Integer>(k));
      const bool ok = lua_type(L, -1) == LUA_TNUMBER;
      const double r = lua_tonumber(L, -1);
      lua_pop(L, 1);
      if (!ok) a.bad("radii", "entry " + std::to_string(k) + " is not a number");
      g.radii.push_back(r);
    }
    if (a.has("count"))
      throw LuaError("sand.generate: 'count' comes from the length of 'radii'; give one");
  }
  const std::string layout = a.string("layout", "regular");
  if (layout == "regular")
    g.layout = dem::Layout::Regular;
  else if (layout == "hexagonal")
    g.layout = dem::Layout::Hexagonal;
  else if (layout == "dense")
    g.layout = dem::Layout::Dense;
  else
    a.bad("layout", "must be \"regular\", \"dense\" or \"hexagonal\", not \"" + layout + "\"");
  if (a.has("material")) {
    const int i = a.index("material");
    long long id = -1;
    if (to_integer(L, i, id))
      g.material = static_cast<int>(id);
    else if (lua_type(L, i) == LUA_TSTRING)
      g.material = scene.find_material(lua_tostring(L, i));
    else
      a.wrong("material", "a material (the id scene:material returned, or its name)");
    if (g.material < 0 || g.material >= static_cast<int>(scene.materials.size()))
      a.bad("material", "no such material in the scene");
  } else if (scene.materials.empty()) {
    throw LuaError("sand.generate: the scene has no material yet (call scene:material{...} first)");
  }
  const long long seed = a.integer("seed", static_cast<long long>(scene.settings.seed));
  if (seed < 0) a.bad("seed", "must be >= 0");
  g.seed = static_cast<std::uint64_t>(seed);
  if (a.has("density")) {
    const int i = a.index("density");
    if (lua_type(L, i) == LUA_TNUMBER)
      g.density_min = g.density_max = lua_tonumber(L, i);
    else if (lua_type(L, i) == LUA_TTABLE)
      read_range(L, i, "density", g.density_min, g.density_max);
    else
      a.wrong("density", "a number or {min = ..., max = ...} (kg/m^3)");
  }
  g.count = a.integer("count", -1);
  if (a.has("count") && g.count < 0) a.bad("count", "must be >= 0");
  g.velocity = a.vec2("velocity", {});
  g.source_line = where(L).line;
  const std::string shape = a.string("shape", "disc");
  if (shape != "disc" && shape != "polygon")
    a.bad("shape", "must be \"disc\" or \"polygon\", not \"" + shape + "\"");
  if (shape == "disc" && a.has("vertices")) a.bad("vertices", "only for shape = \"polygon\"");
  if (shape == "polygon") {  // random convex polygons; `radius` is their circumradius
    if (!g.radii.empty()) a.bad("radii", "not available for polygons (use radius = {min, max})");
    if (g.layout == dem::Layout::Dense)
      a.bad("layout", "polygons take \"regular\" or \"hexagonal\"");
    dem::PolygonGenerateSpec p;
    p.region = g.region, p.r_min = g.r_min, p.r_max = g.r_max, p.layout = g.layout;
    p.material = g.material, p.seed = g.seed, p.density_min = g.density_min;
    p.density_max = g.density_max, p.count = g.count, p.velocity = g.velocity;
    p.source_line = g.source_line;
    if (a.has("vertices")) {
      const int i = a.index("vertices");
      if (lua_type(L, i) == LUA_TNUMBER) {
        p.vertices_min = p.vertices_max = static_cast<int>(lua_tointeger(L, i));
      } else if (lua_type(L, i) == LUA_TTABLE) {
        double lo = 0, hi = 0;
        read_range(L, i, "vertices", lo, hi);
        p.vertices_min = static_cast<int>(lo), p.vertices_max = static_cast<int>(hi);
      } else {
        a.wrong("vertices", "a number or {min = ..., max = ...}");
      }
    }
    const dem::GenerateResult res = dem::generate_polygons(scene, p);
    lua_pushinteger(L, res.count);
    lua_pushinteger(L, res.first_id);
    return 2;
  }
  const dem::GenerateResult res = dem::generate_discs(scene, g);
  lua_pushinteger(L, res.count);
  lua_pushinteger(L, res.first_id);
  return 2;
}

}  // namespace

void register_generate(lua_State* L, int module) {
  lua_pushcfunction(L, guarded<generate>);
  lua_setfield(L, module, "generate");
}

}  // namespace sand::lua::detail
