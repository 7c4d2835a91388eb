// Wall contacts: a disc at a polyline's shared vertex gets one contact, not two; smooth joints
// (< 30 degrees) act as one wall; a box's inner corner gives two contacts.
#include <catch2/catch.hpp>

#include "helpers.hpp"

using namespace dem;

namespace {
Simulation at_rest(Scene s) {
  s.settings.gravity = {0, 0};
  return Simulation(std::move(s));
}
}  // namespace

TEST_CASE("a disc on a polyline's convex vertex gets one contact with force kn * overlap",
          "[walls]") {
  Scene s;
  s.add_material(test::material(2500, 1e5));
  test::polyline(s, {{-1, 0}, {0, 0.2}, {1, 0}});  // a peak with a sharp (> 30 deg) joint
  const double r = 0.01, overlap = 1e-4;
  test::disc(s, 0, 0.2 + r - overlap, r);
  Simulation sim = at_rest(s);
  const auto c = sim.contacts();
  REQUIRE(c.size() == 1);
  CHECK(c[0].fn == Approx(1e5 * overlap).epsilon(1e-9));
}

TEST_CASE("a smooth joint (10 degrees) acts as one wall for a disc touching both pieces",
          "[walls]") {
  Scene s;
  s.add_material(test::material(2500, 1e5));
  const double a = 10 * kPi / 180;
  test::polyline(s, {{-1, std::sin(a) * 1}, {0, 0}, {1, std::sin(a) * 1}});  // shallow valley
  const double r = 0.01;
  test::disc(s, 0, r - 1e-4, r);  // touches both pieces near the joint
  Simulation sim = at_rest(s);
  CHECK(sim.contacts().size() == 1);
}

TEST_CASE("a box's inner corner gives two contacts", "[walls]") {
  Scene s;
  s.add_material(test::material(2500, 1e5));
  test::polyline(s, {{0, 1}, {0, 0}, {1, 0}});
  const double r = 0.01;
  test::disc(s, r - 1e-4, r - 1e-4, r);
  Simulation sim = at_rest(s);
  const auto c = sim.contacts();
  REQUIRE(c.size() == 2);
  CHECK(c[0].fn == Approx(10.0).epsilon(1e-9));
  CHECK(c[1].fn == Approx(10.0).epsilon(1e-9));
}

TEST_CASE("a disc rolling across a smooth polyline joint keeps one contact", "[walls]") {
  Scene s;
  s.add_material(test::material(2500, 1e6, 0.5, 0.5));
  const double a = 8 * kPi / 180;
  test::polyline(s, {{-1, std::sin(a)}, {0, 0}, {2, -2 * std::sin(a)}});
  const double r = 0.01;
  test::disc(s, -0.05, 0.05 * std::tan(a) + r / std::cos(a) - 1e-5, r, {0.5, 0});
  Simulation sim(s);
  int max_contacts = 0;
  for (int k = 0; k < 20000; ++k) {
    sim.step();
    max_contacts = std::max(max_contacts, sim.contact_count());
  }
  CHECK(sim.blocks().x[0] > 0.05);  // it crossed the joint
  CHECK(max_contacts == 1);
}

TEST_CASE("a long horizontal floor stays one piece; discs roll on it as on a short one",
          "[walls]") {
  // A run-out floor 2 km long (1 mm discs): one piece, not one per search cell of its length.
  auto roll = [](double half_length, std::size_t* pieces) {
    Scene s;
    s.add_material(test::material(2500, 1e5, 0.5, 0.5));
    test::segment(s, {-half_length, 0}, {half_length, 0});
    for (int k = 0; k < 20; ++k)
      test::disc(s, 0.003 * k, 0.001 + 1e-5 * k, 0.001, {0.2, -0.01 * k});
    Simulation sim(std::move(s));
    *pieces = sim.walls().pieces.size();
    sim.run(3000);
    return sim.blocks();
  };
  std::size_t long_pieces = 0, short_pieces = 0;
  const BlockArrays a = roll(1000.0, &long_pieces), b = roll(0.5, &short_pieces);
  CHECK(long_pieces == 1);
  CHECK(short_pieces == 1);
  for (std::size_t k = 0; k < a.size(); ++k) {
    CHECK(a.x[k] == Approx(b.x[k]).margin(1e-9));
    CHECK(a.y[k] == Approx(b.y[k]).margin(1e-9));
    CHECK(a.spin[k] == Approx(b.spin[k]).margin(1e-6));
  }
  // A slanted line is still cut about a search cell long (its rectangle stays thin).
  Scene s;
  s.add_material(test::material(2500, 1e5));
  test::segment(s, {0, 0}, {1, 1});
  test::disc(s, 0.5, 0.52, 0.001);
  Simulation slanted(std::move(s));
  CHECK(slanted.walls().pieces.size() > 100);
}
