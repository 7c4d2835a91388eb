// Cohesion (contact/cohesion.hpp): a disc bonded under a fixed ceiling hangs while its weight
// is below the bond's strength and separates when it exceeds it; the load is raised slowly (the
// test ramps gravity), so the bond must break at m g = C (within 1 %). The same for a disc
// hanging from another disc, and a bonded pair's energy balance closes. (A changing gravity
// does work the energy account does not book, so these runs switch the energy guard off.)
#include <catch2/catch.hpp>

#include "helpers.hpp"
#include "world.hpp"

using namespace dem;

namespace {
constexpr double kR = 0.01, kRho = 2500, kKn = 1e6;

SimulationOptions unguarded() {
  SimulationOptions o;
  o.guard_every = 0;
  return o;
}

Material cohesive(double c, double e = 0.2) {
  Material m = test::material(kRho, kKn, 0.5, e);
  m.cohesion = c;
  return m;
}

// Ramps |g| from 0 at `rate` (m/s^2 per s) until the block `watch` falls away (moves down
// by a radius) or the time is up; returns |g| when the bond broke (0 if it never did).
double breaking_gravity(Simulation& sim, int watch, double rate, double t_max) {
  World& w = sim.world();
  const BlockArrays& B = sim.blocks();
  const double y0 = B.y[sim.index_of(watch)];
  double g_break = 0.0;
  int bonded_before = -1;
  while (sim.time() < t_max) {
    w.scene.settings.gravity = {0.0, -rate * sim.time()};
    sim.step();
    const int now = sim.contact_count();
    if (bonded_before >= 0 && now < bonded_before && g_break == 0.0) g_break = rate * sim.time();
    bonded_before = now;
    if (B.y[sim.index_of(watch)] < y0 - kR) break;
  }
  return g_break;
}
}  // namespace

TEST_CASE("cohesion: a disc hangs from a ceiling until its weight exceeds the strength",
          "[cohesion]") {
  const double mass = kRho * kPi * kR * kR, c = 20.0;  // breaks at g = C / m = 25.5 m/s^2
  Scene s;
  s.settings.gravity = {0, -1e-9};  // (nonzero: the force stage then applies gravity)
  s.add_material(cohesive(c));
  test::segment(s, {-0.1, 0.0}, {0.1, 0.0});
  const int d = test::disc(s, 0.0, -kR + 1e-7, kR);  // just touching: the bond forms
  Simulation sim(s, unguarded());
  REQUIRE(sim.margin() >= 2 * c / kKn);
  SECTION("it hangs at a steady load below the strength") {
    const double g = 0.95 * c / mass;  // reached in 0.2 s (a sudden load would overshoot)
    while (sim.time() < 0.6) {
      sim.world().scene.settings.gravity = {0, -std::min(g, g * sim.time() / 0.2)};
      sim.step();
    }
    CHECK(sim.contact_count() == 1);
    // At rest, the bond pulls with the disc's weight: its stretch is m g / kn.
    CHECK(sim.blocks().y[0] == Approx(-kR - 0.95 * c / kKn).epsilon(1e-4));
    CHECK(sim.contacts()[0].fn == Approx(-0.95 * c).epsilon(1e-3));
  }
  SECTION("it separates when the load reaches the strength") {
    const double g = breaking_gravity(sim, d, 10.0, 5.0);
    CHECK(g * mass == Approx(c).epsilon(0.01));
    CHECK(sim.contact_count() == 0);
    CHECK(sim.blocks().vy[0] < 0.0);
  }
}

TEST_CASE("cohesion: a disc hanging from another disc parts at its own strength", "[cohesion]") {
  // The ceiling holds the upper disc firmly (strong material); the lower disc's weaker material
  // sets the disc-disc bond's strength (mixed pairs take the smaller cohesion).
  const double mass = kRho * kPi * kR * kR, c_weak = 10.0;
  Scene s;
  s.settings.gravity = {0, -1e-9};  // (nonzero: the force stage then applies gravity)
  s.add_material(cohesive(1000.0));
  s.add_material(cohesive(c_weak));
  test::segment(s, {-0.1, 0.0}, {0.1, 0.0});
  test::disc(s, 0.0, -kR + 1e-7, kR);
  const int lower = test::disc(s, 0.0, -3 * kR + 2e-7, kR, {}, 1);
  Simulation sim(s, unguarded());
  const double g = breaking_gravity(sim, lower, 10.0, 5.0);
  CHECK(g * mass == Approx(c_weak).epsilon(0.01));
  CHECK(sim.contact_count() == 1);  // the upper disc still hangs from the ceiling
}

TEST_CASE("cohesion: without it the same disc falls at once; with it, energy is conserved",
          "[cohesion]") {
  Scene s;
  s.add_material(cohesive(0.0));
  test::segment(s, {-0.1, 0.0}, {0.1, 0.0});
  test::disc(s, 0.0, -kR + 1e-7, kR);
  Simulation plain(s);
  plain.run(static_cast<std::uint64_t>(0.05 / plain.dt()));
  CHECK(plain.blocks().y[0] < -kR - 0.01);

  Scene b = s;
  b.materials[0] = cohesive(20.0, 1.0);  // no dashpot: an elastic bond oscillates
  b.settings.dt =
      5e-6;  // omega dt = 0.006: velocity Verlet's energy error (omega dt)^2 / 8 is 4e-6
  Simulation sim(b);
  sim.run(static_cast<std::uint64_t>(0.2 / sim.dt()));
  REQUIRE(sim.contact_count() == 1);
  const Energy e0 = sim.world().s.start_energy, e = sim.energy();
  const double scale = e.strain + e.kinetic;
  REQUIRE(scale > 0.0);
  CHECK(std::abs(e.total() - e0.total()) < 1e-3 * scale);
}
