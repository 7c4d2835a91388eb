// The sandbox (see sandbox.hpp): allocator, hook, the allowed libraries and the replacements
// for the base functions that could load bytecode, touch files or swallow a limit.
#include "sandbox.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "args.hpp"
#include "bindings.hpp"
#include "errors.hpp"

namespace sand::lua::detail {

namespace {

constexpr const char* kMemErr = "not enough memory";  // Lua's preallocated memory message

std::string position(const std::string& file, int line) {
  return line > 0 ? file + ":" + std::to_string(line) + ": " : std::string();
}

void set_memory_fatal(Context& c, const std::string& file, int line) {
  const std::string msg = position(file, line) + "memory limit reached (" +
                          std::to_string(c.opt.memory_limit >> 20) + " MiB of Lua heap)";
  set_fatal(c, Fatal::Memory, msg.c_str());
}

// Does the error at the top of L mean the script must stop?
bool is_fatal(lua_State* L, Context& c, int status) {
  if (c.fatal != Fatal::None) return true;
  const bool memory = status == LUA_ERRMEM || (c.refused && lua_type(L, -1) == LUA_TSTRING &&
                                               std::strcmp(lua_tostring(L, -1), kMemErr) == 0);
  if (!memory) return false;
  {
    const Where w = where(L);
    set_memory_fatal(c, w.file, w.line);
  }
  return true;
}

// pcall/xpcall as in lbaselib.c, but a fatal stop passes through.
int finish_pcall(lua_State* L, int status, lua_KContext extra) {
  if (status != LUA_OK && status != LUA_YIELD) {
    if (is_fatal(L, context(L), status)) return raise_fatal(L);
    lua_pushboolean(L, 0);  // [..., err, false]
    lua_pushvalue(L, -2);   // [..., err, false, err]
    return 2;
  }
  return lua_gettop(L) - static_cast<int>(extra);
}

int sb_pcall(lua_State* L) {
  luaL_checkany(L, 1);
  lua_pushboolean(L, 1);  // first result if no errors
  lua_insert(L, 1);       // [true, f, args...]
  const int status = lua_pcallk(L, lua_gettop(L) - 2, LUA_MULTRET, 0, 0, finish_pcall);
  return finish_pcall(L, status, 0);
}

// xpcall's handler: the user's, except for a fatal stop. An error raised by the count hook
// reaches the handler while hooks are off (Lua runs no hook inside a hook), so a handler that
// loops could not be stopped: for those errors it is not called at all.
int xpcall_handler(lua_State* L) {
  if (context(L).fatal != Fatal::None) return 1;  // [err]
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);  // [msgh, err]
  lua_call(L, lua_gettop(L) - 1, 1);
  return 1;
}

int sb_xpcall(lua_State* L) {
  const int n = lua_gettop(L);
  luaL_checktype(L, 2, LUA_TFUNCTION);  // [f, msgh, args...]
  lua_pushvalue(L, 2);
  lua_pushcclosure(L, xpcall_handler, 1);
  lua_replace(L, 2);  // [f, handler(msgh), args...]
  lua_pushboolean(L, 1);
  lua_pushvalue(L, 1);
  lua_rotate(L, 3, 2);  // [f, msgh, true, f, args...]
  const int status = lua_pcallk(L, n - 2, LUA_MULTRET, 2, 2, finish_pcall);
  return finish_pcall(L, status, 2);
}

// coroutine.resume returns (false, err) for an error inside the coroutine: re-raise stops.
int sb_resume(lua_State* L) {
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);  // [resume, co, args...]
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  Context& c = context(L);
  if (c.fatal != Fatal::None) return raise_fatal(L);
  if (lua_gettop(L) >= 2 && lua_type(L, 1) == LUA_TBOOLEAN && !lua_toboolean(L, 1)) {
    lua_pushvalue(L, 2);
    if (is_fatal(L, c, LUA_ERRRUN)) return raise_fatal(L);
    lua_pop(L, 1);
  }
  return lua_gettop(L);
}

// load(chunk [, chunkname [, mode [, env]]]) with mode forced to text.
int sb_load(lua_State* L) {
  const int n = lua_gettop(L);
  if (n < 3) lua_settop(L, 3);
  lua_pushliteral(L, "t");
  lua_replace(L, 3);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);  // [load, chunk, name, "t", env?]
  lua_call(L, n < 3 ? 3 : n, LUA_MULTRET);
  if (lua_isnil(L, 1) && lua_gettop(L) >= 2) {
    lua_pushvalue(L, 2);
    if (is_fatal(L, context(L), LUA_ERRRUN)) return raise_fatal(L);
    lua_pop(L, 1);
  }
  return lua_gettop(L);
}

void emit(Context& c, const char* s, std::size_t n) {
  try {
    if (c.opt.print) {
      c.opt.print(std::string(s, n));
    } else {
      std::fwrite(s, 1, n, stdout);
      std::fputc('\n', stdout);
      std::fflush(stdout);
    }
  } catch (...) {
    // A failing print callback must not unwind through Lua.
  }
}

int sb_print(lua_State* L) {
  const int n = lua_gettop(L);
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  for (int i = 1; i <= n; ++i) {
    if (i > 1) luaL_addchar(&b, '\t');
    luaL_tolstring(L, i, nullptr);
    luaL_addvalue(&b);
  }
  luaL_pushresult(&b);
  std::size_t len = 0;
  const char* s = lua_tolstring(L, -1, &len);
  emit(context(L), s, len);
  return 0;
}

int sb_collectgarbage(lua_State* L) {
  const char* opt = luaL_optstring(L, 1, "collect");
  if (std::strcmp(opt, "count") && std::strcmp(opt, "collect") && std::strcmp(opt, "step"))
    return luaL_error(L,
                      "collectgarbage: option '%s' is not available in the sandbox (only "
                      "\"count\", \"collect\" and \"step\")",
                      opt);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

// setmetatable without __gc: Lua runs finalizers with hooks off (lgc.c, GCTM), so a finalizer
// that loops could never be stopped. Lua marks an object for finalization only when its
// metatable has __gc at setmetatable time, so checking here is enough.
int sb_setmetatable(lua_State* L) {
  if (lua_type(L, 2) == LUA_TTABLE) {
    lua_pushliteral(L, "__gc");
    const bool gc = lua_rawget(L, 2) != LUA_TNIL;
    lua_pop(L, 1);
    if (gc) return luaL_error(L, "__gc metamethods are not available in the sandbox");
  }
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, 1);
  return 1;
}

// math.randomseed() without arguments would seed from the clock: seed 0 instead.
int sb_randomseed(lua_State* L) {
  if (lua_gettop(L) == 0) lua_pushinteger(L, 0);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, 0);
  return 0;
}

// Module names: letters, digits, '_' and '.' (a folder separator), no empty part, no "..".
bool valid_module_name(const char* s, std::size_t n) {
  if (n == 0 || n > 200 || s[0] == '.' || s[n - 1] == '.') return false;
  for (std::size_t i = 0; i < n; ++i) {
    const char ch = s[i];
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                    (ch >= '0' && ch <= '9') || ch == '_' || ch == '.';
    if (!ok || (ch == '.' && s[i + 1] == '.')) return false;
  }
  return true;
}

int require_impl(lua_State* L) {
  Context& c = context(L);
  if (lua_type(L, 1) != LUA_TSTRING)
    throw LuaError(std::string("require expects a module name, got ") + type_name(L, 1));
  lua_settop(L, 1);  // [name]
  std::size_t n = 0;
  const char* name = lua_tolstring(L, 1, &n);
  if (!valid_module_name(name, n))
    throw LuaError("require: bad module name '" + std::string(name, n) +
                   "' (only letters, digits, '_' and '.' are allowed; no paths)");
  if (std::strcmp(name, "sand") == 0) {
    lua_getfield(L, LUA_REGISTRYINDEX, "sand.module");
    return 1;
  }
  lua_getfield(L, LUA_REGISTRYINDEX, "sand.loaded");  // [name, loaded]
  lua_pushvalue(L, 1);
  if (lua_rawget(L, 2) != LUA_TNIL) return 1;  // [name, loaded, module]
  lua_pop(L, 1);                               // [name, loaded]
  int status = LUA_OK;
  {
    std::string rel(name, n);
    for (char& ch : rel)
      if (ch == '.') ch = '/';
    rel += ".lua";
    const std::string here = c.script_dir.empty() ? rel : c.script_dir + "/" + rel;
    std::string path;
    bool library = false;
    std::error_code ec;
    if (std::filesystem::is_regular_file(here, ec)) {
      path = here;
    } else if (!c.opt.scripts_dir.empty() &&
               std::filesystem::is_regular_file(c.opt.scripts_dir + "/" + rel, ec)) {
      path = c.opt.scripts_dir + "/" + rel, library = true;
    } else {
      throw LuaError(
          "module '" + std::string(name, n) + "' not found: no " + here +
          (c.opt.scripts_dir.empty() ? std::string() : ", no " + c.opt.scripts_dir + "/" + rel));
    }
    std::ifstream f(path, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    if (!f) throw LuaError("cannot read module file " + path);
    const std::string code = ss.str(), chunk = "@" + path;
    if (library) c.library_chunks.push_back(chunk);
    status =
        luaL_loadbufferx(L, code.data(), code.size(), chunk.c_str(), "t");  // [name, loaded, f]
    lua_pushvalue(L, 1);
    lua_pushstring(L, path.c_str());  // [name, loaded, f, name, path]
  }
  if (status != LUA_OK) {
    lua_pop(L, 2);  // [name, loaded, err]
    if (is_fatal(L, c, status)) return raise_fatal(L);
    return lua_error(L);
  }
  lua_call(L, 2, 1);  // [name, loaded, module]
  if (lua_isnil(L, -1)) {
    lua_pop(L, 1);
    lua_pushboolean(L, 1);
  }
  lua_pushvalue(L, 1);
  lua_pushvalue(L, -2);  // [name, loaded, module, name, module]
  lua_rawset(L, 2);      // [name, loaded, module]
  return 1;
}

int readonly_module(lua_State* L) {
  return luaL_error(L, "the sand module is read-only");
}

// pairs(sand) walks the module behind the proxy: [next, module, nil].
int module_pairs(lua_State* L) {
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_pushvalue(L, lua_upvalueindex(2));
  lua_pushnil(L);
  return 3;
}

void hook(lua_State* L, lua_Debug* ar) {
  Context& c = context(L);
  c.instructions += kHookEvery;
  if (lua_getinfo(L, "Sl", ar) && ar->currentline > 0) {
    try {
      if (ar->source != c.last_source_ptr) {
        c.last_source_ptr = ar->source;
        c.last_source =
            (ar->source[0] == '@' || ar->source[0] == '=') ? ar->source + 1 : ar->short_src;
      }
    } catch (...) {
    }
    c.last_line = ar->currentline;
  }
  if (c.fatal == Fatal::None) {
    const bool cancel = c.opt.cancel && c.opt.cancel->load(std::memory_order_relaxed);
    if (!cancel && c.instructions <= c.opt.instruction_limit) return;
    const std::string at = position(c.last_source, c.last_line);
    if (cancel)
      set_fatal(c, Fatal::Cancel, (at + "script cancelled").c_str());
    else
      set_fatal(c, Fatal::Instructions,
                (at + "instruction limit reached (" + std::to_string(c.opt.instruction_limit) +
                 " Lua instructions): is there an endless loop?")
                    .c_str());
  }
  raise_fatal(L);
}

// Copies t[name] of the table at `from` into the table at `to`.
void copy_field(lua_State* L, int from, int to, const char* name) {
  lua_getfield(L, from, name);
  lua_setfield(L, to, name);
}

// Replaces t[name] by `f` with the old t[name] as its upvalue.
void wrap_field(lua_State* L, int t, const char* name, lua_CFunction f) {
  lua_getfield(L, t, name);
  lua_pushcclosure(L, f, 1);
  lua_setfield(L, t, name);
}

}  // namespace

void* allocate(void* ud, void* ptr, std::size_t osize, std::size_t nsize) {
  Context& c = *static_cast<Context*>(ud);
  const std::size_t old = ptr ? osize : 0;  // without ptr, osize is a type tag
  if (nsize == 0) {
    std::free(ptr);
    c.used -= old;
    return nullptr;
  }
  if (nsize > old && (c.used - old + nsize > c.opt.memory_limit || c.fatal == Fatal::Memory)) {
    c.refused = true;
    return nullptr;
  }
  void* p = std::realloc(ptr, nsize);
  if (!p) return nullptr;
  c.used = c.used - old + nsize;
  return p;
}

void install_hook(lua_State* L) {
  lua_sethook(L, hook, LUA_MASKCOUNT, kHookEvery);
}

void set_fatal(Context& c, Fatal f, const char* msg) {
  c.fatal = f;
  try {
    c.fatal_msg = msg;
  } catch (...) {
  }
}

int raise_fatal(lua_State* L) {
  lua_pushstring(L, context(L).fatal_msg.c_str());
  return lua_error(L);
}

int message_handler(lua_State* L) {
  if (lua_type(L, 1) == LUA_TSTRING) return 1;
  if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) return 1;
  // error({...}) or error(nil): no message, but the user's line is still known.
  // Plain buffers only: lua_pushfstring may raise, and must not skip a destructor.
  char head[1024] = "";
  {
    const Where w = where(L);
    if (w.line > 0) std::snprintf(head, sizeof head, "%s:%d: ", w.file.c_str(), w.line);
  }
  if (head[0])
    lua_pushfstring(L, "%serror raised with a %s value, not a message", head, luaL_typename(L, 1));
  else
    lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
  return 1;
}

int open_sandbox(lua_State* L) {
  static const luaL_Reg libs[] = {
      {LUA_GNAME, luaopen_base},        {LUA_TABLIBNAME, luaopen_table},
      {LUA_STRLIBNAME, luaopen_string}, {LUA_MATHLIBNAME, luaopen_math},
      {LUA_UTF8LIBNAME, luaopen_utf8},  {LUA_COLIBNAME, luaopen_coroutine}};
  for (const luaL_Reg& lib : libs) {
    luaL_requiref(L, lib.name, lib.func, 1);
    lua_pop(L, 1);
  }
  lua_pushglobaltable(L);  // [G]
  const int G = lua_gettop(L);
  for (const char* name : {"dofile", "loadfile", "warn"}) {
    lua_pushnil(L);
    lua_setfield(L, G, name);
  }
  wrap_field(L, G, "load", sb_load);
  wrap_field(L, G, "collectgarbage", sb_collectgarbage);
  wrap_field(L, G, "setmetatable", sb_setmetatable);
  lua_pushcfunction(L, sb_pcall);
  lua_setfield(L, G, "pcall");
  lua_pushcfunction(L, sb_xpcall);
  lua_setfield(L, G, "xpcall");
  lua_pushcfunction(L, sb_print);
  lua_setfield(L, G, "print");
  lua_pushcfunction(L, guarded<require_impl>);
  lua_setfield(L, G, "require");

  lua_getfield(L, G, LUA_STRLIBNAME);  // [G, string]
  lua_pushnil(L);
  lua_setfield(L, -2, "dump");
  lua_pop(L, 1);
  lua_getfield(L, G, LUA_COLIBNAME);  // [G, coroutine]
  wrap_field(L, lua_gettop(L), "resume", sb_resume);
  lua_pop(L, 1);
  lua_getfield(L, G, LUA_MATHLIBNAME);  // [G, math]
  lua_getfield(L, -1, "randomseed");
  lua_setfield(L, LUA_REGISTRYINDEX, "sand.randomseed");  // the original, for sand.scene{seed}
  wrap_field(L, lua_gettop(L), "randomseed", sb_randomseed);
  lua_pop(L, 1);

  // os: clock, time and date only (luaopen_os is called, not registered anywhere).
  lua_pushcfunction(L, luaopen_os);
  lua_call(L, 0, 1);         // [G, fullos]
  lua_createtable(L, 0, 3);  // [G, fullos, os]
  for (const char* name : {"clock", "time", "date"}) copy_field(L, -2, lua_gettop(L), name);
  lua_setfield(L, G, "os");
  lua_pop(L, 1);  // [G]

  // require's cache, and the sand module behind a read-only proxy.
  lua_newtable(L);
  lua_setfield(L, LUA_REGISTRYINDEX, "sand.loaded");
  lua_newtable(L);  // [G, M]
  const int M = lua_gettop(L);
  register_scene(L, M);
  register_generate(L, M);
  register_sim(L, M);
  register_probes(L);
  register_output(L, M);
  lua_pushliteral(L, "0.1");
  lua_setfield(L, M, "version");
  lua_newtable(L);           // [G, M, proxy]
  lua_createtable(L, 0, 3);  // [G, M, proxy, mt]
  lua_pushvalue(L, M);
  lua_setfield(L, -2, "__index");
  lua_pushcfunction(L, readonly_module);
  lua_setfield(L, -2, "__newindex");
  lua_getfield(L, G, "next");
  lua_pushvalue(L, M);
  lua_pushcclosure(L, module_pairs, 2);
  lua_setfield(L, -2, "__pairs");
  lua_pushliteral(L, "the sand module is protected");
  lua_setfield(L, -2, "__metatable");
  lua_setmetatable(L, -2);  // [G, M, proxy]
  lua_pushvalue(L, -1);
  lua_setfield(L, LUA_REGISTRYINDEX, "sand.module");
  lua_setfield(L, G, "sand");  // [G, M]
  lua_pop(L, 2);

  // The generator starts from a fixed seed, never from the clock.
  lua_getfield(L, LUA_REGISTRYINDEX, "sand.randomseed");
  lua_pushinteger(L, 0);
  lua_call(L, 1, 0);
  return 0;
}

}  // namespace sand::lua::detail
