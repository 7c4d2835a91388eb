// Probes in scene scripts: scene:station, scene:track, scene:front, scene:segregation declare
// measurements; sim:probe(name) returns a probe's current values and sim:probes() their names.
// Rationale: the declarations only fill dem::ProbeSpecs (the engine adds its probe stage when
// there are any); the methods are added to the scene and simulation types' method tables here,
// so the probe API lives in one file. Values are read from the engine's ProbeSet (no copies on
// the C++ stack while Lua may raise: on-demand measures are kept in the SimBox).
#include <cmath>
#include <cstdlib>

#include "args.hpp"
#include "bindings.hpp"
#include "context.hpp"
#include "errors.hpp"
#include "probe/probe_set.hpp"
#include "world.hpp"

namespace sand::lua::detail {

namespace {

void set_every(const TableArgs& a, dem::ProbeSpecs& p) {
  if (!a.has("every")) return;
  const long long e = a.integer("every");
  if (e < 1 || e > 1'000'000'000) a.bad("every", "must be a number of steps >= 1");
  p.every = p.every > 0 ? std::min(p.every, static_cast<int>(e)) : static_cast<int>(e);
}

double positive(const TableArgs& a, const char* key) {
  if (!a.has(key)) return 0.0;
  const double v = a.number(key);
  if (!(v > 0.0) || !std::isfinite(v)) a.bad(key, "must be > 0 (m)");
  return v;
}

int scene_station(lua_State* L) {
  SceneBox& sb = check_scene(L, 1, "scene:station");
  const TableArgs a(L, 2, "scene:station", {"name", "from", "to", "width", "layer", "every"});
  dem::StationSpec s;
  s.name = a.string("name");
  if (s.name.empty()) a.bad("name", "must not be empty");
  for (const dem::StationSpec& o : sb.scene->probes.stations)
    if (o.name == s.name) a.bad("name", "a station named '" + s.name + "' exists already");
  if (s.name == "front" || s.name == "deposit" || s.name == "segregation" ||
      s.name.rfind("track", 0) == 0)
    a.bad("name", "'" + s.name + "' is the name of another probe");
  s.from = a.vec2("from");
  s.to = a.vec2("to");
  if (!(dem::norm(s.to - s.from) > 0.0))
    a.bad("to", "must differ from 'from' (the station is a line)");
  s.width = positive(a, "width");
  s.layer = positive(a, "layer");
  s.source_line = where(L).line;
  set_every(a, sb.scene->probes);
  sb.scene->probes.stations.push_back(std::move(s));
  return 0;
}

int scene_track(lua_State* L) {
  SceneBox& sb = check_scene(L, 1, "scene:track");
  const TableArgs a(L, 2, "scene:track", {"id", "every"});
  const int n = static_cast<int>(sb.scene->blocks.size());
  std::vector<int> ids;
  const int i = a.index("id");
  auto check = [&](long long id) {
    if (id < 0 || id >= n)
      a.bad("id", "no block with id " + std::to_string(id) + " (the scene has " +
                      std::to_string(n) + " blocks)");
    ids.push_back(static_cast<int>(id));
  };
  long long one = 0;
  if (lua_isnil(L, i)) a.missing("id");
  if (to_integer(L, i, one)) {
    check(one);
  } else if (lua_type(L, i) == LUA_TTABLE) {
    const lua_Unsigned len = lua_rawlen(L, i);
    if (len == 0) a.bad("id", "the list of ids is empty");
    for (lua_Unsigned k = 1; k <= len; ++k) {
      lua_rawgeti(L, i, static_cast<lua_Integer>(k));
      long long id = 0;
      const bool ok = to_integer(L, -1, id);
      lua_pop(L, 1);
      if (!ok) a.bad("id", "entry " + std::to_string(k) + " is not a block id (an integer)");
      check(id);
    }
  } else {
    a.wrong("id", "a block id or a list of block ids");
  }
  set_every(a, sb.scene->probes);
  for (int id : ids) sb.scene->probes.tracked.push_back(id);
  return 0;
}

int scene_front(lua_State* L) {
  SceneBox& sb = check_scene(L, 1, "scene:front");
  const TableArgs a(L, 2, "scene:front",
                    {"origin", "direction", "percentile", "bin", "gap", "every"}, true);
  dem::FrontSpec f;
  f.origin = a.vec2("origin", f.origin);
  f.direction = a.vec2("direction", f.direction);
  if (!(dem::norm(f.direction) > 0.0)) a.bad("direction", "must not be zero");
  f.percentile = a.number("percentile", f.percentile);
  if (!(f.percentile >= 0.0 && f.percentile <= 1.0)) a.bad("percentile", "must be in [0, 1]");
  f.bin = positive(a, "bin");
  f.gap = a.number("gap", f.gap);
  if (!(f.gap >= 0.0)) a.bad("gap", "must be >= 0 (a fraction of the smaller radius)");
  set_every(a, sb.scene->probes);
  sb.scene->probes.front = true;
  sb.scene->probes.front_spec = f;
  return 0;
}

int scene_segregation(lua_State* L) {
  SceneBox& sb = check_scene(L, 1, "scene:segregation");
  const TableArgs a(L, 2, "scene:segregation", {"split", "bands", "every"}, true);
  dem::SegregationSpec s;
  s.split = positive(a, "split");
  const long long bands = a.integer("bands", s.bands);
  if (bands < 1 || bands > 1000) a.bad("bands", "must be in 1 .. 1000");
  s.bands = static_cast<int>(bands);
  set_every(a, sb.scene->probes);
  sb.scene->probes.segregation = true;
  sb.scene->probes.segregation_spec = s;
  return 0;
}

void field(lua_State* L, const char* k, double v) {
  lua_pushnumber(L, v);
  lua_setfield(L, -2, k);
}
void field(lua_State* L, const char* k, int v) {
  lua_pushinteger(L, v);
  lua_setfield(L, -2, k);
}

void push_station(lua_State* L, const std::string& name, const dem::StationSample& s) {
  lua_createtable(L, 0, 10);
  lua_pushstring(L, name.c_str()), lua_setfield(L, -2, "name");
  field(L, "time", s.time), field(L, "depth", s.depth), field(L, "count", s.count),
      field(L, "u", s.u);
  field(L, "passed_count", s.passed_count), field(L, "passed_area", s.passed_area);
  field(L, "passed_mass", s.passed_mass);
  lua_createtable(L, static_cast<int>(s.layers.size()), 0);
  for (std::size_t l = 0; l < s.layers.size(); ++l) {
    const dem::StationLayer& y = s.layers[l];
    lua_createtable(L, 0, 6);
    field(L, "z_lo", y.z_lo), field(L, "z_hi", y.z_hi), field(L, "count", y.count);
    field(L, "mass", y.mass), field(L, "u", y.u), field(L, "v", y.v);
    lua_rawseti(L, -2, static_cast<lua_Integer>(l + 1));
  }
  lua_setfield(L, -2, "layers");
}

int track_id(const std::string& name) {  // "track-12" / "track:12" -> 12, else -1
  if (name.rfind("track", 0) != 0 || name.size() < 7 || (name[5] != '-' && name[5] != ':'))
    return -1;
  char* end = nullptr;
  const long v = std::strtol(name.c_str() + 6, &end, 10);
  return end && *end == '\0' && v >= 0 && v < 0x7fffffff ? static_cast<int>(v) : -1;
}

int sim_probe(lua_State* L) {
  SimBox& box = check_sim(L, 1, "sim:probe");
  const dem::Simulation& sim = *box.sim;
  const dem::World& w = sim.world();
  const dem::ProbeSet* P = sim.probes();
  long long id = -1;
  std::string name;
  if (to_integer(L, 2, id)) {
    name = "track-" + std::to_string(id);
  } else if (lua_type(L, 2) == LUA_TSTRING) {
    name = lua_tostring(L, 2);
    id = track_id(name);
  } else {
    throw LuaError(
        "sim:probe expects a probe name (a station's name, \"front\", \"deposit\", "
        "\"segregation\", \"track-ID\") or a block id");
  }
  const double rm = dem::mean_radius(w);
  if (name == "front") {
    const dem::FrontSpec f =
        P && P->has_front ? P->front_spec : dem::resolve_front(dem::FrontSpec{}, rm);
    const dem::FrontSample s = dem::measure_front(w, f);
    lua_createtable(L, 0, 12);
    field(L, "time", s.time), field(L, "main_front", s.main_front),
        field(L, "main_rear", s.main_rear);
    field(L, "main_count", s.main_count), field(L, "percentile_front", s.percentile_front);
    field(L, "max_front", s.max_front), field(L, "blocks", s.blocks),
        field(L, "percentile", f.percentile);
    if (P && P->has_front &&
        !P->fronts.empty()) {  // run-out since the first sample, speed from the last two
      const auto& h = P->fronts;
      field(L, "runout_main", s.main_front - h.front().main_front);
      field(L, "runout_percentile", s.percentile_front - h.front().percentile_front);
      const std::size_t n = h.size();
      const double dt = n > 1 ? h[n - 1].time - h[n - 2].time : 0.0;
      field(L, "speed_main", dt > 0.0 ? (h[n - 1].main_front - h[n - 2].main_front) / dt : 0.0);
      field(L, "speed_percentile",
            dt > 0.0 ? (h[n - 1].percentile_front - h[n - 2].percentile_front) / dt : 0.0);
    }
    return 1;
  }
  if (name == "deposit") {
    const dem::FrontSpec f =
        P && P->has_front ? P->front_spec : dem::resolve_front(dem::FrontSpec{}, rm);
    box.deposit = dem::measure_deposit(w, f);
    lua_createtable(L, static_cast<int>(box.deposit.size()), 0);
    for (std::size_t k = 0; k < box.deposit.size(); ++k) {
      const dem::DepositBin& b = box.deposit[k];
      lua_createtable(L, 0, 7);
      field(L, "s_lo", b.s_lo), field(L, "s_hi", b.s_hi), field(L, "count", b.count),
          field(L, "area", b.area);
      field(L, "bottom", b.bottom), field(L, "top", b.top), field(L, "thickness", b.thickness);
      lua_rawseti(L, -2, static_cast<lua_Integer>(k + 1));
    }
    return 1;
  }
  if (name == "segregation") {
    const dem::SegregationSpec s =
        P && P->has_segregation ? P->segregation_spec : dem::SegregationSpec{};
    box.segregation = dem::measure_segregation(w, s);
    const dem::SegregationSample& g = box.segregation;
    lua_createtable(L, 0, 10);
    field(L, "time", g.time), field(L, "split", g.split), field(L, "large", g.large),
        field(L, "small", g.small);
    field(L, "large_y", g.large_y), field(L, "small_y", g.small_y),
        field(L, "difference", g.difference);
    field(L, "index", g.index), field(L, "local_difference", g.local_difference),
        field(L, "column", g.column);
    lua_createtable(L, static_cast<int>(g.bands.size()), 0);
    for (std::size_t k = 0; k < g.bands.size(); ++k) {
      const dem::BandStat& b = g.bands[k];
      lua_createtable(L, 0, 6);
      field(L, "band", b.band), field(L, "count", b.count), field(L, "mean_x", b.mean_x);
      field(L, "mean_y", b.mean_y), field(L, "y0_lo", b.y0_lo), field(L, "y0_hi", b.y0_hi);
      lua_rawseti(L, -2, static_cast<lua_Integer>(k + 1));
    }
    lua_setfield(L, -2, "bands");
    return 1;
  }
  if (id >= 0) {
    dem::TrackSample s;
    if (!dem::track_now(w, static_cast<int>(id), s)) {
      lua_pushnil(L);  // removed, or never existed
      return 1;
    }
    lua_createtable(L, 0, 9);
    field(L, "id", static_cast<int>(id)), field(L, "time", s.time), field(L, "x", s.x),
        field(L, "y", s.y);
    field(L, "vx", s.vx), field(L, "vy", s.vy), field(L, "angle", s.angle),
        field(L, "spin", s.spin);
    const dem::TrackProbe* t = P ? P->track(static_cast<int>(id)) : nullptr;
    field(L, "samples", t ? static_cast<int>(t->samples.size()) : 0);
    return 1;
  }
  const dem::StationProbe* st = P ? P->station(name) : nullptr;
  if (!st)
    throw LuaError("sim:probe: no probe named '" + name +
                   "' (declare stations with scene:station)");
  box.station = dem::measure_station(w, st->frame);
  if (!st->samples.empty()) {  // what has crossed, as of the last sample
    box.station.passed_count = st->samples.back().passed_count;
    box.station.passed_area = st->samples.back().passed_area;
    box.station.passed_mass = st->samples.back().passed_mass;
  }
  push_station(L, name, box.station);
  return 1;
}

int sim_probes(lua_State* L) {
  SimBox& box = check_sim(L, 1, "sim:probes");
  box.names.clear();
  if (const dem::ProbeSet* P = box.sim->probes()) {
    for (const dem::StationProbe& s : P->stations) box.names.push_back(s.spec.name);
    for (const dem::TrackProbe& t : P->tracks) box.names.push_back("track-" + std::to_string(t.id));
    if (P->has_front) box.names.push_back("front"), box.names.push_back("deposit");
    if (P->has_segregation) box.names.push_back("segregation");
  }
  lua_createtable(L, static_cast<int>(box.names.size()), 0);
  for (std::size_t k = 0; k < box.names.size(); ++k) {
    lua_pushstring(L, box.names[k].c_str());
    lua_rawseti(L, -2, static_cast<lua_Integer>(k + 1));
  }
  return 1;
}

// Adds `methods` to the method table of the type `meta` (the upvalue of its __index).
void add_methods(lua_State* L, const char* meta, const luaL_Reg* methods) {
  luaL_getmetatable(L, meta);      // [mt]
  lua_getfield(L, -1, "__index");  // [mt, index]
  lua_getupvalue(L, -1, 1);        // [mt, index, methods]
  luaL_setfuncs(L, methods, 0);
  lua_pop(L, 3);
}

}  // namespace

void register_probes(lua_State* L) {
  static const luaL_Reg scene_methods[] = {{"station", guarded<scene_station>},
                                           {"track", guarded<scene_track>},
                                           {"front", guarded<scene_front>},
                                           {"segregation", guarded<scene_segregation>},
                                           {nullptr, nullptr}};
  static const luaL_Reg sim_methods[] = {
      {"probe", guarded<sim_probe>}, {"probes", guarded<sim_probes>}, {nullptr, nullptr}};
  add_methods(L, kSceneMeta, scene_methods);
  add_methods(L, kSimMeta, sim_methods);
}

}  // namespace sand::lua::detail
