// Scene scripts: every key of SCENE-API.md lands in the right dem::Scene field, mistakes are
// named, sand.generate packs without overlaps and by seed, and the simulation type works.
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "model/generate.hpp"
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

dem::Scene scene_of(const std::string& code) {
  const ScriptResult r = sand::lua::run_string(code, "scene.lua", options());
  REQUIRE(r.kind == ScriptResult::Kind::Scene);
  return *r.scene;
}

ScriptError error_of(const std::string& code) {
  try {
    sand::lua::run_string(code, "scene.lua", options());
  } catch (const ScriptError& e) {
    return e;
  }
  FAIL("no error from: " << code);
  return ScriptError("");
}

const std::string kHead =
    "local scene = sand.scene {}\nlocal rock = scene:material { density = 2650, kn = 1e6 }\n";

// Smallest gap between two discs (negative: overlap) and whether all lie inside `box`.
struct Packing {
  double min_gap = 1e300;
  bool inside = true;
};
Packing check_packing(const dem::Scene& s, dem::Box box, std::size_t first = 0) {
  Packing p;
  const auto& B = s.blocks;
  for (std::size_t i = first; i < B.size(); ++i) {
    const double r = B[i].radius;
    const dem::Vec2 c = B[i].position;
    const double tol = 1e-12;
    if (c.x - r < box.lo.x - tol || c.x + r > box.hi.x + tol || c.y - r < box.lo.y - tol ||
        c.y + r > box.hi.y + tol)
      p.inside = false;
    for (std::size_t j = 0; j < B.size(); ++j) {
      if (j == i) continue;
      const double d = dem::norm(B[j].position - c) - r - B[j].radius;
      p.min_gap = std::min(p.min_gap, d);
    }
  }
  return p;
}

double area_fraction(const dem::Scene& s, dem::Box box) {
  double a = 0.0;
  for (const auto& b : s.blocks) a += dem::kPi * b.radius * b.radius;
  return a / ((box.hi.x - box.lo.x) * (box.hi.y - box.lo.y));
}

}  // namespace

TEST_CASE("sand.scene keys set the scene's settings", "[lua][scene]") {
  const ScriptResult r = sand::lua::run_string(R"(
    return sand.scene { gravity = {1, -5}, dt = 1e-6, dt_safety = 0.3, thickness = 0.02,
                        damping = { kind = "viscous", c = 2.5 }, search = "grid",
                        domain = {-1, -2, 3, 4}, seed = 42, margin = 0.001, duration = 1.5 }
  )",
                                               "scene.lua", options());
  REQUIRE(r.kind == ScriptResult::Kind::Scene);
  const dem::Settings& s = r.scene->settings;
  CHECK(s.gravity.x == 1.0);
  CHECK(s.gravity.y == -5.0);
  CHECK(s.dt == 1e-6);
  CHECK(s.dt_safety == 0.3);
  CHECK(s.thickness == 0.02);
  CHECK(s.damping == dem::DampingKind::Viscous);
  CHECK(s.damping_value == 2.5);
  CHECK(s.search == dem::SearchMethod::Grid);
  REQUIRE(s.domain.has_value());
  CHECK(s.domain->lo.x == -1.0);
  CHECK(s.domain->hi.y == 4.0);
  CHECK(s.seed == 42u);
  CHECK(s.margin == 0.001);
  CHECK(r.duration == 1.5);
  CHECK(r.scene_line == 2);

  const dem::Settings d = scene_of("return sand.scene {}").settings;
  CHECK(d.gravity.y == -9.81);
  CHECK(d.dt == 0.0);
  CHECK(d.dt_safety == 0.2);
  CHECK(d.damping == dem::DampingKind::None);
  CHECK(d.search == dem::SearchMethod::Nbs);
  CHECK(!d.domain.has_value());
  CHECK(scene_of("return sand.scene { damping = { kind = 'local', alpha = 0.3 } }")
            .settings.damping_value == 0.3);
  CHECK(scene_of("return sand.scene { damping = { kind = 'adaptive', ratio = 0.4 } }")
            .settings.damping == dem::DampingKind::Adaptive);
  CHECK(scene_of("return sand.scene { search = 'all_pairs' }").settings.search ==
        dem::SearchMethod::AllPairs);
}

TEST_CASE("materials, walls and blocks keep every key", "[lua][scene]") {
  const dem::Scene s = scene_of(R"(
    local scene = sand.scene {}
    local rock = scene:material { name = "rock", density = 2650, kn = 1e6, kt = 3e5, friction = 0.4,
                                  restitution = 0.5, rolling = 0.1, cohesion = 2 }
    local soft = scene:material { density = 1000, kn = 1e4 }
    scene:segment { from = {0, 0}, to = {1, 0}, material = soft, velocity = {0.5, 0}, remove_at = 2 }
    scene:polyline { points = {{0, 0}, {1, 0}, {1, 1}}, closed = true, material = "rock" }
    scene:arc { center = {0, 1}, radius = 0.5, from = 180, to = 360 }
    scene:spline { points = {{0, 0}, {1, 0.5}, {2, 0}}, boundary = { start_angle = 10, end_angle = -10 },
                   max_curvature = 0.1 }
    scene:spline { points = {{0, 0}, {1, 0.5}, {2, 0}}, boundary = "natural" }
    scene:disc { x = 1, y = 2, radius = 0.01, material = soft, velocity = {3, 4}, spin = 5, angle = 0.5,
                 density = 900 }
    scene:polygon { vertices = {{0, 0}, {0, 1}, {1, 1}, {1, 0}}, velocity = {1, 0}, spin = -1 }
    return scene
  )");
  REQUIRE(s.materials.size() == 2);
  const dem::Material& m = s.materials[0];
  CHECK(m.name == "rock");
  CHECK((m.density == 2650 && m.kn == 1e6 && m.kt == 3e5 && m.friction == 0.4));
  CHECK((m.restitution == 0.5 && m.rolling == 0.1 && m.cohesion == 2));
  const dem::Material& d = s.materials[1];  // defaults
  CHECK(d.tangential_stiffness() == 5e3);
  CHECK((d.friction == 0.5 && d.restitution == 1.0 && d.rolling == 0.0 && d.cohesion == 0.0));

  REQUIRE(s.walls.size() == 5);
  const dem::WallSpec& seg = s.walls[0];
  CHECK(seg.kind == dem::WallKind::Segment);
  CHECK((seg.points.size() == 2 && seg.points[1].x == 1.0));
  CHECK((seg.material == 1 && seg.velocity.x == 0.5 && seg.remove_at == 2.0));
  CHECK(seg.source_line == 6);
  CHECK((s.walls[1].kind == dem::WallKind::Polyline && s.walls[1].closed &&
         s.walls[1].material == 0));
  CHECK(std::isinf(s.walls[1].remove_at));
  const dem::WallSpec& arc = s.walls[2];
  CHECK((arc.kind == dem::WallKind::Arc && arc.center.y == 1.0 && arc.radius == 0.5));
  CHECK((arc.from_deg == 180.0 && arc.to_deg == 360.0));
  const dem::WallSpec& sp = s.walls[3];
  CHECK((sp.kind == dem::WallKind::Spline && !sp.boundary.natural && sp.max_curvature == 0.1));
  CHECK((sp.boundary.start_angle_deg == 10.0 && sp.boundary.end_angle_deg == -10.0));
  CHECK((s.walls[4].boundary.natural && s.walls[4].max_curvature == 0.25));

  REQUIRE(s.blocks.size() == 2);
  const dem::BlockSpec& b = s.blocks[0];
  CHECK((b.kind == dem::BlockKind::Disc && b.position.x == 1.0 && b.position.y == 2.0 &&
         b.radius == 0.01));
  CHECK((b.material == 1 && b.velocity.y == 4.0 && b.spin == 5.0 && b.angle == 0.5 &&
         b.density == 900));
  const dem::BlockSpec& p = s.blocks[1];
  CHECK(p.kind == dem::BlockKind::Polygon);
  CHECK(p.vertices.size() == 4);
  CHECK(p.position.x == Approx(0.5));
  CHECK(p.position.y == Approx(0.5));
  CHECK(p.radius == Approx(std::sqrt(0.5)));
  CHECK((p.velocity.x == 1.0 && p.spin == -1.0 && p.density < 0));
}

TEST_CASE("mistakes name the key and the line", "[lua][scene]") {
  struct Case {
    std::string code, message;
  };
  const std::vector<Case> cases = {
      {"scene:disc { x = 0, radius = 0.01 }", "missing key 'y' in scene:disc"},
      {"scene:disc { y = 0, radius = 0.01 }", "missing key 'x' in scene:disc"},
      {"scene:disc { x = 0, y = 0 }", "missing key 'radius' in scene:disc"},
      {"scene:material { kn = 1e6 }", "missing key 'density' in scene:material"},
      {"scene:material { density = 1 }", "missing key 'kn' in scene:material"},
      {"scene:disc { x = 0, y = 0, radius = 'big' }",
       "key 'radius' in scene:disc must be a number, not a string"},
      {"scene:disc { x = 0, y = 0, radius = 1, velocity = 3 }",
       "key 'velocity' in scene:disc must be a pair"},
      {"scene:segment { from = {0, 0}, too = {1, 0} }",
       "unknown key 'too' in scene:segment (did you mean 'to'?)"},
      {"scene:arc { center = {0, 0}, radius = 1, from = 0, to = 90, materail = rock }",
       "unknown key 'materail'"},
      {"scene:material { density = 1, kn = 1, restitution = 2 }", "(key 'restitution')"},
      {"scene:disc { x = 0, y = 0, radius = -1 }", "disc radius must be > 0 (key 'radius')"},
      {"scene:disc { x = 0, y = 0, radius = 1, material = 7 }", "no material with id 7"},
      {"scene:polygon { vertices = {{0, 0}, {1, 1}, {2, 0}, {1, 0.2}} }",
       "the polygon must be convex"},
      {"scene:polygon { vertices = {{0, 1}, {0.588, -0.809}, {-0.951, 0.309}, {0.951, 0.309}, "
       "{-0.588, -0.809}} }",
       "key 'vertices' in scene:polygon: the polygon overlaps itself"},
      {"scene:polygon { vertices = {{0, 0}, {1, 0}} }", "at least 3 vertices"},
      {"sand.scene { damping = { kind = 'sticky' } }", "key 'kind' in damping must be"},
      {"sand.scene { damping = { kind = 'local', c = 1 } }",
       "key 'c' in damping does not apply to kind 'local'"},
      {"sand.scene { search = 'octree' }", "key 'search' in sand.scene: must be"},
      {"sand.scene { dt_safety = 2 }", "(key 'dt_safety')"},
      {"sand.scene { gravity = {0, -9.81, 0} }", "key 'gravity' in sand.scene must be a pair"},
      {"scene:disc { 0, 0, 0.01 }", "scene:disc takes named values (key = value)"},
      {"scene.disc { x = 0, y = 0, radius = 1 }", "scene:disc must be called on a scene"},
      {"local sim = scene:simulate() sim:run { time = 1, steps = 2 }", "sim:run takes one of"},
      {"local sim = scene:simulate() sim:run { tim = 1 }", "unknown key 'tim' in sim:run"},
  };
  for (const Case& c : cases) {
    INFO(c.code);
    const ScriptError e = error_of(kHead + "\n" + c.code + "\n");
    CHECK(e.line == 4);
    CHECK(e.file == "scene.lua");
    CHECK(e.message.find(c.message) != std::string::npos);
  }
}

TEST_CASE("errors raised later in the script point at their own call", "[lua][scene]") {
  const ScriptError e =
      error_of(kHead + "scene:disc { x = 0, y = 0, radius = 0.01 }\nscene.x = 1\n");
  CHECK(e.line == 4);
  const ScriptError dt = error_of(
      "local scene = sand.scene { dt = 1 }\nscene:material { density = 2650, kn = 1e6 }\n"
      "scene:disc { x = 0, y = 0, radius = 0.01 }\n\nlocal sim = scene:simulate()\n");
  CHECK(dt.line == 5);
  CHECK(dt.message.find("(key 'dt')") != std::string::npos);
}

TEST_CASE("sand.generate regular: one disc per cell, inside the region", "[lua][scene][generate]") {
  const dem::Scene s = scene_of(kHead + R"(
    local n = sand.generate { scene = scene, region = {0, 0, 1, 0.5}, radius = 0.05, material = rock }
    assert(n == 50, n)
    return scene
  )");
  CHECK(s.blocks.size() == 50);
  const Packing p = check_packing(s, {{0, 0}, {1, 0.5}});
  CHECK(p.inside);
  CHECK(p.min_gap >= -1e-12);
  CHECK(s.blocks[0].position.x == Approx(0.05));
  CHECK(s.blocks[0].position.y == Approx(0.05));
  // count caps the number; radius ranges and densities per block.
  const dem::Scene c = scene_of(kHead + R"(
    sand.generate { scene = scene, region = {0, 0, 1, 1}, radius = {min = 0.02, max = 0.05}, count = 30,
                    density = {min = 1000, max = 2000}, seed = 3 }
    return scene
  )");
  REQUIRE(c.blocks.size() == 30);
  for (const auto& b : c.blocks) {
    CHECK((b.radius >= 0.02 && b.radius <= 0.05));
    CHECK((b.density >= 1000 && b.density <= 2000));
  }
  CHECK(check_packing(c, {{0, 0}, {1, 1}}).min_gap >= -1e-12);
}

TEST_CASE("sand.generate dense: a dense random packing without overlaps, fixed by the seed",
          "[lua][scene][generate]") {
  auto dense = [](int seed, const char* radius) {
    return scene_of(kHead +
                    "sand.generate { scene = scene, region = {0, 0, 0.4, 0.2}, radius = " + radius +
                    ", layout = 'dense', seed = " + std::to_string(seed) + " }\nreturn scene\n");
  };
  const dem::Box box{{0, 0}, {0.4, 0.2}};
  const dem::Scene a = dense(1, "{min = 0.004, max = 0.006}");
  INFO("discs: " << a.blocks.size() << ", area fraction " << area_fraction(a, box));
  REQUIRE(a.blocks.size() > 300);
  const Packing p = check_packing(a, box);
  CHECK(p.inside);
  CHECK(p.min_gap >= -1e-12);
  CHECK(area_fraction(a, box) > 0.70);
  const dem::Scene b = dense(1, "{min = 0.004, max = 0.006}");
  REQUIRE(b.blocks.size() == a.blocks.size());
  bool same = true;
  for (std::size_t k = 0; k < a.blocks.size(); ++k)
    same = same && a.blocks[k].position == b.blocks[k].position &&
           a.blocks[k].radius == b.blocks[k].radius;
  CHECK(same);
  const dem::Scene c = dense(2, "{min = 0.004, max = 0.006}");
  CHECK((c.blocks.size() != a.blocks.size() || c.blocks[0].position != a.blocks[0].position));
  // Equal discs pack denser than a square lattice would (pi/4).
  const dem::Scene e = dense(1, "0.005");
  INFO("equal discs: area fraction " << area_fraction(e, box));
  CHECK(area_fraction(e, box) > 0.75);
  CHECK(check_packing(e, box).min_gap >= -1e-12);
}

TEST_CASE("sand.generate avoids blocks and walls already there", "[lua][scene][generate]") {
  const dem::Scene s = scene_of(kHead + R"(
    scene:disc { x = 0.5, y = 0.25, radius = 0.1 }
    scene:segment { from = {0, 0.4}, to = {1, 0.1} }
    scene:arc { center = {0.2, 0.0}, radius = 0.15, from = 0, to = 180 }
    sand.generate { scene = scene, region = {0, 0, 1, 0.5}, radius = 0.01, layout = 'dense' }
    sand.generate { scene = scene, region = {0, 0.5, 1, 0.8}, radius = 0.01, layout = 'hexagonal' }
    return scene
  )");
  CHECK(s.blocks.size() > 100);
  CHECK(check_packing(s, {{-1, -1}, {2, 2}}).min_gap >= -1e-12);
  for (std::size_t k = 1; k < s.blocks.size(); ++k) {
    INFO("disc " << k);
    const dem::Vec2 c = s.blocks[k].position;
    const double r = s.blocks[k].radius;
    // Distance to the segment (0, 0.4)-(1, 0.1) and to the arc.
    const dem::Vec2 a{0, 0.4}, ab{1, -0.3};
    const double t = std::clamp(dem::dot(c - a, ab) / dem::norm2(ab), 0.0, 1.0);
    CHECK(dem::norm(c - (a + ab * t)) >= r);
    if (c.y >= 0) CHECK(std::abs(dem::norm(c - dem::Vec2{0.2, 0.0}) - 0.15) >= r);
    CHECK(dem::norm(c - dem::Vec2{0.5, 0.25}) >= r + 0.1);
  }
}

TEST_CASE("sand.generate: counts that do not fit and bad keys are errors",
          "[lua][scene][generate]") {
  CHECK(error_of(kHead +
                 "sand.generate { scene = scene, region = {0, 0, 1, 1}, radius = 0.1, count = 26 }")
            .message.find("(key 'count')") != std::string::npos);
  CHECK(
      error_of(
          kHead +
          "sand.generate { scene = scene, region = {0, 0, 1, 1}, radius = 0.1, layout = 'tight' }")
          .message.find("key 'layout'") != std::string::npos);
  CHECK(error_of(kHead + "sand.generate { scene = scene, region = {0, 0, 1, 1} }").message ==
        "missing key 'radius' in sand.generate");
  CHECK(error_of(kHead + "sand.generate { region = {0, 0, 1, 1}, radius = 1 }").message ==
        "missing key 'scene' in sand.generate");
}

TEST_CASE("the generator's random numbers are our own and reproducible", "[generate]") {
  dem::Rng a(7), b(7), c(8);
  double lo = 1, hi = 0;
  for (int k = 0; k < 10000; ++k) {
    const double u = a.uniform();
    CHECK(u == b.uniform());
    lo = std::min(lo, u), hi = std::max(hi, u);
  }
  CHECK((lo >= 0.0 && lo < 0.01 && hi < 1.0 && hi > 0.99));
  CHECK(dem::Rng(7).next() != c.next());
  // Radii given as a list are placed in order.
  dem::Scene s;
  dem::Material m;
  m.density = 1000, m.kn = 1e5;
  s.add_material(m);
  dem::GenerateSpec g;
  g.region = {{0, 0}, {1, 1}};
  g.radii = {0.05, 0.02, 0.03};
  g.layout = dem::Layout::Dense;
  const dem::GenerateResult r = dem::generate_discs(s, g);
  REQUIRE(r.count == 3);
  CHECK(s.blocks[1].radius == 0.02);
}

TEST_CASE("the simulation type: run, fields, blocks, energy, contacts, edits, checkpoints",
          "[lua][sim]") {
  const auto dir =
      std::filesystem::temp_directory_path() / ("sand_test_sim_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::vector<std::string> out;
  ScriptOptions o = options(&out);
  o.out_dir = dir.string();
  int built = 0;
  o.on_simulation = [&](dem::Simulation&) { ++built; };
  const ScriptResult r = sand::lua::run_string(kHead + R"(
    local floor = scene:segment { from = {-1, 0}, to = {1, 0} }
    local a = scene:disc { x = 0, y = 0.00999, radius = 0.01 }
    local b = scene:disc { x = 0.5, y = 0.5, radius = 0.01 }
    local sim = scene:simulate()
    sim:run { steps = 10 }
    print(sim.steps, sim.time > 0, sim.dt > 0, #sim:blocks(), sim:block(b).kind, sim:block(a).mass > 0)
    print(pcall(function() sim.dt = 1 end))
    sim:run { time = 10 * sim.dt }
    print(sim.steps)
    local e = sim:energy()
    print(e.kinetic >= 0, e.potential ~= 0, e.strain > 0, math.abs(e.dissipated) < 1e-12, e.boundary_work, e.removed)
    local c = sim:contacts()
    print(#c >= 1, c[1].wall, c[1].a == a, c[1].b == floor, c[1].fn > 0)
    print(table.concat(sim:effects(), ","))
    sim:write_checkpoint("ck/state.sandck")
    sim:remove_block(b)
    print(sim:block(b), #sim:blocks(), pcall(sim.remove_block, sim, b))
    sim:remove_wall(floor)
    local again = sand.read_checkpoint("ck/state.sandck")
    print(again.steps, #again:blocks())
    return sim
  )",
                                               "sim.lua", o);
  REQUIRE(out.size() == 8);
  CHECK(out[0] == "10\ttrue\ttrue\t2\tdisc\ttrue");
  CHECK(out[1] == "false\tsim.lua:10: sim.dt is read-only");
  CHECK(out[2] == "20");
  CHECK(out[3] == "true\ttrue\ttrue\ttrue\t0.0\t0.0");
  CHECK(out[4] == "true\ttrue\ttrue\ttrue\ttrue");
  CHECK(out[5].find("contacts") != std::string::npos);
  CHECK(out[6].rfind("nil\t1\tfalse\tsim.lua:20: no block with id 1 (key 'id')", 0) == 0);
  CHECK(out[7] == "20\t2");
  CHECK(built == 2);
  CHECK(std::filesystem::exists(dir / "ck" / "state.sandck"));
  CHECK(r.kind == ScriptResult::Kind::Simulation);
  CHECK(r.ran);
  REQUIRE(r.simulation);
  CHECK(r.simulation->steps() == 20);
  CHECK(!r.simulation->wall_alive(0));
  std::filesystem::remove_all(dir);
}

TEST_CASE("an instability in sim:run is a Lua error starting with 'unstable:'", "[lua][sim]") {
  // A piston driven at 300 m/s passes through a disc within a few steps.
  const std::string piston =
      "local s = sand.scene { gravity = {0, 0} }\ns:material { density = 2650, kn = 1e6 }\n"
      "s:segment { from = {-0.1, -0.1}, to = {-0.1, 0.1}, velocity = {300, 0} }\n"
      "s:disc { x = 0, y = 0, radius = 0.01 }\nlocal sim = s:simulate()\n";
  std::vector<std::string> out;
  sand::lua::run_string(piston + "print(pcall(sim.run, sim, { steps = 1000 }))\nprint(sim.steps)\n",
                        "u.lua", options(&out));
  REQUIRE(out.size() == 2);
  CHECK(out[0].rfind("false\tunstable: at step 200, block 0: ", 0) == 0);
  CHECK(out[1] == "0");  // rolled back to the last good state
  try {
    sand::lua::run_string(piston + "\nsim:run { steps = 1000 }\n", "u.lua", options());
    FAIL("no error");
  } catch (const ScriptError& e) {
    CHECK(e.unstable);
    CHECK(std::string(e.what()).rfind("unstable:", 0) == 0);
    CHECK(e.line == 7);
    REQUIRE(e.simulation);
    CHECK(e.simulation->steps() == 0);
  }
}

TEST_CASE("after_step can stop a self-driving script cleanly", "[lua][sim]") {
  ScriptOptions o = options();
  int steps = 0;
  o.after_step = [&](dem::Simulation&) { return ++steps < 25; };
  const ScriptResult r = sand::lua::run_string(kHead + R"(
    scene:disc { x = 0, y = 0, radius = 0.01 }
    local sim = scene:simulate()
    for i = 1, 10 do pcall(sim.run, sim, { steps = 10 }) end
    error("not reached")
  )",
                                               "cap.lua", o);
  CHECK(r.stopped_at_cap);
  REQUIRE(r.simulation);
  CHECK(r.simulation->steps() == 25);
}

TEST_CASE("scripts/sizes.lua and scripts/packing.lua work from a scene script", "[lua][scripts]") {
  std::vector<std::string> out;
  const ScriptResult r = sand::lua::run_string(kHead + R"(
    local sizes = require "sizes"
    local packing = require "packing"
    local by_number = sizes.uniform_by_number { min = 0.004, max = 0.008, count = 4000 }
    local by_mass = sizes.uniform_by_mass { min = 0.004, max = 0.008, count = 4000 }
    -- Uniform by mass: half the mass below the middle radius; by number: half the discs.
    print(sizes.mass_fraction_below(by_mass, 0.006), sizes.number_fraction_below(by_number, 0.006),
          sizes.number_fraction_below(by_mass, 0.006))
    local graded = sizes.by_mass { classes = { {radius = 0.004, fraction = 0.5}, {radius = 0.008, fraction = 0.5} },
                                   count = 500 }
    print(#graded, string.format("%.2f", sizes.mass_fraction_below(graded, 0.004)))
    local n = packing.dense { scene = scene, region = {0, 0, 0.3, 0.3}, radii = { table.unpack(by_mass, 1, 300) },
                              material = rock }
    local m = packing.grid { scene = scene, region = {0.4, 0, 0.6, 0.2}, spacing = 0.02, layout = "hexagonal",
                             radius = function(x, y) return y < 0.1 and 0.009 or nil end }
    local total, counts = packing.layers { scene = scene, region = {0.7, 0, 1.0, 0.2}, layers = {
      { height = 0.1, material = rock, radius = 0.005 }, { height = 0.1, radius = {min = 0.004, max = 0.006} } } }
    print(n, m > 0, total == counts[1] + counts[2])
    return scene
  )",
                                               "lib.lua", options(&out));
  REQUIRE(out.size() == 3);
  // Uniform by mass: half the mass below the middle radius, but 2/3 of the discs
  // (number CDF (1/a - 1/r) / (1/a - 1/b)); uniform by number: half the discs.
  double mass_below = 0, number_below = 0, mass_law_number_below = 0;
  REQUIRE(std::sscanf(out[0].c_str(), "%lf %lf %lf", &mass_below, &number_below,
                      &mass_law_number_below) == 3);
  CHECK(mass_below == Approx(0.5).margin(0.03));
  CHECK(number_below == Approx(0.5).margin(0.03));
  CHECK(mass_law_number_below == Approx(2.0 / 3.0).margin(0.03));
  CHECK(out[1] == "500\t0.50");
  CHECK(out[2].rfind("300\ttrue\ttrue", 0) == 0);
  CHECK(check_packing(*r.scene, {{-1, -1}, {2, 2}}).min_gap >= -1e-12);
}
