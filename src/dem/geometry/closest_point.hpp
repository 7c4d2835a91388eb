// Closest points on wall primitives (segments and circular arcs) to a point.
// Rationale: pure functions, shared by the contact kernels and the tests; each returns the
// closest point and the parameter that says which feature (interior or an end) it lies on.
#pragma once
#include "geometry/vec2.hpp"

namespace dem {

struct ClosestPoint {
  Vec2 point;       // m, closest point on the primitive
  double t = 0.0;   // segment: 0..1 along a->b; arc: 0..1 along the sweep
  int feature = 0;  // 0 interior, 1 start end, 2 finish end
};

inline ClosestPoint closest_on_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = norm2(ab);
  if (len2 <= 0.0) return {a, 0.0, 1};
  const double t = dot(p - a, ab) / len2;
  if (t <= 0.0) return {a, 0.0, 1};
  if (t >= 1.0) return {b, 1.0, 2};
  return {a + ab * t, t, 0};
}

// The part [t0, t1] of the straight line a -> b whose ends are pa, pb (a piece cut from a longer
// wall line). The interior point is computed on the whole line, so that how the line was cut
// (which depends on the search cell, hence on the margin) changes no bit of the result; t is
// along a -> b.
inline ClosestPoint closest_on_line_part(Vec2 p, Vec2 a, Vec2 b, double t0, double t1, Vec2 pa,
                                         Vec2 pb) {
  const Vec2 ab = b - a;
  const double len2 = norm2(ab);
  if (len2 <= 0.0) return {pa, t0, 1};
  const double t = dot(p - a, ab) / len2;
  if (t <= t0) return {pa, t0, 1};
  if (t >= t1) return {pb, t1, 2};
  return {a + ab * t, t, 0};
}

// Arc: centre c, radius R, counter-clockwise from angle a0 over sweep (radians, > 0).
inline ClosestPoint closest_on_arc(Vec2 p, Vec2 c, double R, double a0, double sweep) {
  const Vec2 d = p - c;
  double phi = std::atan2(d.y, d.x) - a0;
  phi -= 2.0 * kPi * std::floor(phi / (2.0 * kPi));  // 0..2pi
  if (phi <= sweep && norm2(d) > 0.0) {
    const double r = norm(d);
    return {c + d * (R / r), phi / sweep, 0};
  }
  const Vec2 s = c + Vec2{std::cos(a0), std::sin(a0)} * R;
  const Vec2 e = c + Vec2{std::cos(a0 + sweep), std::sin(a0 + sweep)} * R;
  if (norm2(d) <= 0.0) return {s, 0.0, 1};
  return norm2(p - s) <= norm2(p - e) ? ClosestPoint{s, 0.0, 1} : ClosestPoint{e, 1.0, 2};
}

}  // namespace dem
