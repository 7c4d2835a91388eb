// Running a scene script: state set-up, the protected call, and the result or the error.
// Rationale: everything that touches Lua runs protected (set-up included), so a Lua error can
// never reach the panic handler; the Context outlives the state, so __gc metamethods run at
// lua_close still find it (and the hook stops user finalizers that loop).
#include "script_runner.hpp"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bindings.hpp"
#include "context.hpp"
#include "errors.hpp"
#include "sandbox.hpp"

namespace sand::lua {

namespace {

using namespace detail;

struct StateCloser {
  void operator()(lua_State* L) const {
    Context& c = context(L);
    if (c.fatal == Fatal::None) set_fatal(c, Fatal::Closing, "the script has ended");
    lua_close(L);
  }
};

std::string chunk_name(const std::string& given) {
  if (!given.empty() && (given[0] == '@' || given[0] == '=')) return given;
  return "@" + given;
}

std::string folder_of(const std::string& chunk) {
  if (chunk.empty() || chunk[0] != '@') return {};
  return std::filesystem::path(chunk.substr(1)).parent_path().string();
}

// Splits "FILE:LINE: message" at the first ":<digits>: ".
bool split_position(const std::string& s, std::string& file, int& line, std::string& rest) {
  for (std::size_t i = s.find(':'); i != std::string::npos; i = s.find(':', i + 1)) {
    std::size_t j = i + 1;
    while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
    if (j > i + 1 && j < s.size() && s.compare(j, 2, ": ") == 0) {
      file = s.substr(0, i);
      line = std::stoi(s.substr(i + 1, j - i - 1));
      rest = s.substr(j + 2);
      return true;
    }
  }
  return false;
}

ScriptError make_error(const Context& c, std::string msg) {
  if (!c.unstable_msg.empty() && msg == c.unstable_msg) {
    ScriptError e(msg);
    e.unstable = true;
    e.simulation = c.unstable_sim;
    e.file = c.unstable_file, e.line = c.unstable_line, e.message = msg;
    return e;
  }
  std::string file, rest;
  int line = 0;
  if (!split_position(msg, file, line, rest)) {
    // No line known (a binary chunk refused at load, say): still name the script.
    file = c.main_chunk.size() > 1 ? c.main_chunk.substr(1) : c.main_chunk;
    ScriptError e(file.empty() || msg.rfind(file + ": ", 0) == 0 ? msg : file + ": " + msg);
    e.message = msg;
    e.file = file;
    return e;
  }
  // Lua shortens long chunk names to "...tail": give the whole path back.
  if (file.rfind("...", 0) == 0) {
    std::vector<std::string> names = c.library_chunks;
    names.push_back(c.main_chunk);
    const std::string tail = file.substr(3);
    for (const std::string& n : names)
      if (n.size() > tail.size() + 1 && n.compare(n.size() - tail.size(), tail.size(), tail) == 0) {
        file = n.substr(1);
        break;
      }
  }
  ScriptError e(file + ":" + std::to_string(line) + ": " + rest);
  e.file = file, e.line = line, e.message = rest;
  return e;
}

ScriptError error_from_status(lua_State* L, const Context& c, int status) {
  std::string msg =
      lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "(error object is not a string)";
  const bool memory =
      status == LUA_ERRMEM || c.fatal == Fatal::Memory || (c.refused && msg == "not enough memory");
  if (memory) {
    if (c.fatal == Fatal::Memory) {
      msg = c.fatal_msg;
    } else {
      msg =
          "memory limit reached (" + std::to_string(c.opt.memory_limit >> 20) + " MiB of Lua heap)";
      if (c.last_line > 0) msg = c.last_source + ":" + std::to_string(c.last_line) + ": " + msg;
    }
  } else if (c.fatal == Fatal::Instructions || c.fatal == Fatal::Cancel) {
    msg = c.fatal_msg;
  }
  return make_error(c, msg);
}

int setup(lua_State* L) {  // [bound scene (light userdata) or nil]
  dem::Scene* bound = static_cast<dem::Scene*>(lua_touserdata(L, 1));
  open_sandbox(L);
  if (bound) {
    SceneBox* box = push_scene_box(L);
    box->scene = std::shared_ptr<dem::Scene>(bound, [](dem::Scene*) {});  // not owned
    lua_setglobal(L, "scene");
  }
  return 0;
}

ScriptResult run_chunk(const std::string& code, const std::string& chunkname,
                       const ScriptOptions& opt, dem::Scene* bound) {
  Context c;  // declared before the state: it outlives it
  c.opt = opt;
  c.main_chunk = chunk_name(chunkname);
  c.script_dir = folder_of(c.main_chunk);
  std::unique_ptr<lua_State, StateCloser> state(lua_newstate(allocate, &c));
  lua_State* L = state.get();
  if (!L) throw ScriptError("cannot create a Lua state (memory limit too small?)");
  *static_cast<Context**>(lua_getextraspace(L)) = &c;

  lua_pushcfunction(L, message_handler);  // [msgh]
  lua_pushcfunction(L, guarded<setup>);
  lua_pushlightuserdata(L, bound);
  if (lua_pcall(L, 1, 0, 1) != LUA_OK)
    throw ScriptError(std::string("cannot set up the Lua sandbox: ") + lua_tostring(L, -1));

  int status =
      luaL_loadbufferx(L, code.data(), code.size(), c.main_chunk.c_str(), "t");  // [msgh, f]
  if (status != LUA_OK) throw error_from_status(L, c, status);
  c.instructions = 0;
  install_hook(L);
  status = lua_pcall(L, 0, 1, 1);  // [msgh, result]
  // The hook stays: finalizers the script left run at lua_close, and it stops them there.

  ScriptResult res;
  res.ran = c.ran;
  if (status != LUA_OK) {
    if (c.fatal != Fatal::Cap) throw error_from_status(L, c, status);
    res.stopped_at_cap = true;
    res.simulation = c.stop_sim;
  } else if (const SceneBox* sb = test_scene(L, -1)) {
    res.kind = ScriptResult::Kind::Scene;
    res.scene = sb->scene;
    res.duration = sb->duration;
    res.file = sb->file, res.scene_line = sb->line;
  } else if (const SimBox* sim = test_sim(L, -1)) {
    res.kind = ScriptResult::Kind::Simulation;
    res.simulation = sim->sim;
  } else {
    res.simulation = c.last_run;
  }
  if (res.simulation && !res.scene)
    res.scene = std::make_shared<dem::Scene>(res.simulation->scene());
  if (res.file.empty()) res.file = c.main_chunk.substr(1);
  return res;
}

}  // namespace

ScriptError scene_error(const ScriptResult& r, const dem::SceneError& e) {
  std::string msg = e.what();
  if (!e.key.empty()) msg += " (key '" + e.key + "')";
  ScriptError err(r.scene_line > 0 ? r.file + ":" + std::to_string(r.scene_line) + ": " + msg
                                   : (r.file.empty() ? msg : r.file + ": " + msg));
  err.file = r.file, err.line = r.scene_line, err.message = msg;
  return err;
}

ScriptResult run_file(const std::string& path, const ScriptOptions& opt) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    ScriptError e("cannot open " + path);
    e.file = path, e.message = e.what();
    throw e;
  }
  std::stringstream ss;
  ss << f.rdbuf();
  return run_chunk(ss.str(), "@" + path, opt, nullptr);
}

ScriptResult run_string(const std::string& code, const std::string& chunkname,
                        const ScriptOptions& opt) {
  return run_chunk(code, chunkname, opt, nullptr);
}

void run_on_scene(const std::string& code, const std::string& chunkname, dem::Scene& scene,
                  const ScriptOptions& opt) {
  dem::Scene work = scene;  // all or nothing: a failing script leaves the scene as it was
  run_chunk(code, chunkname, opt, &work);
  scene = std::move(work);
}

}  // namespace sand::lua
