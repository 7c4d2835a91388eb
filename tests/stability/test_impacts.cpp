// Fast and awkward impacts (issue #9): a 50 m/s projectile against a thin wall and against
// polyline joints must not tunnel, and polygons meeting vertex on vertex give no NaN and no force
// jump. With contacts stiff enough that the peak overlap stays below 5 % of the radius
// (CLARIFICATIONS.md), no crossing is possible: dt <= critical <= 2 / sqrt(12 kn / m), so a block
// moves at most 0.58 v sqrt(m / kn) = 0.58 of the peak overlap per step, and the search re-runs
// whenever the fastest block has used half its margin. With softer contacts the disc passes by
// the model's own physics; the overlap ratio (the warning of sand-run) then says so.
#include <catch2/catch.hpp>
#include <cmath>

#include "../helpers.hpp"
#include "../polygon_helpers.hpp"
#include "checks.hpp"

using namespace dem;

namespace {

struct Shot {
  double peak_overlap = 0.0;  // largest max_overlap_ratio seen
  Vec2 end_position, end_velocity;
  bool crossed = false;  // the centre went to the far side of the wall's line
  int most_contacts = 0;
};

// A disc (r = 10 mm, 2500 kg/m^3) shot at 50 m/s along `dir` from 0.1 m before `target`,
// towards walls through `target`; `far_side(p)` says whether p is beyond the wall.
template <class FarSide>
Shot shoot(Scene s, Vec2 target, Vec2 dir, FarSide far_side, double seconds = 0.006) {
  const double r = 0.01, v = 50.0;
  test::disc(s, target.x - dir.x * 0.1, target.y - dir.y * 0.1, r, dir * v);
  Simulation sim(s);
  Shot out;
  while (sim.time() < seconds) {
    sim.step();
    out.peak_overlap = std::max(out.peak_overlap, sim.max_overlap_ratio());
    out.most_contacts = std::max(out.most_contacts, sim.contact_count());
    const Vec2 p{sim.blocks().x[0], sim.blocks().y[0]};
    out.crossed = out.crossed || far_side(p);
  }
  REQUIRE(test::all_finite(sim));
  out.end_position = {sim.blocks().x[0], sim.blocks().y[0]};
  out.end_velocity = {sim.blocks().vx[0], sim.blocks().vy[0]};
  return out;
}

Scene stiff_scene(double kn, double e, double friction = 0.5) {
  Scene s;
  s.settings.gravity = {0, 0};
  s.add_material(test::material(2500, kn, friction, e));
  return s;
}

// Peak overlap of an elastic disc-wall impact at 50 m/s: v sqrt(m / kn), as a share of r.
double expected_overlap(double kn) {
  const double m = 2500 * kPi * 0.01 * 0.01;
  return 50.0 * std::sqrt(m / kn) / 0.01;
}

}  // namespace

TEST_CASE("a 50 m/s disc bounces off a thin wall and never passes it", "[stability]") {
  const double kn = 1e11, e = 0.5;
  REQUIRE(expected_overlap(kn) < 0.05);
  Scene s = stiff_scene(kn, e);
  test::segment(s, {0, -0.5}, {0, 0.5});
  SECTION("head on") {
    const Shot r = shoot(s, {0, 0}, {1, 0}, [](Vec2 p) { return p.x >= 0.0; });
    CHECK_FALSE(r.crossed);
    CHECK(r.peak_overlap < 0.05);
    CHECK(r.peak_overlap > 0.5 * expected_overlap(kn));  // it did hit
    CHECK(r.end_position.x < -0.01);
    CHECK(r.end_velocity.x == Approx(-e * 50.0).epsilon(0.01));
    CHECK(std::abs(r.end_velocity.y) < 1e-9);
  }
  SECTION("at 60 degrees from the normal, with friction") {
    const double a = 60.0 * kPi / 180.0;
    const Shot r = shoot(s, {0, 0}, {std::cos(a), std::sin(a)}, [](Vec2 p) { return p.x >= 0.0; });
    CHECK_FALSE(r.crossed);
    CHECK(r.peak_overlap < 0.05);
    CHECK(r.end_velocity.x == Approx(-e * 50.0 * std::cos(a)).epsilon(0.01));
    CHECK(r.end_velocity.y < 50.0 * std::sin(a));  // friction took some tangential speed
    CHECK(r.end_velocity.y > 0.0);
  }
}

TEST_CASE("a 50 m/s disc against polyline joints: no tunnelling, one push", "[stability]") {
  // Frictionless, so that the rebound is e v0 exactly in the V too (with friction the arms'
  // tangential forces also push back and take energy).
  const double kn = 1e11, e = 0.5;
  Scene s = stiff_scene(kn, e, 0.0);
  const Vec2 down{0, -1};
  SECTION("a smooth convex joint (22.6 degree bend), hit on the vertex") {
    test::polyline(s, {{-0.5, -0.1}, {0, 0}, {0.5, -0.1}});
    const Shot r = shoot(s, {0, 0}, down, [](Vec2 p) { return p.y <= 0.0; });
    CHECK_FALSE(r.crossed);
    CHECK(r.peak_overlap < 0.05);
    CHECK(r.most_contacts == 1);
    CHECK(r.end_velocity.y == Approx(e * 50.0).epsilon(0.01));
    CHECK(std::abs(r.end_velocity.x) < 1e-6);
  }
  SECTION("a sharp convex joint (90 degrees), hit on the vertex") {
    test::polyline(s, {{-0.5, -0.5}, {0, 0}, {0.5, -0.5}});
    const Shot r = shoot(s, {0, 0}, down, [](Vec2 p) { return p.y <= 0.0; });
    CHECK_FALSE(r.crossed);
    CHECK(r.peak_overlap < 0.05);
    CHECK(r.most_contacts == 1);  // the vertex belongs to one piece
    CHECK(r.end_velocity.y == Approx(e * 50.0).epsilon(0.01));
    CHECK(std::abs(r.end_velocity.x) < 1e-6);
  }
  SECTION("a sharp concave joint (a 90 degree V), hit along its bisector") {
    test::polyline(s, {{-0.5, 0.5}, {0, 0}, {0.5, 0.5}});
    // Beyond either arm: below the lines y = |x| by more than the disc's radius would allow.
    const double r0 = 0.01;
    const Shot r =
        shoot(s, {0, r0 * std::sqrt(2.0)}, down, [&](Vec2 p) { return p.y <= std::abs(p.x); });
    CHECK_FALSE(r.crossed);
    CHECK(r.peak_overlap < 0.05);
    CHECK(r.most_contacts == 2);  // one per arm; together they push straight back
    CHECK(r.end_velocity.y == Approx(e * 50.0).epsilon(0.01));
    CHECK(std::abs(r.end_velocity.x) < 1e-6);
  }
}

TEST_CASE("with contacts too soft for 50 m/s the disc passes, and the overlap says so",
          "[stability]") {
  const double kn = 1e6;  // peak overlap would be 4.4 radii
  REQUIRE(expected_overlap(kn) > 1.0);
  Scene s = stiff_scene(kn, 1.0);
  test::segment(s, {0, -0.5}, {0, 0.5});
  const Shot r = shoot(s, {0, 0}, {1, 0}, [](Vec2 p) { return p.x >= 0.0; });
  CHECK(r.crossed);              // the model's own physics: the spring cannot stop it
  CHECK(r.peak_overlap > 0.05);  // what sand-run's overlap warning reads
}

TEST_CASE("polygons meeting vertex on vertex: no NaN, no force jump", "[stability]") {
  // Two squares turned by 45 degrees (diamonds) approach tip to tip along x, head on and with
  // the tips offset sideways by a quarter of the half diagonal; frictionless and elastic.
  const double h = 0.02;  // m, half diagonal
  const double kn = 1e6, v = 1.0;
  for (double offset : {0.0, 0.25 * h}) {
    Scene s;
    s.settings.gravity = {0, 0};
    s.add_material(test::material(2500, kn, 0.0, 1.0));
    const double side = h * std::sqrt(2.0);
    test::polygon(s, test::rect(side, side, {-h - 0.002, 0}, kPi / 4), {v, 0});
    test::polygon(s, test::rect(side, side, {h + 0.002, offset}, kPi / 4), {-v, 0});
    Simulation sim(s);
    const double e0 = test::mechanical(sim.energy());
    const double px0 = 0.0;
    double worst_jump = 0.0, peak = 0.0, f_prev = 0.0;
    bool touched = false;
    while (sim.time() < 0.05) {
      sim.step();
      REQUIRE(test::all_finite(sim));
      double f = 0.0;
      for (const ContactInfo& c : sim.contacts()) f += std::hypot(c.fn, c.ft);
      REQUIRE(std::isfinite(f));
      touched = touched || f > 0.0;
      worst_jump = std::max(worst_jump, std::abs(f - f_prev));
      peak = std::max(peak, f);
      f_prev = f;
    }
    INFO("offset " << offset << ": peak force " << peak << " N, largest change in one step "
                   << worst_jump);
    REQUIRE(touched);
    // No jump: the force changes in small steps relative to its peak (a collision takes
    // dozens of steps at this dt; a jump would be a share of the peak in one step).
    CHECK(worst_jump < 0.2 * peak);
    const BlockArrays& B = sim.blocks();
    const double px = B.mass[0] * B.vx[0] + B.mass[1] * B.vx[1];
    const double py = B.mass[0] * B.vy[0] + B.mass[1] * B.vy[1];
    CHECK(std::abs(px - px0) < 1e-9 * B.mass[0] * v);  // momentum is conserved
    CHECK(std::abs(py) < 1e-9 * B.mass[0] * v);
    CHECK(std::abs(test::mechanical(sim.energy()) - e0) < 0.01 * e0);  // elastic
    CHECK(sim.energy().dissipated < 0.01 * e0);
    CHECK(B.vx[0] < 0.0);  // they bounced apart
    CHECK(B.vx[1] > 0.0);
    if (offset == 0.0) {
      CHECK(B.vx[0] == Approx(-v).epsilon(0.01));  // head on: a clean elastic rebound
      CHECK(std::abs(B.spin[0]) < 1e-6);
    }
  }
}
