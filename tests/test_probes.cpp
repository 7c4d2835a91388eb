// Probes against hand-computable cases: a block of discs moving at a known uniform velocity
// (no gravity) gives that velocity in every layer and the right depth at a station (level and
// inclined); a tracked disc in free fall follows the analytic parabola; the mass passing a
// station down a chute equals the mass that started upstream of it; the front, deposit and
// segregation of hand-placed discs; a scene's probes do not change its physics.
#include <catch2/catch.hpp>
#include <cmath>

#include "helpers.hpp"
#include "io/probe_csv.hpp"
#include "probe/probe_set.hpp"
#include "world.hpp"

using namespace dem;

namespace {

StationSpec station(const char* name, Vec2 from, Vec2 to, double width = 0.0, double layer = 0.0) {
  StationSpec s;
  s.name = name, s.from = from, s.to = to, s.width = width, s.layer = layer;
  return s;
}

// A rows x cols lattice of discs of radius r, spacing 2.5 r (not touching), in the frame of a
// bed through `a` with unit flow direction t and normal n, all moving at velocity U along t.
Scene moving_block(Vec2 a, Vec2 t, Vec2 n, int rows, int cols, double r, double U, double s0) {
  Scene sc;
  sc.settings.gravity = {0, 0};
  sc.add_material(test::material(2000, 1e5));
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const double along = s0 + j * 2.5 * r, up = r + i * 2.5 * r;
      const Vec2 p = a + t * along + n * up;
      test::disc(sc, p.x, p.y, r, t * U);
    }
  return sc;
}

}  // namespace

TEST_CASE("a block moving at a uniform velocity gives that profile and its depth", "[probes]") {
  const double theta = GENERATE(0.0, 0.5236);  // a level bed and a 30 degree bed
  const Vec2 t{std::cos(theta), std::sin(theta)}, n{-std::sin(theta), std::cos(theta)};
  const Vec2 a{0.3, 0.1};
  const double r = 0.01, U = 1.5;
  const int rows = 6, cols = 30;
  Scene sc = moving_block(a, t, n, rows, cols, r, U, -0.8);  // starts 0.8 m upstream
  sc.probes.stations.push_back(station("s", a, a + n * 0.5, 0.1, 0.02));
  sc.probes.every = 20;
  Simulation sim(sc);
  const double M = [&] {
    double m = 0;
    for (double x : sim.blocks().mass) m += x;
    return m;
  }();
  // The block passes the station completely: 0.8 m upstream to 0.8 - 29 * 2.5 r = 0.075 m
  // behind its rear at 1.5 m/s, so 0.7 s.
  sim.run(static_cast<std::uint64_t>(std::ceil(0.7 / sim.dt())));
  const StationProbe& p = sim.probes()->stations.at(0);
  const double depth = r + (rows - 1) * 2.5 * r + r;  // top of the highest row above the bed
  int seen = 0;
  for (const StationSample& s : p.samples) {
    if (s.count == 0) {
      CHECK(s.depth == 0.0);
      continue;
    }
    ++seen;
    CHECK(s.depth == Approx(depth).epsilon(1e-9));
    CHECK(s.u == Approx(U).epsilon(1e-12));
    int in_layers = 0;
    for (const StationLayer& L : s.layers) in_layers += L.count;
    CHECK(in_layers == s.count);
    // Layers 0.02 m thick; the rows sit at r + 2.5 r i = 0.01, 0.035, 0.06, ... 0.135 m.
    for (const StationLayer& L : s.layers) {
      const bool occupied = [&] {
        for (int i = 0; i < rows; ++i) {
          const double z = r + i * 2.5 * r;
          if (z >= L.z_lo - 1e-9 && z < L.z_hi + 1e-9) return true;  // a row on a boundary: either
        }
        return false;
      }();
      if (occupied && L.count > 0) {
        CHECK(L.u == Approx(U).epsilon(1e-12));
        CHECK(std::abs(L.v) < 1e-12);
      }
      if (!occupied) CHECK(L.count == 0);
      if (L.z_lo > depth) CHECK(L.count == 0);
    }
  }
  CHECK(seen > 5);
  // Every disc started upstream and passed: the net count, area and mass that crossed.
  const StationSample& last = p.samples.back();
  CHECK(last.passed_count == rows * cols);
  CHECK(last.passed_area == Approx(rows * cols * kPi * r * r).epsilon(1e-9));
  CHECK(last.passed_mass == Approx(M).epsilon(1e-9));
}

TEST_CASE("a tracked disc in free fall follows the analytic parabola", "[probes]") {
  Scene sc;
  sc.settings.gravity = {0, -9.81};
  sc.settings.dt = 1e-4;
  sc.add_material(test::material(2650, 1e6));
  const double x0 = 0.2, y0 = 3.0, vx0 = 1.2, vy0 = 2.5, spin = 4.0;
  test::disc(sc, 0.0, 0.0, 0.05);  // a second disc far away, so the tracked one is not index 0 only
  const int id = test::disc(sc, x0, y0, 0.02, {vx0, vy0});
  sc.blocks[id].spin = spin;
  sc.probes.tracked.push_back(id);
  sc.probes.every = 50;
  Simulation sim(sc);
  sim.run(8000);  // 0.8 s
  const TrackProbe* t = sim.probes()->track(id);
  REQUIRE(t);
  REQUIRE(t->samples.size() == 8000 / 50 + 1);
  for (std::size_t k = 0; k < t->samples.size(); ++k) {
    const TrackSample& s = t->samples[k];
    const double time = static_cast<double>(k) * 50 * 1e-4;
    // Velocity Verlet integrates a constant force exactly: rounding errors only.
    CHECK(s.time == Approx(time).margin(1e-12));
    CHECK(s.x == Approx(x0 + vx0 * time).margin(1e-10));
    CHECK(s.y == Approx(y0 + vy0 * time - 0.5 * 9.81 * time * time).margin(1e-10));
    CHECK(s.vx == Approx(vx0).margin(1e-10));
    CHECK(s.vy == Approx(vy0 - 9.81 * time).margin(1e-10));
    CHECK(s.spin == Approx(spin).margin(1e-12));
    CHECK(s.angle == Approx(spin * time).margin(1e-9));
  }
}

TEST_CASE("the mass passing a station down a chute equals the mass upstream of it", "[probes]") {
  // A 35 degree chute; discs start both sides of a station across it; after 1.2 s every disc
  // is downstream (checked from the final positions), and what crossed is exactly what was
  // upstream at the start.
  Scene sc;
  sc.settings.gravity = {0, -9.81};
  sc.settings.damping = DampingKind::None;
  sc.add_material(test::material(2500, 2e5, 0.3, 0.5));
  const double th = 35.0 * kPi / 180.0;
  const Vec2 t{std::cos(th), -std::sin(th)}, n{std::sin(th), std::cos(th)};
  const Vec2 top{0.0, 2.0};
  test::segment(sc, top - t * 0.1, top + t * 3.0);  // the bed
  std::uint64_t st = 7;
  auto u = [&] {
    st = st * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(st >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 25; ++j) {
      const double r = 0.008 + 0.004 * u();
      const Vec2 p = top + t * (0.03 + j * 0.026) + n * (0.013 + i * 0.026);
      test::disc(sc, p.x, p.y, r);
    }
  const Vec2 a = top + t * 0.45;  // some discs start downstream of the station
  sc.probes.stations.push_back(station("chute", a, a + n * 0.5));
  Simulation sim(sc);
  const StationFrame f = sim.probes()->stations[0].frame;
  auto side_mass = [&](bool downstream) {
    double m = 0;
    const BlockArrays& B = sim.blocks();
    for (std::size_t k = 0; k < B.size(); ++k) {
      const double d = (B.x[k] - f.a.x) * f.t.x + (B.y[k] - f.a.y) * f.t.y;
      if ((d >= 0) == downstream) m += B.mass[k];
    }
    return m;
  };
  const double up0 = side_mass(false);
  REQUIRE(up0 > 0.0);
  REQUIRE(side_mass(true) > 0.0);
  sim.run(static_cast<std::uint64_t>(std::ceil(1.2 / sim.dt())));
  REQUIRE(side_mass(false) == 0.0);  // all downstream now
  const StationSample& s = sim.probes()->stations[0].samples.back();
  CHECK(s.passed_mass == Approx(up0).epsilon(1e-12));
  // The depth seen while the flow passed: positive and below the initial 8 rows' thickness.
  double deepest = 0;
  for (const StationSample& x : sim.probes()->stations[0].samples)
    deepest = std::max(deepest, x.depth);
  CHECK(deepest > 0.02);
  CHECK(deepest < 0.3);
}

TEST_CASE("front, deposit and segregation of hand-placed discs", "[probes]") {
  Scene sc;
  sc.settings.gravity = {0, 0};
  sc.add_material(test::material(2000, 1e5));
  const double r = 0.01;
  // The main mass: a row of 6 touching discs (overlap 0.1 r) from x = 0 to 5 * 1.9 r, a small
  // disc on top of each; a pair 0.5 m ahead (touching); a lone disc 1 m ahead.
  for (int j = 0; j < 6; ++j) test::disc(sc, j * 1.9 * r, r, r);
  for (int j = 0; j < 6; ++j)
    test::disc(sc, j * 1.9 * r, r + 0.95 * 1.5 * r, 0.5 * r);  // overlap 0.075 r
  test::disc(sc, 0.5, r, r);
  test::disc(sc, 0.5 + 1.9 * r, r, r);
  test::disc(sc, 1.0, r, r);
  // Near-contacts: a disc 0.05 r from the pair's second disc joins it (gap 0.1 r by default,
  // wider than the search margin), one 0.5 r beyond that does not.
  const double x3 = 0.5 + 1.9 * r + 2.05 * r;
  test::disc(sc, x3, r, r);
  test::disc(sc, x3 + 2.5 * r, r, r);
  sc.probes.front = true;
  sc.probes.front_spec.percentile = 0.5;
  sc.probes.front_spec.bin = 0.05;
  sc.probes.segregation = true;
  Simulation sim(sc);
  const ProbeSet& P = *sim.probes();
  REQUIRE(P.fronts.size() == 1);
  const FrontSample& f = P.fronts[0];
  CHECK(f.main_count == 12);
  CHECK(f.main_front == Approx(5 * 1.9 * r + r));
  CHECK(f.main_rear == Approx(-r));
  CHECK(f.max_front == Approx(1.0 + r));
  CHECK(f.blocks == 17);
  // 17 centres: the median is the 9th smallest: x of the 5th column (two discs per column).
  CHECK(f.percentile_front == Approx(4 * 1.9 * r));
  const Groups groups = contact_groups(sim.world(), 0.1);
  CHECK(groups.size.size() == 4);  // the main mass, the pair and its neighbour, two lone discs
  CHECK(groups.label[15] == groups.label[13]);
  CHECK(groups.label[16] != groups.label[15]);
  CHECK(groups.size[groups.label[12]] == 3);
  // Deposit bins of 0.05 m from -0.05: the main mass lies in [-0.05, 0) and [0, 0.05), ...
  const auto bins = measure_deposit(sim.world(), P.front_spec);
  int total = 0;
  for (const DepositBin& b : bins) total += b.count;
  CHECK(total == 17);
  const DepositBin* first = nullptr;
  for (const DepositBin& b : bins)
    if (b.s_lo <= 0.0 && b.s_hi > 0.0) first = &b;
  REQUIRE(first);
  // Columns 0, 1, 2 (x = 0, 0.019, 0.038) are in [0, 0.05): top of the small discs, bed at 0.
  CHECK(first->count == 6);
  CHECK(first->thickness == Approx(r + 1.425 * r + 0.5 * r));
  // Segregation: large discs at y = r, small at y = 2.425 r: small ones are 1.425 r higher.
  const SegregationSample& g = P.segregations.at(0);
  CHECK(g.large == 11);
  CHECK(g.small == 6);
  CHECK(g.split == Approx(0.75 * r));
  CHECK(g.large_y == Approx(r));
  CHECK(g.small_y == Approx(2.425 * r));
  CHECK(g.difference == Approx(-1.425 * r));
  CHECK(g.index < 0.0);
  CHECK(g.local_difference == Approx(-1.425 * r));  // large and small share every column
}

TEST_CASE("probes are a stage only when declared and do not change the physics", "[probes]") {
  Scene a = moving_block({0, 0}, {1, 0}, {0, 1}, 4, 10, 0.01, 0.5, -0.3);
  a.settings.gravity = {0, -9.81};
  test::segment(a, {-1, 0}, {1, 0});
  Scene b = a;
  b.probes.stations.push_back(station("s", {0, 0}, {0, 0.3}));
  b.probes.tracked = {3, 7};
  b.probes.front = true;
  b.probes.segregation = true;
  Simulation sa(a), sb(b);
  const auto ea = sa.effects(), eb = sb.effects();
  CHECK(std::find(ea.begin(), ea.end(), "probes") == ea.end());
  CHECK(!sa.probes());
  CHECK(eb.back() == "probes");
  CHECK(std::vector<std::string>(eb.begin(), eb.end() - 1) == ea);
  sa.run(3000), sb.run(3000);
  CHECK(sa.state_hash() == sb.state_hash());
  CHECK(static_cast<int>(sb.probes()->tracks[1].samples.size()) == 3000 / sb.probes()->every() + 1);
}

TEST_CASE("bad probes are errors that name the key", "[probes]") {
  Scene sc = moving_block({0, 0}, {1, 0}, {0, 1}, 1, 2, 0.01, 0.0, 0.0);
  Scene s1 = sc;
  s1.probes.stations.push_back(station("s", {0, 0}, {0, 0}));
  try {
    Simulation sim(s1);
    FAIL("no error");
  } catch (const SceneError& e) {
    CHECK(e.key == "to");
  }
  Scene s2 = sc;
  s2.probes.tracked.push_back(5);
  try {
    Simulation sim(s2);
    FAIL("no error");
  } catch (const SceneError& e) {
    CHECK(e.key == "id");
  }
}
