// Smooth single-contact cases of the study: binary impact (restitution, contact duration) and a
// disc rolling down an incline, against their analytic solutions.
#include <chrono>
#include <cmath>

#include "contact/restitution.hpp"
#include "measure.hpp"
#include "simulation.hpp"

namespace acc {

double wall_seconds() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

namespace {
dem::Material mat(double density, double kn, double friction, double e) {
  dem::Material m;
  m.name = "m";
  m.density = density;
  m.kn = kn;
  m.friction = friction;
  m.restitution = e;
  return m;
}
int disc(dem::Scene& s, dem::Vec2 p, double r, dem::Vec2 v = {}, double spin = 0.0) {
  dem::BlockSpec b;
  b.position = p;
  b.radius = r;
  b.velocity = v;
  b.spin = spin;
  return s.add_block(b);
}
}  // namespace

ImpactResult impact(double dt_safety, double e) {
  const double kn = 1e6, rho = 2000, r = 0.01, v0 = 0.5;
  dem::Scene s;
  s.settings.gravity = {0, 0};
  s.settings.dt_safety = dt_safety;
  s.add_material(mat(rho, kn, 0.0, e));
  const double gap = 1e-4;
  disc(s, {-r - gap, 0}, r, {v0, 0});
  disc(s, {r + gap, 0}, r, {-v0, 0});
  const double m = rho * dem::kPi * r * r, m_eff = 0.5 * m;
  const double omega = std::sqrt(kn / m_eff);
  const double zeta = dem::zeta_for_restitution(e);
  const double cn = 2.0 * zeta * std::sqrt(m_eff * kn);
  dem::Simulation sim(s, dem::SimulationOptions{1, 200});
  ImpactResult out;
  out.omega_dt = omega * sim.dt();
  const dem::BlockArrays& B = sim.blocks();
  auto overlap = [&] { return 2 * r - (B.x[1] - B.x[0]); };
  auto force = [&] { return kn * overlap() + cn * -(B.vx[1] - B.vx[0]); };  // unclamped law
  double t_touch = -1, t_release = -1, d_prev = overlap(), f_prev = 0, t_prev = 0;
  std::uint64_t n_touch = 0, n_release = 0;
  const double t0 = wall_seconds();
  while (sim.time() < 1.0) {
    sim.step();
    const double d = overlap(), t = sim.time();
    if (t_touch < 0 && d >= 0) {
      t_touch = t_prev + (t - t_prev) * (0 - d_prev) / (d - d_prev);
      n_touch = sim.steps();
    } else if (t_touch >= 0 && t_release < 0) {
      const double f = force();
      if (f <= 0) {
        t_release = t_prev + (t - t_prev) * f_prev / (f_prev - f);
        n_release = sim.steps();
      }
      f_prev = f;
    } else if (t_release >= 0 && d < -gap) {
      break;  // apart, the rebound speed is final
    }
    if (t_touch >= 0 && t_release < 0 && sim.steps() == n_touch) f_prev = force();
    d_prev = d, t_prev = t;
  }
  out.seconds = wall_seconds() - t0;
  out.steps = sim.steps();
  const double e_meas = (B.vx[1] - B.vx[0]) / (2 * v0);
  const double t_exact = dem::clamped_impact(zeta).duration / omega;
  out.restitution_err = std::abs(e_meas - e) / e;
  out.duration_err = std::abs((t_release - t_touch) - t_exact) / t_exact;
  out.steps_per_contact = static_cast<double>(n_release - n_touch);
  return out;
}

InclineResult incline(double dt_safety) {
  const double th = 20.0 * dem::kPi / 180.0, g = 9.81, r = 0.01, kn = 1e6, rho = 2500;
  dem::Scene s;
  s.settings.dt_safety = dt_safety;
  s.add_material(mat(rho, kn, 0.5, 0.5));
  const dem::Vec2 dir{std::cos(th), -std::sin(th)}, nrm{std::sin(th), std::cos(th)};
  dem::WallSpec w;
  w.points = {dir * -0.5, dir * 5.0};
  s.add_wall(w);
  const double m = rho * dem::kPi * r * r;
  const double settle = m * g * std::cos(th) / kn;  // static normal overlap
  disc(s, nrm * (r - settle), r);
  dem::Simulation sim(s, dem::SimulationOptions{1, 200});
  const dem::BlockArrays& B = sim.blocks();
  double st = 0, sv = 0, stt = 0, stv = 0;
  long n = 0;
  const double t0 = wall_seconds();
  while (sim.time() < 0.45) {
    sim.step();
    if (sim.time() < 0.05) continue;
    const double t = sim.time(), v = B.vx[0] * dir.x + B.vy[0] * dir.y;
    st += t, sv += v, stt += t * t, stv += t * v, ++n;
  }
  InclineResult out;
  out.seconds = wall_seconds() - t0;
  out.steps = sim.steps();
  const double slope = (n * stv - st * sv) / (n * stt - st * st);
  const double exact = 2.0 / 3.0 * g * std::sin(th);
  out.accel_err = std::abs(slope - exact) / exact;
  const double lever = r - settle;
  const double exact_lever = g * std::sin(th) / (1.0 + r * r / (2.0 * lever * lever));
  out.accel_err_lever = std::abs(slope - exact_lever) / exact_lever;
  return out;
}

}  // namespace acc
