// Effects as a whole: a plate pushed at constant speed into a pile moves exactly as prescribed
// whatever the contact forces; each effect's stage (or kernel) is in the step only when the
// scene calls for it, and a zero coefficient gives the very same run as no mention at all;
// meaningless combinations are refused at the line of the script that makes them, naming both
// keys; effect scenes restart bit-identically from checkpoints.
#include <catch2/catch.hpp>
#include <cstdio>
#include <string>

#include "helpers.hpp"
#include "io/binary_io.hpp"
#include "io/checkpoint.hpp"
#include "script_runner.hpp"
#include "world.hpp"

using namespace dem;

namespace {
// Discs in a box; wall 1 is a plate at x = 0.02 (inside the box, left of the pile).
Scene pile_with_plate(Vec2 plate_velocity) {
  Scene s;
  s.add_material(test::material(2500, 1e5, 0.5, 0.5));
  test::polyline(s, {{0, 0.3}, {0, 0}, {0.2, 0}, {0.2, 0.3}});
  WallSpec plate;
  plate.kind = WallKind::Segment;
  plate.points = {{0.02, 0.0005}, {0.02, 0.1}};
  plate.velocity = plate_velocity;
  s.add_wall(plate);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 16; ++i) test::disc(s, 0.026 + 0.0101 * i, 0.0055 + 0.0101 * j, 0.005);
  return s;
}

bool lists(const Simulation& sim, const std::string& what) {
  for (const auto& e : sim.effects())
    if (e.find(what) != std::string::npos) return true;
  return false;
}

std::string error_of(const std::string& code) {
  sand::lua::ScriptOptions o;
  try {
    sand::lua::run_string(code, "fx.lua", o);
  } catch (const sand::lua::ScriptError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("moving walls: a plate pushed into a pile moves exactly as prescribed", "[effects]") {
  const Vec2 v{0.05, 0.0};
  Simulation sim(pile_with_plate(v));
  REQUIRE(lists(sim, "moving walls"));
  const WallPieces& W = sim.walls();
  int piece = -1;
  for (std::size_t k = 0; k < W.pieces.size(); ++k)
    if (W.pieces[k].wall == 1) piece = static_cast<int>(k);
  REQUIRE(piece >= 0);
  const Vec2 a0 = W.pieces[piece].a;
  double peak = 0.0;
  for (int n = 0; n < 20; ++n) {
    sim.run(500);
    for (const ContactInfo& c : sim.contacts())
      if (c.wall && c.b == 1) peak = std::max(peak, c.fn);
    const double t = sim.time();
    // x0 + v t, to rounding (the step adds v dt each step; t is the sum of the steps).
    CHECK(std::abs(W.pieces[piece].a.x - (a0.x + v.x * t)) <= 1e-12);
    CHECK(W.pieces[piece].a.y == a0.y);
    CHECK(sim.world().s.wall_offset[1].x == Approx(v.x * t).epsilon(1e-12));
  }
  // It did push: the pile pressed back on it, much harder than one disc's weight (0.19 N).
  CHECK(peak > 1.0);
  CHECK(sim.energy().boundary_work > 0.0);
}

TEST_CASE("effects: a zero coefficient is the same run as no mention, and no stage", "[effects]") {
  Scene base = pile_with_plate({0, 0});
  Scene zero = base;
  zero.materials[0].rolling = 0.0, zero.materials[0].cohesion = 0.0;
  FluidSpec f;
  f.density = 0.0;
  zero.set_fluid(f);
  Simulation a(base), b(zero);
  CHECK(a.effects() == b.effects());
  CHECK(!lists(a, "moving walls"));
  CHECK(!lists(a, "rolling"));
  CHECK(!lists(a, "cohesion"));
  a.run(3000), b.run(3000);
  CHECK(a.state_hash() == b.state_hash());

  Scene on = base;
  on.materials[0].rolling = 0.1, on.materials[0].cohesion = 0.01;
  f.density = 1000, f.level = 0.05;
  on.set_fluid(f);
  Simulation c(on);
  CHECK(lists(c, "contacts + rolling resistance + cohesion"));
  CHECK(lists(c, "pore fluid (quadratic drag)"));
}

TEST_CASE("effects: meaningless combinations are refused, naming both keys", "[effects]") {
  const std::string head =
      "local scene = sand.scene {}\n"
      "local rock = scene:material { density = 2650, kn = 1e6, rolling = 0.2, cohesion = 1 }\n";
  // A rolling (or cohesive) material that only polygons use acts on nothing: refused at
  // simulate(); shared with a disc or a wall it is fine (polygon contacts ignore it).
  CHECK(error_of(head + "scene:polygon { vertices = {{0,0},{1,0},{0,1}} }\nscene:simulate()\n") ==
        "fx.lua:4: material 'material1' has rolling > 0 (key 'rolling') but only polygons use it "
        "(key 'material'): rolling resistance acts on disc contacts only, a polygon resists "
        "rolling by its shape (key 'rolling')");
  CHECK(error_of(head + "scene:polygon { vertices = {{0,0},{1,0},{0,1}} }\n"
                        "scene:segment { from = {-1, -1}, to = {2, -1} }\nscene:simulate()\n") ==
        "no error");
  CHECK(error_of("local scene = sand.scene {}\n"
                 "scene:material { density = 2650, kn = 1e6, rolling_damping = 0.3 }\n") ==
        "fx.lua:2: rolling_damping > 0 needs rolling > 0 (it damps the rolling spring) (key "
        "'rolling_damping')");
  CHECK(error_of(head + "scene:fluid { level = 1, viscosity = 0, drag = \"linear\" }") ==
        "fx.lua:3: drag = \"linear\" is proportional to the viscosity: it needs viscosity > 0 "
        "(key 'viscosity')");
  CHECK(error_of("local scene = sand.scene { gravity = {1, -9.81} }\n"
                 "scene:fluid { level = 1 }\n")
            .find("fx.lua:2: the fluid's surface is the line y = level, so gravity must point "
                  "along -y") == 0);
  CHECK(error_of(head + "scene:fluid { level = 1, drag = \"stokes\" }").find("fx.lua:3:") == 0);
  CHECK(error_of(head + "scene:fluid { level = 1, drag = \"linear\", cd = 1 }").find("fx.lua:3:") ==
        0);
  CHECK(error_of(head + "scene:fluid { level = 1, densty = 1 }").find("densty") !=
        std::string::npos);
  // And a valid fluid reaches the scene.
  const auto r = sand::lua::run_string(
      head +
          "scene:fluid { level = 0.5, density = 1100, viscosity = 0.01, velocity = {1, 0},\n"
          "              drag = \"combined\", cd = 1.0, linear = 10 }\nreturn scene\n",
      "fx.lua", {});
  REQUIRE(r.scene);
  REQUIRE(r.scene->fluid);
  CHECK(r.scene->fluid->level == 0.5);
  CHECK(r.scene->fluid->density == 1100);
  CHECK(r.scene->fluid->viscosity == 0.01);
  CHECK(r.scene->fluid->velocity.x == 1.0);
  CHECK(r.scene->fluid->drag == DragLaw::Combined);
  CHECK(r.scene->fluid->cd == 1.0);
  CHECK(r.scene->fluid->linear == 10.0);
}

TEST_CASE("effects: a scene with all of them restarts bit-identically from a checkpoint",
          "[effects]") {
  Scene s = pile_with_plate({0.02, 0});
  s.materials[0].rolling = 0.2, s.materials[0].cohesion = 0.05;
  s.materials[0].rolling_damping = 0.1;
  FluidSpec f;
  f.level = 0.04, f.density = 1000, f.drag = DragLaw::Combined, f.viscosity = 0.1;
  s.set_fluid(f);
  Simulation a(s);
  a.run(1500);
  a.write_checkpoint("test_effects.sandck");
  Simulation b = Simulation::read_checkpoint("test_effects.sandck");
  std::remove("test_effects.sandck");
  REQUIRE(b.scene().fluid);
  CHECK(b.scene().materials[0].rolling_damping == 0.1);
  CHECK(b.effects() == a.effects());
  a.run(1500), b.run(1500);
  CHECK(a.state_hash() == b.state_hash());
}

TEST_CASE("effects: a version 2 checkpoint (before the effects) still loads", "[effects]") {
  Scene s = pile_with_plate({0, 0});
  Simulation a(s);
  a.run(200);
  Scene sc = a.scene();
  sc.blocks.clear();
  const std::vector<char> bytes = io::encode_checkpoint(sc, a.world().s);
  // Layout: magic (8), version (4), body length (8), body, checksum (8). The version 3 tail of
  // the body: one material's rolling damping (8), no fluid (1), two empty rolling-history
  // arrays (8 + 8). Version 2 is the body without it.
  const std::size_t v3 = 8 + 1 + 8 + 8;
  std::vector<char> body(bytes.begin() + 20, bytes.end() - 8 - v3);
  io::Writer w;
  for (char ch : {'S', 'A', 'N', 'D', 'C', 'K', '\0', '\0'}) w.pod(ch);
  w.pod<std::uint32_t>(2), w.vec(body), w.pod<std::uint64_t>(io::fnv1a(body.data(), body.size()));
  Scene rs;
  State st;
  io::decode_checkpoint(w.data(), rs, st);
  CHECK(st.blocks.size() == s.blocks.size());
  CHECK(!rs.fluid);
  CHECK(st.pairs.mr.empty());
  // And it runs on exactly as the original does.
  io::write_file_atomic("test_effects_v2.sandck", w.data());
  Simulation b = Simulation::read_checkpoint("test_effects_v2.sandck");
  std::remove("test_effects_v2.sandck");
  a.run(300), b.run(300);
  CHECK(a.state_hash() == b.state_hash());
}
