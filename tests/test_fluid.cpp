// Pore fluid (effects/fluid.hpp): a disc sinking reaches the analytic terminal velocity of each
// drag law (within 2 %); a disc of the fluid's density floats neutrally; a light disc floats at
// the draft where the exact circular-segment area it displaces weighs what it does; a fluid
// moving sideways carries a disc at its speed; the energy balance closes.
#include <catch2/catch.hpp>

#include "effects/fluid.hpp"
#include "helpers.hpp"
#include "world.hpp"

using namespace dem;

namespace {
constexpr double kG = 9.81;

Scene fluid_scene(double rho_s, double r, FluidSpec f, double y = 0.0) {
  Scene s;
  s.add_material(test::material(rho_s, 1e6));
  test::disc(s, 0.0, y, r);
  s.set_fluid(f);
  return s;
}

double sink_speed(Scene s, double t_end) {
  Simulation sim(s);
  sim.run(static_cast<std::uint64_t>(t_end / sim.dt()));
  return -sim.blocks().vy[0];
}
}  // namespace

TEST_CASE("fluid: a sinking disc reaches the terminal velocity of its drag law", "[fluid]") {
  const double rho_s = 2650, r = 0.005, rho_f = 1000;
  FluidSpec f;
  f.level = 100.0;
  f.density = rho_f;
  SECTION("quadratic: u = sqrt(pi r (rho_s - rho_f) g / (rho_f Cd))") {
    f.drag = DragLaw::Quadratic;
    f.cd = 1.2;
    const double u = std::sqrt(kPi * r * (rho_s - rho_f) * kG / (rho_f * f.cd));
    CHECK(sink_speed(fluid_scene(rho_s, r, f), 2.0) == Approx(u).epsilon(0.02));
  }
  SECTION("linear: u = (rho_s - rho_f) pi r^2 g / (k mu)") {
    f.drag = DragLaw::Linear;
    f.viscosity = 10.0;
    const double u = (rho_s - rho_f) * kPi * r * r * kG / (f.linear * f.viscosity);
    CHECK(sink_speed(fluid_scene(rho_s, r, f), 2.0) == Approx(u).epsilon(0.02));
  }
  SECTION("combined: the positive root of 1/2 rho Cd D u^2 + k mu u = weight - buoyancy") {
    f.drag = DragLaw::Combined;
    f.viscosity = 0.5;
    const double a = 0.5 * rho_f * f.cd * 2 * r, b = f.linear * f.viscosity;
    const double w = (rho_s - rho_f) * kPi * r * r * kG;
    const double u = (-b + std::sqrt(b * b + 4 * a * w)) / (2 * a);
    CHECK(sink_speed(fluid_scene(rho_s, r, f), 2.0) == Approx(u).epsilon(0.02));
  }
}

TEST_CASE("fluid: a disc of the fluid's density floats neutrally", "[fluid]") {
  FluidSpec f;
  f.level = 1.0;
  f.density = 1000;
  Simulation sim(fluid_scene(1000, 0.01, f, 0.5));
  sim.run(static_cast<std::uint64_t>(1.0 / sim.dt()));
  CHECK(std::abs(sim.blocks().vy[0]) < 1e-9);
  CHECK(std::abs(sim.blocks().y[0] - 0.5) < 1e-9);
  // The same disc in air falls.
  Scene dry = fluid_scene(1000, 0.01, f, 0.5);
  dry.fluid.reset();
  Simulation air(dry);
  air.run(static_cast<std::uint64_t>(0.1 / air.dt()));
  CHECK(air.blocks().vy[0] == Approx(-kG * air.time()).epsilon(1e-6));
}

TEST_CASE("fluid: the submerged area of a disc is the exact circular segment", "[fluid]") {
  const double r = 0.3;
  CHECK(submerged_disc_area(r, 0.0) == 0.0);
  CHECK(submerged_disc_area(r, r) == Approx(0.5 * kPi * r * r).epsilon(1e-14));
  CHECK(submerged_disc_area(r, 2 * r) == Approx(kPi * r * r).epsilon(1e-14));
  // Against numerical integration of the chord width 2 sqrt(r^2 - (y - r)^2) from 0 to h.
  for (const double h : {0.05, 0.2, 0.41, 0.57}) {
    const int n = 200000;
    double a = 0.0;
    for (int k = 0; k < n; ++k) {
      const double y = (k + 0.5) * h / n - r;
      a += 2.0 * std::sqrt(r * r - y * y) * h / n;
    }
    CHECK(submerged_disc_area(r, h) == Approx(a).epsilon(1e-6));
  }
}

TEST_CASE("fluid: a light disc floats at the analytic draft", "[fluid]") {
  const double r = 0.05, rho_f = 1000;
  for (const double rho_s : {300.0, 500.0, 800.0}) {
    // Draft h: segment area A(h) = (rho_s / rho_f) pi r^2, by bisection.
    double lo = 0.0, hi = 2 * r;
    for (int k = 0; k < 200; ++k) {
      const double h = 0.5 * (lo + hi);
      const double c = r - h;
      const double area = r * r * std::acos(c / r) - c * std::sqrt(h * (2 * r - h));
      (area < rho_s / rho_f * kPi * r * r ? lo : hi) = h;
    }
    const double draft = 0.5 * (lo + hi);
    FluidSpec f;
    f.level = 0.0;
    f.density = rho_f;
    f.viscosity = 20.0;  // a viscous liquid damps the bobbing
    f.drag = DragLaw::Combined;
    Simulation sim(fluid_scene(rho_s, r, f, r));  // released from above the surface
    sim.run(static_cast<std::uint64_t>(4.0 / sim.dt()));
    INFO("rho_s " << rho_s);
    const double y_bottom = sim.blocks().y[0] - r;
    CHECK(-y_bottom == Approx(draft).epsilon(1e-4));
    CHECK(std::abs(sim.blocks().vy[0]) < 1e-6);
  }
}

TEST_CASE("fluid: a moving fluid carries a neutrally buoyant disc at its speed", "[fluid]") {
  FluidSpec f;
  f.level = 1.0;
  f.density = 1000;
  f.velocity = {0.3, 0.0};
  f.drag = DragLaw::Linear;
  f.viscosity = 1.0;
  // The fluid's work is booked with the force at the end of each drift (first order in dt):
  // dt / tau = 1e-4 for the drag's relaxation time tau = m / (k mu L) = 0.025 s.
  Scene s = fluid_scene(1000, 0.01, f, 0.5);
  s.settings.dt = 2.5e-6;
  Simulation sim(s);
  sim.run(static_cast<std::uint64_t>(0.5 / sim.dt()));
  CHECK(sim.blocks().vx[0] == Approx(0.3).epsilon(1e-6));
  // Energy: the fluid's work shows as boundary work, its drag as dissipation; the sum closes.
  const Energy e = sim.energy(), e0 = sim.world().s.start_energy;
  CHECK(e.dissipated > 0.0);
  CHECK(std::abs(e.total() - e0.total()) < 1e-3 * e.kinetic);
}

TEST_CASE("fluid: the stage is in the pipeline only with a fluid", "[fluid]") {
  FluidSpec f;
  f.level = 1.0;
  const auto has_fluid = [](const Simulation& sim) {
    for (const auto& e : sim.effects())
      if (e.find("pore fluid") != std::string::npos) return true;
    return false;
  };
  CHECK(has_fluid(Simulation(fluid_scene(2000, 0.01, f))));
  f.density = 0.0;  // no fluid
  CHECK(!has_fluid(Simulation(fluid_scene(2000, 0.01, f))));
  Scene none = fluid_scene(2000, 0.01, f);
  none.fluid.reset();
  CHECK(!has_fluid(Simulation(none)));
}
