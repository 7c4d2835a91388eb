// Hard cases stay numerically stable (issue #9): each asserts no NaN, bounded energy and the
// right physics, or that the engine detects the trouble and stops with a clear message.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "../helpers.hpp"
#include "world.hpp"

using namespace dem;

namespace {
bool all_finite(const Simulation& sim) {
  const BlockArrays& B = sim.blocks();
  for (std::size_t k = 0; k < B.size(); ++k)
    if (!std::isfinite(B.x[k]) || !std::isfinite(B.y[k]) || !std::isfinite(B.vx[k]) ||
        !std::isfinite(B.vy[k]) || !std::isfinite(B.spin[k]))
      return false;
  return true;
}

// No disc's centre lies inside another disc: nothing passed through anything.
bool no_block_inside_another(const Simulation& sim) {
  const BlockArrays& B = sim.blocks();
  for (std::size_t a = 0; a < B.size(); ++a)
    for (std::size_t b = a + 1; b < B.size(); ++b)
      if (std::hypot(B.x[a] - B.x[b], B.y[a] - B.y[b]) < std::max(B.radius[a], B.radius[b]))
        return false;
  return true;
}

std::uint64_t lcg_state = 1;
double urand() {
  lcg_state = lcg_state * 6364136223846793005ull + 1442695040888963407ull;
  return static_cast<double>(lcg_state >> 11) * 0x1.0p-53;
}

Scene boxed(double L, double kn, double mu, double e) {
  Scene s;
  s.add_material(test::material(2500, kn, mu, e));
  test::polyline(s, {{0, 2 * L}, {0, 0}, {L, 0}, {L, 2 * L}});
  return s;
}
}  // namespace

TEST_CASE("a run at 0.9 of the critical step stays stable and conserves energy", "[stability]") {
  Scene s = boxed(0.1, 1e5, 0.5, 0.5);
  s.settings.dt_safety = 0.9;
  lcg_state = 3;
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 30; ++j)
      test::disc(s, 0.004 + i * 0.0065, 0.004 + j * 0.0065, 0.0025 + 0.0005 * urand());
  Simulation sim(s);
  const double e0 = sim.energy().total();
  sim.run(20000);
  REQUIRE(all_finite(sim));
  const Energy e = sim.energy();
  CHECK(e.kinetic < 1e-3 * e.dissipated);  // it settled rather than exploded
  CHECK(std::abs(e.total() - e0) < 0.02 * e.dissipated);
}

TEST_CASE("materials with a stiffness ratio of 1000 in one packing", "[stability]") {
  Scene s = boxed(0.1, 1e5, 0.5, 0.5);
  Material hard = test::material(2500, 1e8, 0.5, 0.5);
  hard.name = "hard";
  s.add_material(hard);
  lcg_state = 5;
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 20; ++j)
      test::disc(s, 0.004 + i * 0.0065, 0.004 + j * 0.0065, 0.0028, {}, (i + j) % 2);
  Simulation sim(s);  // dt is set by the stiff pairs: 1.4 us, so 0.28 s is 200,000 steps
  const double e0 = sim.energy().total();
  sim.run(200000);
  REQUIRE(all_finite(sim));
  const Energy e = sim.energy();
  CHECK(std::abs(e.total() - e0) < 0.02 * e.dissipated);
  CHECK(e.kinetic < 0.02 * e.dissipated);  // the column has come (nearly) to rest
  CHECK(no_block_inside_another(sim));
}

TEST_CASE("a packing with radius ratio 1:20 settles without trouble", "[stability]") {
  Scene s = boxed(0.2, 1e5, 0.5, 0.5);
  test::disc(s, 0.1, 0.041, 0.04);  // one big disc
  lcg_state = 9;
  int placed = 0;
  for (int i = 0; i < 90 && placed < 600; ++i)
    for (int j = 0; j < 40 && placed < 600; ++j) {
      const double x = 0.003 + i * 0.0044, y = 0.09 + j * 0.0044;
      if (x > 0.197) continue;
      test::disc(s, x, y, 0.002);
      ++placed;
    }
  Simulation sim(s);
  const double e0 = sim.energy().total();
  sim.run(40000);
  REQUIRE(all_finite(sim));
  const Energy e = sim.energy();
  CHECK(std::abs(e.total() - e0) < 0.02 * e.dissipated);
  CHECK(e.kinetic < 1e-3 * e.dissipated);  // settled
  CHECK(no_block_inside_another(sim));     // no small disc squeezed through the big one
  for (std::size_t k = 0; k < sim.blocks().size(); ++k) CHECK(sim.blocks().y[k] > 0.0);
}

TEST_CASE("blocks created deeply overlapping are pushed apart without an explosion",
          "[stability]") {
  Scene s = boxed(0.1, 1e5, 0.5, 0.3);
  s.settings.gravity = {0, 0};
  s.settings.damping = DampingKind::Local;
  s.settings.damping_value = 0.7;
  for (int k = 0; k < 10; ++k) test::disc(s, 0.05 + 0.001 * k, 0.05, 0.005);  // 80% overlaps
  Simulation sim(s);
  double peak_speed = 0.0;
  for (int k = 0; k < 20000; ++k) {
    sim.step();
    for (std::size_t b = 0; b < sim.blocks().size(); ++b)
      peak_speed = std::max(peak_speed, std::hypot(sim.blocks().vx[b], sim.blocks().vy[b]));
  }
  REQUIRE(all_finite(sim));
  // Stored strain is at most 1/2 kn d^2 per pair; it cannot produce more than sqrt(kn/m) d.
  const double m = 2500 * kPi * 0.005 * 0.005;
  CHECK(peak_speed < std::sqrt(1e5 / m) * 0.01);
  CHECK(sim.max_overlap_ratio() < 0.01);
}

TEST_CASE("two discs with coincident centres separate along a fixed direction", "[stability]") {
  Scene s;
  s.settings.gravity = {0, 0};
  s.add_material(test::material(2500, 1e5, 0.5, 0.5));
  test::disc(s, 0, 0, 0.01);
  test::disc(s, 0, 0, 0.01);
  Simulation sim(s);
  sim.run(5000);
  REQUIRE(all_finite(sim));
  const BlockArrays& B = sim.blocks();
  CHECK(std::hypot(B.x[1] - B.x[0], B.y[1] - B.y[0]) >= 0.02 * 0.999);
  CHECK(std::abs(B.vx[0] + B.vx[1]) < 1e-12);  // momentum stays zero
}

TEST_CASE("zero-length walls and coincident vertices are refused with the key named",
          "[stability]") {
  Scene s;
  s.add_material(test::material(2500, 1e5));
  try {
    test::segment(s, {1, 1}, {1, 1});
    FAIL("a zero-length segment was accepted");
  } catch (const SceneError& e) {
    CHECK(std::string(e.what()).find("zero length") != std::string::npos);
  }
  try {
    test::polyline(s, {{0, 0}, {1, 0}, {1, 0}, {2, 1}});
    FAIL("coincident polyline vertices were accepted");
  } catch (const SceneError& e) {
    CHECK(e.key == "points");
  }
}

TEST_CASE("blocks leaving the domain are removed and their energy is counted", "[stability]") {
  Scene s;
  s.settings.domain = Box{{-1, -1}, {1, 1}};
  s.add_material(test::material(2500, 1e5));
  for (int k = 0; k < 5; ++k) test::disc(s, 0.1 * k, 0.5, 0.01, {2.0, 0});
  Simulation sim(s);
  const double e0 = sim.energy().total();
  sim.run(static_cast<std::uint64_t>(1.0 / sim.dt()));
  CHECK(sim.blocks().size() == 0);
  CHECK(sim.energy().removed > 0);
  CHECK(sim.energy().total() == Approx(e0).epsilon(1e-6));
}

TEST_CASE("a fixed dt above the critical step is refused", "[stability]") {
  Scene s;
  s.add_material(test::material(2500, 1e5));
  test::disc(s, 0, 0, 0.001);
  s.settings.dt = 1.0;
  CHECK_THROWS_AS(Simulation(s), SceneError);
}

TEST_CASE("an unstable run stops, names the step and block, and keeps the last good state",
          "[stability]") {
  // Energy created from nothing: a disc pressed into a wall far beyond what the contact law
  // can resolve with this (fixed, just legal) step, then given a huge speed.
  Scene s;
  s.settings.gravity = {0, 0};
  s.add_material(test::material(2500, 1e5, 0.0, 1.0));
  test::disc(s, 0, 0, 0.01, {1e200, 0});
  Simulation sim(s);
  std::uint64_t last_good = 0;
  try {
    for (int k = 0; k < 1000; ++k) sim.step();
    FAIL("no instability detected");
  } catch (const UnstableError& e) {
    CHECK(e.block == 0);
    CHECK(std::string(e.what()).rfind("unstable: at step", 0) == 0);
    last_good = e.step;
  }
  CHECK(sim.steps() < last_good);
  CHECK(std::isfinite(sim.blocks().x[0]));
}

TEST_CASE("a value that stops being finite stops the run in that step, naming the block",
          "[stability]") {
  // A disc resting on a floor with friction; its inverse inertia is made NaN between steps, so
  // the drift turns its spin into NaN, its floor contact's tangential force follows, and so does
  // its velocity at the kick. The kick is then done by the force stage in its own pass (no
  // effect between them) or by the kick stage (with local damping): both must see it in the
  // same step. A position made NaN is the drift's to see.
  for (const int path : {0, 1, 2}) {
    DYNAMIC_SECTION("path " << path) {
      Scene s;
      s.add_material(test::material(2500, 1e5, 0.5, 0.5));
      test::segment(s, {-1, 0}, {1, 0});
      test::disc(s, 0.3, 0.01, 0.01);  // block 0, away from the one watched
      test::disc(s, 0.0, 0.0099, 0.01);
      if (path == 1) s.settings.damping = DampingKind::Local, s.settings.damping_value = 0.1;
      Simulation sim(s);
      const auto e = sim.effects();
      const bool fused = std::find(e.begin(), e.end(), "kick") == e.end();
      CHECK(fused == (path != 1));
      sim.run(50);
      const std::uint64_t before = sim.steps();
      if (path == 2)
        sim.world().s.blocks.vx[1] = std::numeric_limits<double>::quiet_NaN();
      else
        sim.world().s.blocks.inv_inertia[1] = std::numeric_limits<double>::quiet_NaN();
      try {
        sim.run(10);
        FAIL("no instability detected");
      } catch (const UnstableError& err) {
        CHECK(err.step == before + 1);
        CHECK(err.block == 1);
        CHECK(err.reason.find("is not finite") != std::string::npos);
        if (path == 2) CHECK(err.reason == "position x is not finite");
      }
      CHECK(std::isfinite(sim.blocks().vx[1]));  // the last good state is back
    }
  }
}
