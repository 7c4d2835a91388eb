// Long runs stay put and keep their energy (issue #9): a column of 200 discs stacked at rest
// and an elastic box of bouncing discs. The [long] variants run 1e6 steps (ctest label long);
// the others the same scenes for fewer steps (label stability).
#include <catch2/catch.hpp>
#include <cmath>

#include "../helpers.hpp"
#include "checks.hpp"

using namespace dem;

namespace {

// 200 equal discs stacked on a floor, placed at the analytic static equilibrium: the contact
// under the disc with j discs above it (itself included) carries j m g, so it overlaps j m g / kn.
void stacked_column(std::uint64_t steps) {
  const int n = 200;
  const double r = 0.005, rho = 2500, kn = 1e7, g = 9.81;
  Scene s;
  s.add_material(test::material(rho, kn, 0.5, 0.5));
  test::segment(s, {-0.1, 0}, {0.1, 0});
  const double m = rho * kPi * r * r;
  double y = r - n * m * g / kn;  // the floor contact carries all n discs
  for (int k = 0; k < n; ++k) {
    test::disc(s, 0.0, y, r);
    y += 2 * r - (n - 1 - k) * m * g / kn;  // the contact above disc k carries n - 1 - k discs
  }
  Simulation sim(s);
  std::vector<double> y0 = sim.blocks().y;
  const double e0 = test::mechanical(sim.energy());
  const double pe_scale = n * m * g * r;  // J, lifting the column by one radius
  double worst_ke = 0.0;
  const std::uint64_t chunk = steps / 20;
  for (int c = 0; c < 20; ++c) {
    sim.run(chunk);
    REQUIRE(test::all_finite(sim));
    worst_ke = std::max(worst_ke, sim.energy().kinetic);
  }
  INFO("steps " << sim.steps() << ", largest kinetic energy " << worst_ke << " J");
  const BlockArrays& B = sim.blocks();
  REQUIRE(B.size() == static_cast<std::size_t>(n));
  double drift = 0.0, sideways = 0.0;
  for (int k = 0; k < n; ++k) {
    drift = std::max(drift, std::abs(B.y[k] - y0[k]));
    sideways = std::max(sideways, std::abs(B.x[k]));
  }
  // No drift: every disc within 1e-9 of a radius of where it started, and exactly on its line.
  CHECK(drift < 1e-9 * r);
  CHECK(sideways == 0.0);
  // No creeping energy: the kinetic energy stays at round-off, the books balance.
  CHECK(worst_ke < 1e-15 * pe_scale);
  CHECK(std::abs(test::mechanical(sim.energy()) - e0) < 1e-12 * pe_scale);
  CHECK(sim.energy().dissipated < 1e-12 * pe_scale);
  // The right physics: each contact carries the weight above it.
  double worst = 0.0;
  for (const ContactInfo& c : sim.contacts()) {
    const int above = c.wall ? n : n - std::max(sim.index_of(c.a), sim.index_of(c.b));
    worst = std::max(worst, std::abs(c.fn - above * m * g) / (above * m * g));
  }
  CHECK(sim.contact_count() == n);
  CHECK(worst < 1e-9);
}

// A gas of 120 discs with random velocities (up to 0.7 m/s) in a closed box, no gravity,
// elastic (e = 1, no friction): kinetic + strain energy keeps within 0.1 % of its start.
// dt_safety = 0.1 (omega*dt of a pair about 0.06): each elastic collision then loses about
// 1e-6 of its energy (docs/accuracy-cost.md); at the default 0.2 (about 2e-5 per collision) the
// ~1e5 collisions of 1e6 steps lose 0.55 %. kn = 4e6 keeps the overlaps below 5 % of r.
void elastic_box(std::uint64_t steps) {
  Scene s;
  s.settings.gravity = {0, 0};
  s.settings.dt_safety = 0.1;
  s.add_material(test::material(2500, 4e6, 0.0, 1.0));
  test::polyline(s, {{0, 0}, {0.2, 0}, {0.2, 0.2}, {0, 0.2}}, true);
  std::uint64_t st = 11;
  auto u = [&] {
    st = st * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(st >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 10; ++j)
      test::disc(s, 0.01 + i * 0.016, 0.01 + j * 0.016, 0.004 + 0.002 * u(),
                 {u() - 0.5, u() - 0.5});
  Simulation sim(s);
  const double e0 = test::mechanical(sim.energy());
  double worst = 0.0;
  const std::uint64_t chunk = steps / 50;
  for (int c = 0; c < 50; ++c) {
    sim.run(chunk);
    REQUIRE(test::all_finite(sim));
    worst = std::max(worst, std::abs(test::mechanical(sim.energy()) - e0));
  }
  INFO("steps " << sim.steps() << ", largest energy error " << worst << " J of " << e0 << " J");
  CHECK(worst < 1e-3 * e0);
  CHECK(sim.energy().dissipated < 1e-3 * e0);
  // Nothing left the box or passed through another disc.
  const BlockArrays& B = sim.blocks();
  REQUIRE(B.size() == 120);
  for (std::size_t k = 0; k < B.size(); ++k) {
    CHECK(B.x[k] > 0.0);
    CHECK(B.x[k] < 0.2);
    CHECK(B.y[k] > 0.0);
    CHECK(B.y[k] < 0.2);
  }
  CHECK(sim.max_overlap_ratio() < 0.05);
}

}  // namespace

TEST_CASE("a column of 200 stacked discs stays at rest (1e5 steps)", "[stability]") {
  stacked_column(100000);
}
TEST_CASE("a column of 200 stacked discs stays at rest (1e6 steps)", "[long]") {
  stacked_column(1000000);
}
TEST_CASE("an elastic box keeps its energy within 0.1 % (1e5 steps)", "[stability]") {
  elastic_box(100000);
}
TEST_CASE("an elastic box keeps its energy within 0.1 % (1e6 steps)", "[long]") {
  elastic_box(1000000);
}
