// Probes from Lua: scene:station/track/front/segregation fill the scene's ProbeSpecs, bad
// arguments are errors naming FILE:LINE and the key, and sim:probe returns what the engine
// measures (a free-falling tracked disc, checked against the analytic path).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "script_runner.hpp"

using sand::lua::ScriptError;
using sand::lua::ScriptOptions;
using sand::lua::ScriptResult;

namespace {
ScriptOptions options(std::vector<std::string>* printed = nullptr) {
  ScriptOptions o;
  o.scripts_dir = SAND_SCRIPTS_DIR;
  if (printed) o.print = [printed](const std::string& s) { printed->push_back(s); };
  return o;
}
std::string error_of(const std::string& code) {
  try {
    sand::lua::run_string(code, "scene.lua", options());
  } catch (const ScriptError& e) {
    return e.what();
  }
  FAIL("no error from: " << code);
  return "";
}
const std::string kHead =
    "local scene = sand.scene { gravity = {0, -10}, dt = 1e-4 }\n"
    "local rock = scene:material { density = 2650, kn = 1e6 }\n"
    "local d = scene:disc { x = 0, y = 1, radius = 0.01, velocity = {2, 3} }\n";
}  // namespace

TEST_CASE("probe declarations reach the scene", "[lua][probes]") {
  const ScriptResult r = sand::lua::run_string(
      kHead +
          "scene:station { name = 's', from = {1, 0}, to = {1, 0.5}, layer = 0.01 }\n"
          "scene:track { id = {d} }\n"
          "scene:front { percentile = 0.9 }\n"
          "scene:segregation { bands = 4, every = 7 }\n"
          "return scene\n",
      "scene.lua", options());
  REQUIRE(r.kind == ScriptResult::Kind::Scene);
  const dem::ProbeSpecs& p = r.scene->probes;
  REQUIRE(p.stations.size() == 1);
  CHECK(p.stations[0].name == "s");
  CHECK(p.stations[0].layer == 0.01);
  CHECK(p.tracked == std::vector<int>{0});
  CHECK(p.front);
  CHECK(p.front_spec.percentile == 0.9);
  CHECK(p.segregation_spec.bands == 4);
  CHECK(p.every == 7);
}

TEST_CASE("bad probe arguments name the line and the key", "[lua][probes]") {
  std::string e = error_of(kHead + "scene:track { id = 5 }\n");
  CHECK(e.find("scene.lua:4:") != std::string::npos);
  CHECK(e.find("'id'") != std::string::npos);
  e = error_of(kHead + "scene:station { name = 's', from = {0, 0}, to = {0, 0} }\n");
  CHECK(e.find("scene.lua:4:") != std::string::npos);
  CHECK(e.find("'to'") != std::string::npos);
  e = error_of(kHead + "scene:station { name = 's', from = {0, 0}, to = {0, 1}, widht = 1 }\n");
  CHECK(e.find("widht") != std::string::npos);
  e = error_of(kHead + "local sim = scene:simulate()\nlocal x = sim:probe('nothere')\n");
  CHECK(e.find("scene.lua:5:") != std::string::npos);
  CHECK(e.find("nothere") != std::string::npos);
}

TEST_CASE("sim:probe follows a tracked disc in free fall", "[lua][probes]") {
  std::vector<std::string> out;
  sand::lua::run_string(
      kHead +
          "scene:track { id = d }\n"
          "local sim = scene:simulate()\n"
          "sim:run { steps = 5000 }\n"
          "local p = sim:probe(d)\n"
          "print(string.format('%.12f %.12f %.12f %d', p.time, p.x, p.y, p.samples))\n"
          "print(sim:probes()[1])\n",
      "scene.lua", options(&out));
  REQUIRE(out.size() == 2);
  double t = 0, x = 0, y = 0;
  int n = 0;
  REQUIRE(std::sscanf(out[0].c_str(), "%lf %lf %lf %d", &t, &x, &y, &n) == 4);
  CHECK(t == Approx(0.5));
  CHECK(x == Approx(2 * t).margin(1e-9));
  CHECK(y == Approx(1 + 3 * t - 5 * t * t).margin(1e-9));
  CHECK(n == 5000 / 20 + 1);  // every ~2 ms: 20 steps of 1e-4 s
  CHECK(out[1] == "track-0");
}
