// Splines (LWall): a clamped x-monotone spline reproduces a cubic exactly; natural ends have zero
// curvature; chord-length splines pass through their points; cutting makes more pieces as
// max_curvature tightens, each turning by at most that and lying within the reported deviation of
// the curve; min_piece wins; the cut is linear in the number of points; a disc rolling without
// slip along a spline bed keeps kinetic + potential energy within 1 % and feels no force spikes at
// the joints.
#include <catch2/catch.hpp>
#include <chrono>

#include "geometry/spline.hpp"
#include "polygon_helpers.hpp"

using namespace dem;

namespace {
double cubic(double x) {
  return 0.3 * x * x * x - 0.5 * x * x + 0.2 * x + 1.0;
}
double dcubic(double x) {
  return 0.9 * x * x - 1.0 * x + 0.2;
}

std::vector<Vec2> samples(double (*f)(double), std::vector<double> xs) {
  std::vector<Vec2> p;
  for (double x : xs) p.push_back({x, f(x)});
  return p;
}

// Distance from q to the polyline.
double to_polyline(Vec2 q, const std::vector<Vec2>& line) {
  double best = INFINITY;
  for (std::size_t k = 1; k < line.size(); ++k) {
    const Vec2 a = line[k - 1], ab = line[k] - a;
    const double t = std::clamp(dot(q - a, ab) / norm2(ab), 0.0, 1.0);
    best = std::min(best, norm(q - (a + ab * t)));
  }
  return best;
}
}  // namespace

TEST_CASE("a clamped spline through x-monotone samples of a cubic reproduces it", "[spline]") {
  const auto p = samples(cubic, {0.0, 0.15, 0.4, 0.5, 0.9, 1.2, 1.3, 1.7, 2.0});
  const CubicSpline2D sp(p, true, std::atan(dcubic(0.0)), std::atan(dcubic(2.0)));
  REQUIRE(sp.by_x());
  double worst = 0.0;
  for (int k = 0; k <= 1000; ++k) {
    const double x = 2.0 * k / 1000;
    const Vec2 q = sp.point(x);
    worst = std::max({worst, std::abs(q.x - x), std::abs(q.y - cubic(x))});
  }
  CHECK(worst < 1e-12);
  CHECK(sp.d1(1.1).y == Approx(dcubic(1.1)).epsilon(1e-11));
}

TEST_CASE("natural ends have zero curvature; chord-length splines pass through their points",
          "[spline]") {
  const auto p = samples(cubic, {0.0, 0.3, 0.7, 1.2, 2.0});
  const CubicSpline2D a(p, false, 0, 0);
  CHECK(a.by_x());
  CHECK(std::abs(a.curvature(a.s_begin())) < 1e-12);
  CHECK(std::abs(a.curvature(a.s_end())) < 1e-12);
  // A bed that folds back (x not monotone): parametrised by chord length.
  const std::vector<Vec2> q{{0, 0}, {1, 0.2}, {1.5, 1}, {1, 1.8}, {0.2, 2}, {-0.3, 1.5}};
  const CubicSpline2D b(q, false, 0, 0);
  CHECK(!b.by_x());
  CHECK(std::abs(b.curvature(b.s_begin())) < 1e-12);
  CHECK(std::abs(b.curvature(b.s_end())) < 1e-12);
  const auto& s = b.knots();
  for (std::size_t k = 0; k < q.size(); ++k) {
    CHECK(b.point(s[k]).x == Approx(q[k].x).margin(1e-14));
    CHECK(b.point(s[k]).y == Approx(q[k].y).margin(1e-14));
  }
  // Clamped chord-length ends follow the given directions.
  const CubicSpline2D c(q, true, 0.0, kPi);
  CHECK(std::atan2(c.d1(c.s_begin()).y, c.d1(c.s_begin()).x) == Approx(0.0).margin(1e-12));
  CHECK(std::abs(std::atan2(c.d1(c.s_end()).y, c.d1(c.s_end()).x)) == Approx(kPi).epsilon(1e-12));
}

TEST_CASE("cutting: more pieces as max_curvature tightens, each within tolerance of the curve",
          "[spline]") {
  const std::vector<Vec2> q{{0, 0}, {1, 0.5}, {2, -0.3}, {3, 0.8}, {3.5, 0.2}, {4.2, 0.0}};
  const CubicSpline2D sp(q, false, 0, 0);
  std::size_t prev = 0;
  for (double turn : {0.4, 0.2, 0.1, 0.05, 0.025}) {
    const SplineCut cut = cut_spline(sp, turn, 1e-6);
    INFO("max_curvature " << turn << ": " << cut.points.size() - 1 << " pieces");
    CHECK(cut.points.size() - 1 > prev);
    prev = cut.points.size() - 1;
    CHECK(cut.max_turn <= turn);
    CHECK(cut.points.front() == sp.point(sp.s_begin()));
    CHECK(cut.points.back() == sp.point(sp.s_end()));
    // Independently sampled: every point of the curve lies within the reported deviation of the
    // polyline, and the deviation is within the sagitta bound of a piece turning by `turn`.
    double dev = 0.0, longest = 0.0;
    for (int k = 0; k <= 20000; ++k)
      dev = std::max(dev,
                     to_polyline(sp.point(sp.s_begin() + (sp.s_end() - sp.s_begin()) * k / 20000),
                                 cut.points));
    for (std::size_t k = 1; k < cut.points.size(); ++k)
      longest = std::max(longest, norm(cut.points[k] - cut.points[k - 1]));
    CHECK(dev <= cut.max_deviation * 1.001 + 1e-12);
    CHECK(cut.max_deviation <= 0.5 * longest * std::tan(0.5 * turn));
  }
}

TEST_CASE("the minimum piece length wins over max_curvature", "[spline]") {
  const std::vector<Vec2> q{{0, 0}, {1, 0.5}, {2, -0.3}, {3, 0.8}};
  const CubicSpline2D sp(q, false, 0, 0);
  const SplineCut cut = cut_spline(sp, 0.01, 0.3);
  for (std::size_t k = 1; k < cut.points.size(); ++k)
    CHECK(norm(cut.points[k] - cut.points[k - 1]) >= 0.3 * 0.999);
  CHECK(cut.max_turn > 0.01);  // the rule had to give way
}

TEST_CASE("the cut is linear in the number of points", "[spline]") {
  auto seconds = [](int n) {
    std::vector<Vec2> q;
    for (int k = 0; k < n; ++k) q.push_back({0.01 * k, 0.05 * std::sin(0.3 * k)});
    const auto t0 = std::chrono::steady_clock::now();
    const CubicSpline2D sp(q, false, 0, 0);
    const SplineCut cut = cut_spline(sp, 0.25, 1e-3);
    CHECK(cut.points.size() > 2);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  seconds(2000);
  const double a = seconds(10000), b = seconds(40000);
  INFO("10000 points: " << a << " s, 40000 points: " << b << " s");
  CHECK(b < 8.0 * a + 0.05);  // 4x the points: about 4x the time (quadratic would be 16x)
}

TEST_CASE("compile_walls reports a spline's deviation from its curve", "[spline]") {
  WallSpec w;
  w.kind = WallKind::Spline;
  w.points = {{0, 0}, {1, 0.5}, {2, -0.3}, {3, 0.8}};
  w.max_curvature = 0.1;
  const WallPieces wp = compile_walls({w}, 0.5, 1e-3);
  REQUIRE(wp.wall_deviation.size() == 1);
  CHECK(wp.wall_deviation[0] > 0.0);
  CHECK(wp.wall_deviation[0] ==
        cut_spline(CubicSpline2D(w.points, false, 0, 0), 0.1, 1e-3).max_deviation);
}

TEST_CASE("a disc rolls along a spline bed: energy within 1 %, no force spikes at the joints",
          "[spline]") {
  // Bowl y = x^2 through 13 points (natural ends), cut by the default rule (max_curvature 0.25
  // rad per piece: pieces 0.12-0.35 m, deviating up to 12 mm from the curve). Were the disc to
  // roll on the straight pieces, each joint turning by theta would kick it with a normal force
  // ~ v theta sqrt(kn m) / pi (several m g here); discs touch the curve itself, so the force
  // follows the smooth bed's and the energy is conserved.
  const double r = 0.02, kn = 1e5, g = 9.81, x0 = -0.4;
  Scene s;
  s.add_material(test::material(2500, kn, 1.0, 0.5));
  std::vector<Vec2> bed;
  for (int k = -6; k <= 6; ++k) bed.push_back({0.1 * k, 0.01 * k * k});
  WallSpec w;
  w.kind = WallKind::Spline;
  w.points = bed;
  s.add_wall(w);
  const double m = 2500 * kPi * r * r;
  const CubicSpline2D sp(bed, false, 0, 0);
  const Vec2 t0 = sp.d1(x0) / norm(sp.d1(x0)), n0 = perp(t0);
  const Vec2 c0 = sp.point(x0) + n0 * (r - m * g * n0.y / kn);  // resting, static overlap
  test::disc(s, c0.x, c0.y, r);
  Simulation sim(s);
  INFO(sim.walls().pieces.size() << " pieces, deviation " << sim.walls().wall_deviation[0] << " m");
  auto mech = [&] {
    const Energy e = sim.energy();
    return e.kinetic + e.potential + e.strain;
  };
  const double e0 = mech(), drop = m * g * (c0.y - r);
  double worst_energy = 0.0, worst_force = 0.0, worst_jump = 0.0, x_max = -1.0, fn_prev = -1.0;
  int max_contacts = 0;
  while (sim.time() < 2.0) {
    sim.step();
    x_max = std::max(x_max, sim.blocks().x[0]);
    worst_energy = std::max(worst_energy, std::abs(mech() - e0));
    const auto c = sim.contacts();
    max_contacts = std::max(max_contacts, static_cast<int>(c.size()));
    if (c.size() != 1 || sim.time() < 0.1) continue;
    // The smooth bed's normal force at the contact: m (g cos a + v^2 kappa_c), kappa_c the
    // curvature of the centre's path (radius 1/kappa - r).
    const Vec2 d = sp.d1(c[0].x), dd = sp.d2(c[0].x);
    const double sp1 = norm(d), kappa = cross(d, dd) / (sp1 * sp1 * sp1);
    const double v2 =
        sim.blocks().vx[0] * sim.blocks().vx[0] + sim.blocks().vy[0] * sim.blocks().vy[0];
    const double expect = m * (g * d.x / sp1 + v2 * kappa / (1.0 - r * kappa));
    worst_force = std::max(worst_force, std::abs(c[0].fn - expect));
    if (fn_prev >= 0.0) worst_jump = std::max(worst_jump, std::abs(c[0].fn - fn_prev));
    fn_prev = c[0].fn;
  }
  INFO("energy drift " << worst_energy / drop << " of the drop, force deviation "
                       << worst_force / (m * g) << " m g, largest step-to-step change "
                       << worst_jump / (m * g) << " m g, x_max " << x_max);
  CHECK(sim.walls().pieces.size() > 8);  // the default rule really cut the bowl
  CHECK(x_max > 0.3);                    // it rolled through the bottom and up the other side
  CHECK(max_contacts == 1);
  CHECK(worst_energy < 0.01 * drop);
  CHECK(worst_force < 0.05 * m * g);
  CHECK(worst_jump < 0.01 * m * g);  // a joint kick would change fn by tens of % in one step
}
