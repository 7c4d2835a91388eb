// sand.write_csv and sand.plot: a study script's own results as a CSV table or a PNG chart.
// Rationale: scripts have no io library (the sandbox); these two write only inside --out (or
// beside the script), under a relative path without "..", like checkpoints. Drawing needs Qt,
// which sand_lua does not link: sand.plot hands a plain PlotRequest to ScriptOptions::plot
// (sand-run sets it when it is built with Qt; otherwise the call says so).
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "args.hpp"
#include "bindings.hpp"
#include "context.hpp"
#include "errors.hpp"

namespace sand::lua::detail {

namespace {

namespace fs = std::filesystem;

std::string output_path(lua_State* L, const TableArgs& a, const char* key) {
  const std::string rel = a.string(key);
  const fs::path p(rel);
  if (rel.empty() || p.is_absolute() || p.has_root_name() || p.has_root_directory())
    a.bad(key, "must be a relative path (inside --out or the script's folder), not '" + rel + "'");
  for (const fs::path& part : p)
    if (part == "..") a.bad(key, "may not contain '..' ('" + rel + "')");
  const Context& c = context(L);
  const std::string base = c.opt.out_dir.empty() ? c.script_dir : c.opt.out_dir;
  const fs::path full = base.empty() ? p : fs::path(base) / p;
  std::error_code ec;
  if (full.has_parent_path()) fs::create_directories(full.parent_path(), ec);
  return full.string();
}

// Cell text of a number or a string at idx (raw: no metamethods, no conversion that raises).
bool cell(lua_State* L, int idx, std::string& out) {
  if (lua_type(L, idx) == LUA_TNUMBER) {
    char buf[40];
    if (lua_isinteger(L, idx))
      std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(lua_tointeger(L, idx)));
    else
      std::snprintf(buf, sizeof buf, "%.10g", lua_tonumber(L, idx));
    out = buf;
    return true;
  }
  if (lua_type(L, idx) == LUA_TSTRING) {
    out = lua_tostring(L, idx);
    return out.find_first_of(",\n\"") == std::string::npos;
  }
  return false;
}

int write_csv(lua_State* L) {
  const TableArgs a(L, 1, "sand.write_csv", {"file", "columns", "rows"});
  const std::string path = output_path(L, a, "file");
  const int ci = a.index("columns"), ri = a.index("rows");
  if (lua_type(L, ci) != LUA_TTABLE) a.wrong("columns", "a list of column names");
  if (lua_type(L, ri) != LUA_TTABLE)
    a.wrong("rows", "a list of rows (each a list of numbers or strings)");
  const lua_Unsigned nc = lua_rawlen(L, ci), nr = lua_rawlen(L, ri);
  if (nc == 0) a.bad("columns", "is empty");
  std::string text, c;
  for (lua_Unsigned k = 1; k <= nc; ++k) {
    lua_rawgeti(L, ci, static_cast<lua_Integer>(k));
    const bool ok = lua_type(L, -1) == LUA_TSTRING && cell(L, -1, c);
    lua_pop(L, 1);
    if (!ok)
      a.bad("columns", "entry " + std::to_string(k) + " must be a name (a string without commas)");
    text += (k > 1 ? "," : "") + c;
  }
  text += '\n';
  for (lua_Unsigned r = 1; r <= nr; ++r) {
    lua_rawgeti(L, ri, static_cast<lua_Integer>(r));  // [.., row]
    const bool table = lua_type(L, -1) == LUA_TTABLE;
    const lua_Unsigned n = table ? lua_rawlen(L, -1) : 0;
    if (!table || n != nc) {
      lua_pop(L, 1);
      a.bad("rows",
            "row " + std::to_string(r) + " must be a list of " + std::to_string(nc) + " values");
    }
    for (lua_Unsigned k = 1; k <= nc; ++k) {
      lua_rawgeti(L, -1, static_cast<lua_Integer>(k));
      const bool ok = cell(L, -1, c);
      lua_pop(L, 1);
      if (!ok) {
        lua_pop(L, 1);
        a.bad("rows", "row " + std::to_string(r) + ", column " + std::to_string(k) +
                          " must be a number or a plain string");
      }
      text += (k > 1 ? "," : "") + c;
    }
    lua_pop(L, 1);
    text += '\n';
  }
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw LuaError("sand.write_csv: cannot write " + path);
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) throw LuaError("sand.write_csv: cannot write " + path);
  return 0;
}

int plot(lua_State* L) {
  const TableArgs a(L, 1, "sand.plot",
                    {"file", "title", "x_label", "y_label", "log_x", "log_y", "series"});
  const Context& ctx = context(L);
  if (!ctx.opt.plot)
    throw LuaError(
        "sand.plot: this program draws no plots (sand-run built with Qt does; write the numbers "
        "with sand.write_csv instead)");
  PlotRequest req;
  req.path = output_path(L, a, "file");
  req.title = a.string("title", "");
  req.x_label = a.string("x_label", "");
  req.y_label = a.string("y_label", "");
  req.log_x = a.boolean("log_x", false);
  req.log_y = a.boolean("log_y", false);
  const int si = a.index("series");
  if (lua_type(L, si) != LUA_TTABLE)
    a.wrong("series", "a list of {name = ..., points = {{x, y}, ...}}");
  const lua_Unsigned ns = lua_rawlen(L, si);
  for (lua_Unsigned k = 1; k <= ns; ++k) {
    lua_rawgeti(L, si, static_cast<lua_Integer>(k));  // [.., s]
    const int top = lua_gettop(L);
    PlotSeries ps;
    {
      const TableArgs s(L, top, "series entry", {"name", "points", "markers"});
      ps.name = s.string("name", "");
      ps.markers = s.boolean("markers", false);
      for (const dem::Vec2& p : s.points("points")) ps.points.emplace_back(p.x, p.y);
    }
    lua_settop(L, top - 1);
    req.series.push_back(std::move(ps));
  }
  ctx.opt.plot(req);
  return 0;
}

}  // namespace

void register_output(lua_State* L, int module) {
  lua_pushcfunction(L, guarded<write_csv>);
  lua_setfield(L, module, "write_csv");
  lua_pushcfunction(L, guarded<plot>);
  lua_setfield(L, module, "plot");
}

}  // namespace sand::lua::detail
