// Scene -> Lua writer: a written scene loads back (through the same loader as sand-run and the
// workbench) to the identical scene, field by field and bit for bit, and writing it again gives
// the same text; every kind of object and setting is covered, numbers are the shortest exact
// text, and sand-run runs a written scene.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "model/polygon_spec.hpp"
#include "model/scene_compare.hpp"
#include "scene_writer.hpp"
#include "script_runner.hpp"

using sand::lua::lua_number;
using sand::lua::write_scene_lua;

namespace {

sand::lua::ScriptOptions options() {
  sand::lua::ScriptOptions o;
  o.scripts_dir = SAND_SCRIPTS_DIR;
  o.steps_left = [](const dem::Simulation&) -> std::uint64_t { return 0; };  // never run
  return o;
}

dem::Scene load(const std::string& code) {
  const sand::lua::ScriptResult r = sand::lua::run_string(code, "written.lua", options());
  REQUIRE(r.kind == sand::lua::ScriptResult::Kind::Scene);
  return *r.scene;
}

std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// A scene with every kind of object and every setting away from its default, and numbers that
// have no short decimal form.
dem::Scene everything() {
  dem::Scene s;
  s.settings.gravity = {0.1 + 0.2, -9.81};
  s.settings.dt = 1.0 / 3.0 * 1e-5;
  s.settings.dt_safety = 0.15;
  s.settings.thickness = 0.02;
  s.settings.damping = dem::DampingKind::Local;
  s.settings.damping_value = 0.7;
  s.settings.search = dem::SearchMethod::Grid;
  s.settings.domain = dem::Box{{-2, -1}, {5, std::sqrt(2.0)}};
  s.settings.seed = 12345;
  s.settings.margin = 1e-3 / 7;
  s.settings.reorder_every = 500;
  dem::Material rock;
  rock.name = "rock", rock.density = 2650, rock.kn = 1e6, rock.friction = 0.5;
  rock.restitution = 0.5;
  s.add_material(rock);
  dem::Material clay;
  clay.name = "wet \"clay\"";  // not an identifier: a variable name is made up
  clay.density = 1800.0 / 7, clay.kn = 3e5, clay.kt = 1e5 / 3, clay.friction = 0.3;
  clay.restitution = 0.2, clay.rolling = 0.05, clay.cohesion = 12.5, clay.rolling_damping = 0.3;
  s.add_material(clay);
  dem::Material end;  // a Lua keyword as a name
  end.name = "end", end.density = 1000, end.kn = 2e5;
  s.add_material(end);

  dem::WallSpec seg;
  seg.points = {{-1, 0}, {3, -1.0 / 3}};
  seg.velocity = {0.25, 0};
  seg.remove_at = 0.3;
  s.add_wall(seg);
  dem::WallSpec poly;
  poly.kind = dem::WallKind::Polyline;
  poly.points = {{0, 1}, {0, 0}, {2, -0.5}, {4, -0.5}};
  poly.material = 1;
  s.add_wall(poly);
  dem::WallSpec box = poly;
  box.closed = true;
  box.points = {{5, 0}, {6, 0}, {6, 1}, {5, 1}};
  box.material = 2;
  s.add_wall(box);
  dem::WallSpec arc;
  arc.kind = dem::WallKind::Arc;
  arc.center = {1, 2}, arc.radius = 0.75, arc.from_deg = 180, arc.to_deg = 360;
  s.add_wall(arc);
  dem::WallSpec natural;
  natural.kind = dem::WallKind::Spline;
  natural.points = {{0, 0}, {1, 0.3}, {2, -0.1}, {3.5, 0.2}};
  natural.max_curvature = 0.1;
  s.add_wall(natural);
  dem::WallSpec clamped = natural;
  clamped.boundary.natural = false;
  clamped.boundary.start_angle_deg = -30, clamped.boundary.end_angle_deg = 12.5;
  clamped.max_curvature = 0.25;
  clamped.velocity = {0, -0.01};
  s.add_wall(clamped);

  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    dem::BlockSpec b;
    b.position = {u(rng), u(rng)};
    b.radius = 0.01 + 0.01 * u(rng);
    b.material = k % 3;
    if (k % 4 == 1) b.velocity = {u(rng) - 0.5, -u(rng)};
    if (k % 5 == 2) b.spin = 10 * u(rng);
    if (k % 6 == 3) b.angle = u(rng);
    if (k % 7 == 4) b.density = 2000 + u(rng);
    s.add_block(b);
  }
  dem::BlockSpec p;
  p.kind = dem::BlockKind::Polygon;
  p.vertices = {{2, 2}, {2.1, 2.0 + 1.0 / 3}, {1.9, 2.2}, {1.85, 2.05}};
  REQUIRE(dem::set_polygon_geometry(p).empty());
  p.velocity = {1, 0}, p.spin = -2, p.angle = 0.1, p.material = 1;
  s.add_block(p);
  return s;
}

// A scene with a pore fluid and every kind of probe (gravity along -y, as a fluid needs).
dem::Scene with_fluid_and_probes() {
  dem::Scene s = everything();
  s.settings.gravity = {0, -9.7};
  dem::FluidSpec f;  // the effects and probes a scene calls for are saved too
  f.level = 0.4, f.density = 1100, f.viscosity = 2e-3, f.velocity = {0.1, 0};
  f.drag = dem::DragLaw::Combined, f.cd = 0.9, f.linear = 10.0 / 3;
  s.fluid = f;
  dem::StationSpec st;
  st.name = "x1", st.from = {1, 0}, st.to = {1, 0.5}, st.width = 0.04, st.layer = 0.02;
  s.probes.stations.push_back(st);
  st.name = "x2", st.from = {2, -0.5}, st.to = {2.1, 0.2}, st.width = 0, st.layer = 0;
  s.probes.stations.push_back(st);
  s.probes.tracked = {3, 17, 40};
  s.probes.front = true;
  s.probes.front_spec.origin = {-1, 0}, s.probes.front_spec.direction = {1, 0};
  s.probes.front_spec.percentile = 0.9, s.probes.front_spec.bin = 0.05;
  s.probes.segregation = true;
  s.probes.segregation_spec.split = 0.015, s.probes.segregation_spec.bands = 6;
  s.probes.every = 50;
  return s;
}

}  // namespace

TEST_CASE("numbers are written in the shortest text that reads back exactly", "[writer]") {
  CHECK(lua_number(0.1) == "0.1");
  CHECK(lua_number(2650) == "2650");
  CHECK(lua_number(1e-5) == "1e-05");
  CHECK(lua_number(0.1 + 0.2) == "0.30000000000000004");
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 10000; ++k) {
    const double v = u(rng) * std::pow(10.0, static_cast<int>(k % 40) - 20);
    REQUIRE(std::strtod(lua_number(v).c_str(), nullptr) == v);
  }
}

TEST_CASE("write -> load gives the identical scene, and write again the identical text",
          "[writer]") {
  const dem::Scene s = everything();
  const std::string text = write_scene_lua(s, "everything");
  const dem::Scene back = load(text);
  INFO(text);
  CHECK(dem::scene_difference(s, back) == "");
  CHECK(write_scene_lua(back, "everything") == text);
  // The comparison is not blind: one changed bit is found and named.
  dem::Scene other = back;
  other.blocks[17].radius = std::nextafter(other.blocks[17].radius, 1.0);
  CHECK(dem::scene_difference(s, other).rfind("blocks[17].radius", 0) == 0);
  other = back;
  other.walls[5].boundary.end_angle_deg += 1e-9;
  CHECK(dem::scene_difference(s, other).rfind("walls[5].boundary.end_angle", 0) == 0);
}

TEST_CASE("a pore fluid and the probes are saved and read back identically", "[writer]") {
  const dem::Scene s = with_fluid_and_probes();
  const std::string text = write_scene_lua(s, "fluid and probes");
  const dem::Scene back = load(text);
  INFO(text);
  CHECK(dem::scene_difference(s, back) == "");
  CHECK(write_scene_lua(back, "fluid and probes") == text);
  dem::Scene other = back;  // not blind to them either
  other.fluid->cd = std::nextafter(other.fluid->cd, 2.0);
  CHECK(dem::scene_difference(s, other).rfind("fluid.cd", 0) == 0);
  other = back;
  other.probes.stations[1].to.y += 1e-9;
  CHECK(dem::scene_difference(s, other).rfind("probes.stations[1].to.y", 0) == 0);
  other = back;
  other.probes.tracked.pop_back();
  CHECK(dem::scene_difference(s, other).rfind("probes.tracked.size", 0) == 0);
}

TEST_CASE("the examples round-trip through the writer", "[writer]") {
  // Scene-returning examples (the self-driving ones stop at their first sim:run: the scene
  // they built is what is written).
  for (const char* name : {"spline_channel.lua", "rockfall.lua", "column_collapse.lua"}) {
    INFO(name);
    const std::string path = std::string(SAND_EXAMPLES_DIR) + "/" + name;
    const sand::lua::ScriptResult r = sand::lua::run_file(path, options());
    REQUIRE(r.scene);
    const std::string text = write_scene_lua(*r.scene);
    const dem::Scene back = load(text);
    const std::string text2 = write_scene_lua(back);
    CHECK(text2 == text);
    CHECK(dem::scene_difference(*r.scene, back) == "");
    CHECK(dem::scene_difference(back, load(text2)) == "");
  }
}

TEST_CASE("sand-run runs a written scene", "[writer]") {
  const auto dir = std::filesystem::temp_directory_path() / "sand_writer_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "written.lua").string();
  {
    std::ofstream f(path);
    f << write_scene_lua(everything());
  }
  const std::string cmd = std::string(SAND_RUN) + " " + path + " --steps 20 --quiet --out " +
                          (dir / "out").string() + " > " + (dir / "log.txt").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  INFO(read((dir / "log.txt").string()));
  CHECK(rc == 0);
  CHECK(read((dir / "out" / "stats.csv").string()).find("time,steps") == 0);
  std::filesystem::remove_all(dir);
}
