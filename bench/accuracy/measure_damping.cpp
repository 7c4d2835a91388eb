// Damping cases of the study: what a damping kind buys (settling a pile to rest in fewer steps)
// and what it costs in accuracy (the error it makes in a free fall, a motion it should not touch).
#include <cmath>

#include "measure.hpp"
#include "model/generate.hpp"
#include "simulation.hpp"

namespace acc {

namespace {
dem::Material glass() {
  dem::Material m;
  m.name = "glass";
  m.density = 2500;
  m.kn = 1e6;
  m.friction = 0.5;
  m.restitution = 0.7;
  return m;
}
void set_damping(dem::Scene& s, dem::DampingKind kind, double value) {
  s.settings.damping = kind;
  s.settings.damping_value = value;
}

double free_fall_error(dem::DampingKind kind, double value) {
  dem::Scene s;
  set_damping(s, kind, value);
  s.add_material(glass());
  dem::BlockSpec b;
  b.radius = 0.005;
  s.add_block(b);
  dem::Simulation sim(s, dem::SimulationOptions{1, 200});
  const auto n = static_cast<std::uint64_t>(std::llround(0.2 / sim.dt()));
  sim.run(n);
  const double exact = 0.5 * 9.81 * sim.time() * sim.time();
  return std::abs(-sim.blocks().y[0] - exact) / exact;
}
}  // namespace

DampingResult damping_case(dem::DampingKind kind, double value) {
  DampingResult out;
  out.label = dem::to_string(kind);
  out.fall_err = free_fall_error(kind, value);
  dem::Scene s;
  set_damping(s, kind, value);
  s.add_material(glass());
  dem::WallSpec w;
  w.kind = dem::WallKind::Polyline;
  w.points = {{0, 0.4}, {0, 0}, {0.1, 0}, {0.1, 0.4}};
  s.add_wall(w);
  dem::GenerateSpec g;
  g.region = dem::Box{{0.0, 0.0}, {0.1, 0.2}};
  g.r_min = 0.0045, g.r_max = 0.005;
  g.layout = dem::Layout::Regular;
  g.seed = 3;
  dem::generate_discs(s, g);
  dem::Simulation sim(s, dem::SimulationOptions{1, 200});
  const double pe0 = sim.energy().potential;
  const double cap = 2.0;  // s of simulated time
  const double t0 = wall_seconds();
  while (sim.time() < cap) {
    sim.run(200);
    const dem::Energy e = sim.energy();
    const double released = pe0 - e.potential;
    if (released > 0 && e.kinetic < 1e-6 * released) {
      out.settled = true;
      break;
    }
  }
  out.settle_seconds = wall_seconds() - t0;
  out.settle_steps = sim.steps();
  double weight = 0.0, support = 0.0;
  const dem::BlockArrays& B = sim.blocks();
  for (std::size_t k = 0; k < B.size(); ++k) weight += B.mass[k] * 9.81;
  for (const dem::ContactInfo& c : sim.contacts())
    if (c.wall) support += c.fn * c.ny + c.ft * c.nx;  // fy on the block (disc_wall.hpp)
  out.floor_err = std::abs(support - weight) / weight;
  return out;
}

}  // namespace acc
