// Rolling resistance (contact/rolling.hpp): a disc on an incline stays put while
// tan(theta) < mu_r and rolls with a = 2/3 g (sin theta - mu_r cos theta) beyond (within 2 %,
// no slip while tan(theta) <= 3 mu - 2 mu_r); a column of discs collapses into a steeper pile
// with rolling resistance than without; the rolling springs survive a checkpoint.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <map>

#include "helpers.hpp"
#include "world.hpp"

using namespace dem;

namespace {
constexpr double kG = 9.81, kR = 0.01;

struct InclineRun {
  double accel = 0.0;     // m/s^2, along the slope (down positive)
  double travel = 0.0;    // m, along the slope over the whole run
  double slip = 0.0;      // m, sliding at the contact: travel + r (angle turned), 0.05 to 0.45 s
  double end_spin = 0.0;  // rad/s
};

InclineRun incline(double theta_deg, double mu, double mu_r, double eta_r = 0.0) {
  const double t = theta_deg * kPi / 180.0;
  Scene s;
  Material m = test::material(2500, 1e6, mu, 0.5);
  m.rolling = mu_r;
  m.rolling_damping = eta_r;
  s.add_material(m);
  const Vec2 dir{std::cos(t), -std::sin(t)}, nrm{std::sin(t), std::cos(t)};
  test::segment(s, dir * -0.5, dir * 5.0);
  const double mass = 2500 * kPi * kR * kR;
  const double settle = mass * kG * std::cos(t) / 1e6;  // static normal overlap
  test::disc(s, nrm.x * (kR - settle), nrm.y * (kR - settle), kR);
  Simulation sim(s);
  const BlockArrays& B = sim.blocks();
  auto along = [&] { return B.vx[0] * dir.x + B.vy[0] * dir.y; };
  auto pos = [&] { return B.x[0] * dir.x + B.y[0] * dir.y; };
  const double p0 = pos();
  InclineRun out;
  while (sim.time() < 0.05) sim.step();
  const double t1 = sim.time(), v1 = along(), p1 = pos(), a1 = B.angle[0];
  while (sim.time() < 0.45) sim.step();
  out.accel = (along() - v1) / (sim.time() - t1);
  // Rolling without slip: the disc turns clockwise (angle < 0) by its travel over r.
  out.slip = (pos() - p1) + (B.angle[0] - a1) * (kR - settle);
  out.travel = pos() - p0;
  out.end_spin = B.spin[0];
  return out;
}

double rolling_accel(double theta_deg, double mu_r) {
  const double t = theta_deg * kPi / 180.0;
  return 2.0 / 3.0 * kG * (std::sin(t) - mu_r * std::cos(t));
}
}  // namespace

TEST_CASE("rolling resistance: a disc on an incline stays put while tan(theta) < mu_r",
          "[rolling]") {
  for (const double mu_r : {0.1, 0.3}) {
    const double theta = 0.9 * std::atan(mu_r) * 180.0 / kPi;
    const InclineRun r = incline(theta, 0.5, mu_r);
    INFO("mu_r " << mu_r << " theta " << theta << " travel " << r.travel);
    // Without rolling resistance it would have rolled 1/2 (2/3 g sin theta) t^2 > 0.09 m; here it
    // only rocks on its (undamped) rolling spring, by a fraction of a millimetre.
    CHECK(std::abs(r.travel) < 0.05 * kR);
  }
}

TEST_CASE("rolling resistance: beyond tan(theta) = mu_r it rolls with 2/3 g (sin - mu_r cos)",
          "[rolling]") {
  const double mu = 0.5;
  for (const auto& [theta, mu_r] : std::vector<std::pair<double, double>>{
           {1.15 * std::atan(0.1) * 180 / kPi, 0.1}, {15, 0.1}, {25, 0.3}, {30, 0.05}}) {
    REQUIRE(std::tan(theta * kPi / 180) <= 3 * mu - 2 * mu_r);  // rolls without slip
    const InclineRun r = incline(theta, mu, mu_r);
    INFO("theta " << theta << " mu_r " << mu_r);
    CHECK(r.accel == Approx(rolling_accel(theta, mu_r)).epsilon(0.02));
    CHECK(std::abs(r.slip) < 1e-3 * 0.5 * r.accel * (0.45 * 0.45 - 0.05 * 0.05));
  }
}

TEST_CASE("rolling resistance: its viscous part damps the rocking of a disc at rest", "[rolling]") {
  const double mu_r = 0.2, theta = 0.5 * std::atan(mu_r) * 180 / kPi;
  const InclineRun elastic = incline(theta, 0.5, mu_r, 0.0);
  const InclineRun damped = incline(theta, 0.5, mu_r, 0.5);
  CHECK(std::abs(damped.travel) < 0.05 * kR);
  // The undamped rolling spring keeps rocking; the damped one is at rest.
  CHECK(std::abs(damped.end_spin) < 1e-3 * std::abs(elastic.end_spin) + 1e-9);
}

namespace {
// The angle of repose from a draining heap: polydisperse discs fill a box on a long floor;
// the box's right side (a timed wall) goes away at 0.4 s and the discs flow out; after 2.5 s,
// the slope that stands against the left side. Measured robustly: the top surface in bins of
// one largest diameter, the bins between 25 % and 75 % of the heap's height right of its
// summit, and a least-squares line through them (the discs that rolled away lie below 25 %).
double pile_angle(double mu_r) {
  Scene s;
  Material m = test::material(2650, 1e5, 0.5, 0.3);
  m.rolling = mu_r;
  s.add_material(m);
  const double rmin = 1.5e-3, rmax = 2.5e-3, pitch = 2.02 * rmax, width = 16 * pitch;
  test::polyline(s, {{0.0, 0.3}, {0.0, 0.0}, {1.0, 0.0}});
  WallSpec gate;
  gate.kind = WallKind::Segment;
  gate.points = {{width + 0.5 * pitch, 0.0}, {width + 0.5 * pitch, 0.3}};
  gate.remove_at = 0.4;
  s.add_wall(gate);
  std::uint64_t st = 7;
  auto u = [&] {
    st = st * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(st >> 11) * 0x1.0p-53;
  };
  for (int j = 0; j < 25; ++j)
    for (int i = 0; i < 16; ++i)
      test::disc(s, pitch * (i + 0.5 + 0.25 * (j % 2)), rmax + pitch * j,
                 rmin + (rmax - rmin) * u());
  Simulation sim(s);
  sim.run(static_cast<std::uint64_t>(2.5 / sim.dt()));
  const BlockArrays& B = sim.blocks();
  std::map<long, double> top;  // bin -> highest disc top
  for (std::size_t k = 0; k < B.size(); ++k) {
    const long bin = std::lround(std::floor(B.x[k] / (2 * rmax)));
    top[bin] = std::max(top[bin], B.y[k] + B.radius[k]);
  }
  long summit = top.begin()->first;
  for (const auto& [b, y] : top)
    if (y > top[summit]) summit = b;
  const double h = top[summit];
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const auto& [b, y] : top) {
    if (b <= summit || y < 0.25 * h || y > 0.75 * h) continue;
    const double x = (b + 0.5) * 2 * rmax;
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
  }
  REQUIRE(n >= 3);
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return std::atan(std::abs(slope)) * 180 / kPi;
}
}  // namespace

TEST_CASE("rolling resistance: a pile stands steeper with it than without", "[rolling]") {
  const double plain = pile_angle(0.0), rolling = pile_angle(0.3);
  std::printf("angle of repose: %.1f deg without rolling resistance, %.1f deg with mu_r = 0.3\n",
              plain, rolling);
  CHECK(rolling > plain + 5.0);
  CHECK(rolling > 1.5 * plain);
}

TEST_CASE("rolling resistance: its springs survive a checkpoint (bit-identical restart)",
          "[rolling]") {
  Scene s;
  Material m = test::material(2500, 1e6, 0.5, 0.5);
  m.rolling = 0.2;
  s.add_material(m);
  test::polyline(s, {{-0.1, 0.2}, {-0.1, 0}, {0.1, 0}, {0.1, 0.2}});
  for (int k = 0; k < 12; ++k) {  // a small heap of spinning discs
    test::disc(s, -0.06 + 0.011 * k, 0.007 + 0.012 * (k % 3), 0.006, {0.1 * (k % 2), 0});
    s.blocks.back().spin = 5.0 * (k % 3) - 5.0;
  }
  Simulation a(s);
  a.run(2000);
  const World& w = a.world();
  bool loaded = false;
  for (std::size_t p = 0; p < w.s.pairs.size(); ++p)
    loaded |= w.s.pairs.active[p] && w.s.pairs.mr[p] != 0.0;
  for (std::size_t k = 0; k < w.s.wall_contacts.size(); ++k)
    loaded |= w.s.wall_contacts.active[k] && w.s.wall_contacts.mr[k] != 0.0;
  REQUIRE(loaded);
  a.write_checkpoint("test_rolling.sandck");
  Simulation b = Simulation::read_checkpoint("test_rolling.sandck");
  std::remove("test_rolling.sandck");
  a.run(1500), b.run(1500);
  CHECK(a.state_hash() == b.state_hash());
  // And the energy balance closes with the rolling springs' work and energy booked.
  const Energy e0 = a.world().s.start_energy, e = a.energy();
  CHECK(std::abs(e.total() - e0.total()) < 1e-3 * (std::abs(e0.potential) + 1e-9));
}

TEST_CASE("rolling resistance: removing a block or a wall keeps the other springs in place",
          "[rolling]") {
  Scene s;
  Material m = test::material(2500, 1e6, 0.5, 0.5);
  m.rolling = 0.2;
  s.add_material(m);
  test::polyline(s, {{-0.1, 0.2}, {-0.1, 0}, {0.1, 0}, {0.1, 0.2}});
  const int gate = test::segment(s, {0.045, 0.0}, {0.045, 0.2});
  for (int k = 0; k < 12; ++k) {
    test::disc(s, -0.06 + 0.009 * k, 0.007 + 0.012 * (k % 3), 0.006, {0.1 * (k % 2), 0});
    s.blocks.back().spin = 5.0 * (k % 3) - 5.0;
  }
  Simulation sim(s);
  sim.run(1500);
  const World& w = sim.world();
  const BlockArrays& B = w.s.blocks;
  // Each contact's rolling spring by (block id, partner id or -1 - wall group).
  auto springs = [&] {
    std::map<std::pair<int, int>, double> out;
    for (std::size_t p = 0; p < w.s.pairs.size(); ++p)
      if (w.s.pairs.active[p]) out[{B.id[w.s.pairs.i[p]], B.id[w.s.pairs.j[p]]}] = w.s.pairs.mr[p];
    for (std::size_t k = 0; k < w.s.wall_contacts.size(); ++k)
      if (w.s.wall_contacts.active[k])
        out[{B.id[w.s.wall_contacts.block[k]], -1 - w.s.wall_contacts.group[k]}] =
            w.s.wall_contacts.mr[k];
    return out;
  };
  const auto before = springs();
  int loaded = 0;
  for (const auto& [key, mr] : before) loaded += mr != 0.0 && key.first != 3 && key.second != 3;
  REQUIRE(loaded >= 3);
  sim.remove_block(3);
  const auto after = springs();
  for (const auto& [key, mr] : after) {
    INFO("contact " << key.first << ", " << key.second);
    REQUIRE(before.count(key) == 1);
    CHECK(mr == before.at(key));
  }
  CHECK(after.size() + std::count_if(before.begin(), before.end(),
                                     [](const auto& c) {
                                       return c.first.first == 3 || c.first.second == 3;
                                     }) ==
        before.size());
  sim.remove_wall(gate);
  for (std::size_t k = 0; k < w.s.wall_contacts.size(); ++k)
    if (!w.s.wall_contacts.active[k]) CHECK(w.s.wall_contacts.mr[k] == 0.0);
  sim.run(500);
}
