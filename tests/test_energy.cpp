// Energy conservation: elastic discs (no friction, no damping) in a closed box without
// gravity keep kinetic + strain energy within 0.1 % over 1e5 steps; with friction and damping
// the book-keeping (kinetic + potential + strain + dissipated) balances.
#include <catch2/catch.hpp>

#include "helpers.hpp"

using namespace dem;

namespace {
Scene box_of_discs(double friction, double e, bool gravity, double dt_safety) {
  Scene s;
  s.settings.dt_safety = dt_safety;
  if (!gravity) s.settings.gravity = {0, 0};
  s.add_material(test::material(2500, 1e5, friction, e));
  const double L = 0.1;
  test::polyline(s, {{0, 0}, {L, 0}, {L, L}, {0, L}}, true);
  std::uint64_t state = 12345;
  auto u = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      test::disc(s, 0.006 + i * 0.0078, 0.006 + j * 0.0078, 0.003 + 0.0005 * u(),
                 {0.4 * (u() - 0.5), 0.4 * (u() - 0.5)});
  return s;
}
}  // namespace

// dt_safety 0.1: omega*dt = 0.08 for a disc pair (each elastic collision then changes its
// pair's energy by ~1e-6; 1e5 steps hold ~2e4 collisions).
TEST_CASE("elastic discs in a box conserve energy within 0.1% over 1e5 steps", "[energy]") {
  Simulation sim(box_of_discs(0.0, 1.0, false, 0.1));
  const Energy e0 = sim.energy();
  double worst = 0.0;
  int contacts_seen = 0;
  for (int k = 0; k < 100; ++k) {
    sim.run(1000);
    const Energy e = sim.energy();
    worst = std::max(worst, std::abs(e.kinetic + e.strain - e0.kinetic - e0.strain));
    contacts_seen += sim.contact_count();
  }
  INFO("worst drift " << worst / e0.kinetic << " dt " << sim.dt());
  CHECK(contacts_seen > 100);  // the discs really collide
  CHECK(worst < 1e-3 * e0.kinetic);
  CHECK(sim.energy().dissipated < 1e-3 * e0.kinetic);
}

TEST_CASE("with friction, dashpots and gravity the energy balance holds", "[energy]") {
  Simulation sim(box_of_discs(0.5, 0.5, true, 0.2));
  const Energy e0 = sim.energy();
  sim.run(60000);  // the discs fall, collide and settle
  const Energy e = sim.energy();
  INFO("kinetic " << e.kinetic << " dissipated " << e.dissipated << " total " << e.total());
  CHECK(e.kinetic < 1e-4 * e.dissipated);                    // settled
  CHECK(e.dissipated > 0.9 * (e0.potential - e.potential));  // the fall's energy went somewhere
  CHECK(std::abs(e.total() - e0.total()) < 1e-3 * e.dissipated);
}
