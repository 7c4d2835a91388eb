// Bad inputs, table-driven: each scene script below is wrong in one way (a wrong type, a
// negative radius, NaN or inf, a missing or unknown key, an empty or non-convex polygon, a
// zero-length wall, dt above critical, a bad damping kind or search method, a syntax or a
// runtime error, ...). Each goes through the real loader (lua::run_file, then the engine for a
// returned scene, as sand-run does) and through the sand-run binary. Each must give a clear
// error that names the file, the line of the call and the key; nothing crashes; sand-run exits
// with status 1 and prints the loader's message. Bad command lines exit with status 2 and name
// the flag.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "cli_helpers.hpp"
#include "script_runner.hpp"

using test::quote;

namespace {

struct Case {
  const char* name;
  std::string script;
  int line;          // the line the message must name (0: none, the file alone)
  const char* key;   // the key it must name ("" when there is none)
  const char* what;  // a fragment of the message ("" to check file, line and key only)
};

const std::string H =  // two lines: the bad call below is on line 3
    "local scene = sand.scene {}\nlocal rock = scene:material { density = 2650, kn = 1e6 }\n";
const std::string D =
    H + "scene:disc { x = 0, y = 0, radius = 0.01 }\nlocal sim = scene:simulate()\n";

const std::vector<Case>& cases() {
  static const std::vector<Case> table = {
      // Blocks: types, signs, NaN/inf, missing and unknown keys.
      {"disc_radius_string", H + "scene:disc { x = 0, y = 0, radius = \"big\" }\n", 3, "radius",
       "must be a number, not a string"},
      {"disc_negative_radius", H + "scene:disc { x = 0, y = 0, radius = -0.01 }\n", 3, "radius",
       "> 0"},
      {"disc_zero_radius", H + "scene:disc { x = 0, y = 0, radius = 0 }\n", 3, "radius", "> 0"},
      {"disc_nan_x", H + "scene:disc { x = 0/0, y = 0, radius = 0.01 }\n", 3, "x", "finite"},
      {"disc_inf_y", H + "scene:disc { x = 0, y = math.huge, radius = 0.01 }\n", 3, "y", "finite"},
      {"disc_nan_radius", H + "scene:disc { x = 0, y = 0, radius = 0/0 }\n", 3, "radius", ""},
      {"disc_missing_radius", H + "scene:disc { x = 0, y = 0 }\n", 3, "radius", "missing key"},
      {"disc_missing_x", H + "scene:disc { y = 0, radius = 0.01 }\n", 3, "x", "missing key"},
      {"disc_unknown_key", H + "scene:disc { x = 0, y = 0, radius = 0.01, velocty = {0, 0} }\n", 3,
       "velocty", "did you mean 'velocity'?"},
      {"disc_velocity_three",
       H + "scene:disc { x = 0, y = 0, radius = 0.01, velocity = {0, 0, 0} }\n", 3, "velocity",
       "pair of numbers"},
      {"disc_velocity_nan", H + "scene:disc { x = 0, y = 0, radius = 0.01, velocity = {0/0, 0} }\n",
       3, "velocity", "finite"},
      {"disc_spin_string", H + "scene:disc { x = 0, y = 0, radius = 0.01, spin = \"fast\" }\n", 3,
       "spin", "must be a number"},
      {"disc_material_name", H + "scene:disc { x = 0, y = 0, radius = 0.01, material = \"mud\" }\n",
       3, "material", "no material named 'mud'"},
      {"disc_material_id", H + "scene:disc { x = 0, y = 0, radius = 0.01, material = 7 }\n", 3,
       "material", "no material with id 7"},
      {"disc_not_a_table", H + "scene:disc(3)\n", 3, "", "expects a table"},
      {"disc_positional", H + "scene:disc { 0, 0, 0.01 }\n", 3, "", "named values"},
      {"disc_before_material",
       "local scene = sand.scene {}\n\nscene:disc { x = 0, y = 0, radius = 0.01 }\n", 3, "",
       "no material yet"},
      // Materials.
      {"material_missing_density", "local scene = sand.scene {}\nscene:material { kn = 1e6 }\n", 2,
       "density", "missing key"},
      {"material_missing_kn", "local scene = sand.scene {}\nscene:material { density = 1000 }\n", 2,
       "kn", "missing key"},
      {"material_negative_density",
       "local scene = sand.scene {}\nscene:material { density = -1, kn = 1e6 }\n", 2, "density",
       "> 0"},
      {"material_nan_kn",
       "local scene = sand.scene {}\nscene:material { density = 1000, kn = 0/0 }\n", 2, "kn",
       "> 0"},
      {"material_negative_friction",
       "local scene = sand.scene {}\nscene:material { density = 1000, kn = 1e6, friction = -0.1 "
       "}\n",
       2, "friction", ">= 0"},
      {"material_restitution_above_1",
       "local scene = sand.scene {}\nscene:material { density = 1000, kn = 1e6, restitution = 1.5 "
       "}\n",
       2, "restitution", "(0, 1]"},
      {"material_unknown_key",
       "local scene = sand.scene {}\nscene:material { density = 1000, kn = 1e6, frictoin = 0.3 }\n",
       2, "frictoin", "did you mean 'friction'?"},
      {"material_name_table",
       "local scene = sand.scene {}\nscene:material { name = {}, density = 1, kn = 1 }\n", 2,
       "name", "must be a string"},
      {"material_duplicate_name",
       "local scene = sand.scene {}\nscene:material { name = 'a', density = 1, kn = 1 }\n"
       "scene:material { name = 'a', density = 1, kn = 1 }\n",
       3, "name", "exists already"},
      // Scene settings.
      {"scene_gravity_string", "local scene = sand.scene { gravity = \"down\" }\n", 1, "gravity",
       "pair of numbers"},
      {"scene_gravity_nan", "local scene = sand.scene { gravity = {0, 0/0} }\n", 1, "gravity",
       "finite"},
      {"scene_dt_negative", "local scene = sand.scene { dt = -1 }\n", 1, "dt", "> 0"},
      {"scene_dt_safety_2", "local scene = sand.scene { dt_safety = 2 }\n", 1, "dt_safety",
       "(0, 1]"},
      {"scene_thickness_zero", "local scene = sand.scene { thickness = 0 }\n", 1, "thickness",
       "> 0"},
      {"scene_damping_kind", "local scene = sand.scene { damping = { kind = \"strong\" } }\n", 1,
       "kind", "\"local\""},
      {"scene_damping_alpha",
       "local scene = sand.scene { damping = { kind = \"local\", alpha = 1.5 } }\n", 1, "alpha",
       "< 1"},
      {"scene_damping_wrong_key",
       "local scene = sand.scene { damping = { kind = \"local\", c = 3 } }\n", 1, "c",
       "does not apply"},
      {"scene_damping_number", "local scene = sand.scene { damping = 3 }\n", 1, "damping",
       "not a number"},
      {"scene_search_method", "local scene = sand.scene { search = \"octree\" }\n", 1, "search",
       "\"nbs\""},
      {"scene_domain_three", "local scene = sand.scene { domain = {0, 0, 1} }\n", 1, "domain",
       "4 numbers"},
      {"scene_domain_inverted", "local scene = sand.scene { domain = {1, 1, 0, 0} }\n", 1, "domain",
       "x1 > x0"},
      {"scene_seed_fraction", "local scene = sand.scene { seed = 1.5 }\n", 1, "seed", "integer"},
      {"scene_unknown_key", "local scene = sand.scene { gravty = {0, -9.81} }\n", 1, "gravty",
       "did you mean 'gravity'?"},
      // Walls.
      {"segment_zero_length", H + "scene:segment { from = {0, 0}, to = {0, 0} }\n", 3, "to",
       "zero length"},
      {"segment_missing_to", H + "scene:segment { from = {0, 0} }\n", 3, "to", "missing key"},
      {"segment_nan", H + "scene:segment { from = {0, 0}, to = {0/0, 1} }\n", 3, "points",
       "finite"},
      {"polyline_one_point", H + "scene:polyline { points = {{0, 0}} }\n", 3, "points",
       "two points"},
      {"polyline_repeated_point", H + "scene:polyline { points = {{0, 0}, {0, 0}} }\n", 3, "points",
       "coincide"},
      {"polyline_bad_point", H + "scene:polyline { points = {{0, 0}, {1}} }\n", 3, "points",
       "point 2"},
      {"polyline_closed_string",
       H + "scene:polyline { points = {{0, 0}, {1, 0}, {1, 1}}, closed = \"yes\" }\n", 3, "closed",
       "true or false"},
      {"arc_negative_radius", H + "scene:arc { center = {0, 0}, radius = -1, from = 0, to = 90 }\n",
       3, "radius", "> 0"},
      {"arc_zero_sweep", H + "scene:arc { center = {0, 0}, radius = 1, from = 90, to = 90 }\n", 3,
       "to", "zero sweep"},
      {"spline_one_point", H + "scene:spline { points = {{0, 0}} }\n", 3, "points", ""},
      {"spline_boundary",
       H + "scene:spline { points = {{0, 0}, {1, 1}, {2, 0}}, boundary = \"loose\" }\n", 3,
       "boundary", "natural"},
      {"spline_curvature",
       H + "scene:spline { points = {{0, 0}, {1, 1}, {2, 0}}, max_curvature = -1 }\n", 3,
       "max_curvature", "> 0"},
      {"wall_far_too_long",  // found by fuzz_checkpoint: billions of pieces (a slanted line
                             // is cut about a cell long; a horizontal one stays one piece)
       H + "scene:segment { from = {-1e9, -1e9}, to = {1e9, 1e9} }\nscene:disc { x = 0, y = 0.01, "
           "radius = 0.001 }\n"
           "local sim = scene:simulate()\n",
       5, "points", "pieces"},
      {"arc_far_too_long",
       H + "scene:arc { center = {0, 0}, radius = 1e9, from = 0, to = 180 }\n"
           "scene:disc { x = 0, y = 0.01, radius = 0.001 }\nlocal sim = scene:simulate()\n",
       5, "radius", "pieces"},
      // Polygons (validated at the scene:polygon call).
      {"polygon_empty", H + "scene:polygon { vertices = {} }\n", 3, "vertices", ""},
      {"polygon_two_vertices", H + "scene:polygon { vertices = {{0, 0}, {1, 0}} }\n", 3, "vertices",
       ""},
      {"polygon_non_convex",
       H + "scene:polygon { vertices = {{0, 0}, {2, 0}, {1, 0.5}, {2, 2}, {0, 2}} }\n", 3,
       "vertices", ""},
      {"polygon_self_crossing",
       H + "scene:polygon { vertices = {{0, 0}, {1, 1}, {1, 0}, {0, 1}} }\n", 3, "vertices", ""},
      {"polygon_collinear", H + "scene:polygon { vertices = {{0, 0}, {1, 0}, {2, 0}} }\n", 3,
       "vertices", ""},
      {"polygon_nan_vertex", H + "scene:polygon { vertices = {{0, 0}, {1, 0}, {0/0, 1}} }\n", 3,
       "vertices", ""},
      {"polygon_missing_vertices", H + "scene:polygon { }\n", 3, "vertices", "missing key"},
      // Generation.
      {"generate_no_scene", H + "sand.generate { region = {0, 0, 1, 1}, radius = 0.01 }\n", 3,
       "scene", "missing key"},
      {"generate_negative_radius",
       H + "sand.generate { scene = scene, region = {0, 0, 1, 1}, radius = -0.01 }\n", 3, "radius",
       "> 0"},
      {"generate_min_above_max",
       H + "sand.generate { scene = scene, region = {0, 0, 1, 1}, radius = {min = 0.02, max = "
           "0.01} }\n",
       3, "radius", "min <= max"},
      {"generate_layout",
       H + "sand.generate { scene = scene, region = {0, 0, 1, 1}, radius = 0.01, layout = "
           "\"random\" }\n",
       3, "layout", "\"dense\""},
      {"generate_unknown_key",
       H + "sand.generate { scene = scene, region = {0, 0, 1, 1}, radius = 0.01, sed = 1 }\n", 3,
       "sed", "did you mean 'seed'?"},
      // The time step.
      {"dt_above_critical",
       "local scene = sand.scene { dt = 0.01 }\nscene:material { density = 2650, kn = 1e6 }\n"
       "scene:disc { x = 0, y = 0, radius = 0.01 }\nlocal sim = scene:simulate()\n",
       4, "dt", "above the critical time step"},
      {"dt_above_critical_returned",  // the engine's error, at the sand.scene line
       "local scene = sand.scene { dt = 0.01 }\nscene:material { density = 2650, kn = 1e6 }\n"
       "scene:disc { x = 0, y = 0, radius = 0.01 }\nreturn scene\n",
       1, "dt", "above the critical time step"},
      // Running.
      {"run_negative_steps", D + "sim:run { steps = -5 }\n", 5, "steps", ">= 0"},
      {"run_time_and_steps", D + "sim:run { steps = 5, time = 1 }\n", 5, "", "one of"},
      {"run_unknown_key", D + "sim:run { step = 5 }\n", 5, "step", "did you mean 'steps'?"},
      {"run_time_nan", D + "sim:run { time = 0/0 }\n", 5, "time", ">= 0"},
      {"remove_missing_wall", D + "sim:remove_wall(42)\n", 5, "id", "no wall with id 42"},
      {"checkpoint_absolute_path", D + "sim:write_checkpoint(\"/tmp/x.sandck\")\n", 5, "",
       "must be relative"},
      {"checkpoint_dotdot", D + "sim:write_checkpoint(\"../x.sandck\")\n", 5, "", "'..'"},
      {"read_missing_checkpoint", "\nlocal sim = sand.read_checkpoint(\"nope.sandck\")\n", 2, "",
       "cannot open"},
      {"read_script_as_checkpoint",
       "\n\nlocal sim = sand.read_checkpoint(\"read_script_as_checkpoint.lua\")\n", 3, "",
       "not a SAND checkpoint"},
      // Lua errors.
      {"syntax_unclosed", "local scene = sand.scene {\nscene:material { density = 1 }\n", 3, "",
       "expected"},
      {"syntax_symbol", "local x = = 1\n", 1, "", "unexpected symbol"},
      {"runtime_index_nil", "local scene = sand.scene {}\nlocal t = nil\nt.x = 1\n", 3, "",
       "index a nil value"},
      {"runtime_error_call", "local scene = sand.scene {}\n\nerror(\"my own message\")\n", 3, "",
       "my own message"},
      {"runtime_error_table", "\nerror({})\n", 2, "", "a table value"},
      {"runtime_call_number", "local f = 3\n\nf()\n", 3, "", "call a number value"},
      {"require_missing", "\n\nlocal m = require \"no_such_module\"\n", 3, "", "not found"},
      {"binary_chunk", "\x1bLua\x54\x00garbage", 0, "", "binary chunk"},
  };
  return table;
}

// The loader's verdict on a script, as sand-run reaches it: run the script, then build the
// simulation of a returned scene. Empty if everything was accepted.
std::string loader_error(const std::string& path, const test::Dir& d) {
  sand::lua::ScriptOptions opt;
  opt.scripts_dir = SAND_SCRIPTS_DIR;
  opt.out_dir = d / "loader_out";
  opt.print = [](const std::string&) {};
  try {
    const sand::lua::ScriptResult r = sand::lua::run_file(path, opt);
    if (r.kind == sand::lua::ScriptResult::Kind::Scene) {
      try {
        dem::Simulation sim(*r.scene);
      } catch (const dem::SceneError& e) {
        return sand::lua::scene_error(r, e).what();
      }
    }
  } catch (const sand::lua::ScriptError& e) {
    return e.what();
  }
  return {};
}

std::string first_line(const std::string& s) {
  return s.substr(0, s.find('\n'));
}

}  // namespace

TEST_CASE("bad inputs: each names the file, the line and the key; sand-run exits 1",
          "[bad_inputs]") {
  REQUIRE(cases().size() >= 40);
  test::Dir d("bad_inputs");
  for (const Case& c : cases()) {
    INFO("case " << c.name);
    const std::string path = d.file(std::string(c.name) + ".lua", c.script);
    const std::string head = c.line > 0 ? path + ":" + std::to_string(c.line) + ": " : path + ": ";
    const std::string key = std::string("'") + c.key + "'";

    const std::string msg = loader_error(path, d);
    INFO("loader: " << msg);
    REQUIRE(!msg.empty());
    CHECK(msg.rfind(head, 0) == 0);
    if (*c.key) CHECK(msg.find(key) != std::string::npos);
    CHECK(msg.find(c.what) != std::string::npos);

    const test::RunResult r =
        test::sand_run(d, quote(path) + " --steps 5 -q --out " + quote(d / "out"));
    INFO("sand-run: status " << r.status << ", stderr " << r.err);
    CHECK(r.status == 1);
    CHECK(first_line(r.err) == msg);
  }
}

TEST_CASE("bad command lines: sand-run exits 2 and names the flag", "[bad_inputs][cli]") {
  test::Dir d("bad_flags");
  const std::string ok =
      quote(d.file("ok.lua", H + "scene:disc { x = 0, y = 0, radius = 0.01 }\nreturn scene\n"));
  const std::string ck_path = d.file("not_a_checkpoint.sandck", "hello"), ck = quote(ck_path);
  const std::pair<std::string, const char*> flags[] = {
      {ok + " --bogus", "--bogus"},
      {ok + " --every 0", "--every: expected a whole number >= 1, not '0'"},
      {ok + " --every 1.5", "--every: expected a whole number >= 1, not '1.5'"},
      {ok + " --steps -3", "--steps: expected a whole number >= 0, not '-3'"},
      {ok + " --time abc", "--time: expected a time in seconds > 0, not 'abc'"},
      {ok + " --time -1", "--time: expected a time in seconds > 0, not '-1'"},
      {ok + " --time inf", "--time: expected a time in seconds > 0, not 'inf'"},
      {ok + " --threads x", "--threads: expected a whole number >= 0, not 'x'"},
      {ok + " --time 1 --steps 5", "--time excludes --steps"},
      {ok + " --out", "--out"},
      {ok + " --checkpoint-every 0", "--checkpoint-every: expected a whole number >= 1, not '0'"},
      {ok + " extra.lua", "extra.lua"},
      {"", "give a scene script"},
      {quote(d / "missing.lua"), "missing.lua"},
      {quote(d.path.string()), "directory"},
      {"--restart " + quote(d / "missing.sandck") + " --steps 3", "missing.sandck"},
      {"--restart " + ck, "--restart needs --steps N or --time T"},
      {ok + " --restart " + ck + " --steps 3", "excludes"},
      {ok, "--time T or --steps N"},  // a returned scene without a duration
  };
  for (const auto& [args, what] : flags) {
    INFO("sand-run " << args);
    const test::RunResult r = test::sand_run(d, "-q " + args);
    INFO("stderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(what) != std::string::npos);
  }
  // A damaged checkpoint given to --restart is bad input, not a bad command line: status 1.
  const test::RunResult r = test::sand_run(d, "--restart " + ck + " --steps 3 -q");
  CHECK(r.status == 1);
  CHECK(r.err.rfind(ck_path + ": not a SAND checkpoint", 0) == 0);
}
