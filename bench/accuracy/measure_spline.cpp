// Spline bed case of the study: how finely a cubic-spline bed (LWall) is cut (max_curvature)
// against the deviation of the pieces from the true curve and a rolling disc's travel time,
// compared with rolling without slip on the true curve (centre on the curve offset by r, speed
// from energy: 3/4 m v^2 = 3/4 m v0^2 + m g (y0 - y), since omega = v / r on any curve).
#include <cmath>
#include <limits>

#include "geometry/closest_point.hpp"
#include "geometry/spline.hpp"
#include "measure.hpp"
#include "model/wall_pieces.hpp"
#include "simulation.hpp"

namespace acc {

namespace {
const std::vector<dem::Vec2> kBed = {{0, 0.5}, {0.4, 0.2}, {0.8, 0.05}, {1.2, 0.0}, {1.6, 0.0}};
constexpr double kR = 0.01, kV0 = 0.3, kXStart = 0.1, kXEnd = 1.5, kG = 9.81;

dem::Vec2 offset_point(const dem::CubicSpline2D& sp, double s) {
  const dem::Vec2 d = sp.d1(s);
  return sp.point(s) + dem::Vec2{-d.y, d.x} * (kR / dem::norm(d));
}

// Parameter where the offset curve's x reaches x (bisection; x increases along the bed).
double s_at_centre_x(const dem::CubicSpline2D& sp, double x) {
  double lo = sp.s_begin(), hi = sp.s_end();
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (offset_point(sp, mid).x < x ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double exact_travel(const dem::CubicSpline2D& sp) {
  const double s0 = s_at_centre_x(sp, kXStart), s1 = s_at_centre_x(sp, kXEnd);
  const double y0 = offset_point(sp, s0).y;
  const int n = 200000;
  const double h = (s1 - s0) / n;
  double t = 0.0;
  dem::Vec2 prev = offset_point(sp, s0);
  for (int k = 1; k <= n; ++k) {
    const dem::Vec2 c = offset_point(sp, s0 + k * h);
    const dem::Vec2 mid = offset_point(sp, s0 + (k - 0.5) * h);
    const double v = std::sqrt(kV0 * kV0 + 4.0 / 3.0 * kG * (y0 - mid.y));
    t += dem::norm(c - prev) / v;
    prev = c;
  }
  return t;
}

// Largest distance from the true curve to the polyline, sampling the curve.
double polyline_deviation(const dem::CubicSpline2D& sp, const std::vector<dem::Vec2>& line) {
  double worst = 0.0;
  const int n = 20000;
  for (int k = 0; k <= n; ++k) {
    const dem::Vec2 p = sp.point(sp.s_begin() + (sp.s_end() - sp.s_begin()) * k / n);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
      best = std::min(best, dem::norm(p - dem::closest_on_segment(p, line[i], line[i + 1]).point));
    worst = std::max(worst, best);
  }
  return worst;
}
}  // namespace

SplineResult spline_bed(double max_curvature) {
  const dem::CubicSpline2D sp(kBed, false, 0.0, 0.0);
  dem::Scene s;
  s.settings.dt_safety = 0.2;
  dem::Material m;
  m.name = "rock";
  m.density = 2500;
  m.kn = 1e6;
  m.friction = 0.5;
  m.restitution = 0.5;
  s.add_material(m);
  dem::WallSpec w;
  w.kind = dem::WallKind::Spline;
  w.points = kBed;
  w.max_curvature = max_curvature;
  s.add_wall(w);
  // Discs touch the curve itself (the pieces are its search primitives and the polygons' bed):
  // the disc starts resting on the curve.
  const double s0 = s_at_centre_x(sp, kXStart);
  const dem::Vec2 q = sp.point(s0);
  dem::BlockSpec b;
  b.radius = kR;
  b.position = {kXStart, 1.0};
  s.add_block(b);
  const dem::Vec2 d = sp.d1(s0), t = d / dem::norm(d), n{-t.y, t.x};
  const double mass = m.density * dem::kPi * kR * kR;
  const double settle = mass * kG * n.y / m.kn;
  s.blocks[0].position = q + n * (kR - settle);
  s.blocks[0].velocity = t * kV0;
  s.blocks[0].spin = -kV0 / kR;
  dem::Simulation sim(s, dem::SimulationOptions{1, 200});
  SplineResult out;
  std::vector<dem::Vec2> lwall;  // the LWall polyline: the spline's segments, as cut
  for (const dem::WallPiece& p : sim.walls().pieces)
    if (p.spline >= 0 && p.t0 == 0.0) lwall.push_back(p.la);
  if (!sim.walls().pieces.empty()) lwall.push_back(sim.walls().pieces.back().lb);
  out.pieces = static_cast<int>(lwall.size()) - 1;
  out.engine_deviation = sim.walls().wall_deviation[0];
  out.deviation = polyline_deviation(sp, lwall);
  out.travel_exact = exact_travel(sp);
  const dem::BlockArrays& B = sim.blocks();
  const double x_begin = B.x[0];
  double x_prev = x_begin, t_prev = 0.0, t_start = -1.0;
  const double w0 = wall_seconds();
  while (sim.time() < 10.0) {
    sim.step();
    const double x = B.x[0];
    if (t_start < 0 && x >= kXStart)
      t_start = t_prev + (sim.time() - t_prev) * (kXStart - x_prev) / (x - x_prev);
    if (x >= kXEnd) {
      out.travel =
          t_prev + (sim.time() - t_prev) * (kXEnd - x_prev) / (x - x_prev) - std::max(t_start, 0.0);
      break;
    }
    x_prev = x, t_prev = sim.time();
  }
  out.seconds = wall_seconds() - w0;
  out.steps = sim.steps();
  return out;
}

}  // namespace acc
